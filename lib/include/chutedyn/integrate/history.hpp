// The derivative history of a multistep method: a fixed ring of vectors,
// the newest first, with one spare slot for the step in progress, so that
// nothing is copied per step and a failed step leaves the history as it was.
#ifndef CHUTEDYN_INTEGRATE_HISTORY_HPP
#define CHUTEDYN_INTEGRATE_HISTORY_HPP

#include <array>
#include <cstddef>

#include <Eigen/Core>

namespace chutedyn {

template <typename Scalar, int N, int Capacity>
class DerivativeHistory {
  static_assert(Capacity >= 1 && Capacity <= 15, "history too long for the ring");

 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  static constexpr int kCapacity = Capacity;

  // Unused slots hold zeros, not indeterminate values: snapshots and copies
  // of a fresh history are then fully defined.
  DerivativeHistory() {
    for (Vector& v : f_)
      v.setZero();
  }

  // back = 0: the newest entry, back = 1 the one before it, ...
  const Vector& f(int back) const { return f_[static_cast<std::size_t>(index(back))]; }
  Vector& f(int back) { return f_[static_cast<std::size_t>(index(back))]; }
  // The slot the next entry goes into (not part of the history until advance()).
  Vector& spare() { return f(-1); }
  // The spare becomes the newest entry; the oldest beyond the capacity is dropped.
  void advance() {
    head_ = index(-1);
    count_ += (count_ < Capacity) ? 1 : 0;
  }
  int size() const { return count_; }
  void clear() { count_ = 0; }
  // Keeps the newest n entries (n <= size()).
  void truncate(int n) { count_ = n < count_ ? n : count_; }

  // Where the ring stands, to go back to after a failed step.
  struct Mark {
    int head, count;
  };
  Mark mark() const { return {head_, count_}; }
  void rewind(const Mark& m) {
    head_ = m.head;
    count_ = m.count;
  }

  // For snapshots, in a canonical form: the count, then Capacity entries
  // newest first with zeros beyond the count (the ring's position and its
  // spare slot are not state).
  template <class Archive>
  void serialize_state(Archive& a) {
    a.bounded(count_, Capacity + 1);
    if constexpr (Archive::loading) head_ = 0;
    for (int back = 0; back < Capacity; ++back) {
      Vector v = back < count_ ? f(back) : Vector::Zero();
      a(v);
      if constexpr (Archive::loading) f(back) = v;
    }
  }

 private:
  // Capacity entries and the spare: no slot more (a simulator's size is a
  // budget). back is in [-1, Capacity - 1] and, in the steppers, a constant
  // once inlined: one of the two wraps below remains, a compare and a
  // conditional add.
  static constexpr int kSlots = Capacity + 1;
  int index(int back) const {
    const int i = head_ - back;
    if (back < 0) return i >= kSlots ? i - kSlots : i;
    return i < 0 ? i + kSlots : i;
  }

  std::array<Vector, kSlots> f_{};
  int head_ = 0;
  int count_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_INTEGRATE_HISTORY_HPP
