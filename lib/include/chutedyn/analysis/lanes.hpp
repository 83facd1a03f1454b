// W values of float or double flown as one: several drops in the SIMD lanes
// of one core. Every operation is the element type's operation lane by lane
// (the functions call the element's std:: function per lane), so each lane
// holds the bits its drop has flown alone, on the same target and with the
// same contraction setting. The lanes are a GCC and Clang vector
// (vector_size): arithmetic is the target's vector instructions where it
// has them (2 doubles with SSE2, 8 with AVX-512), the element's one lane
// at a time where it has not.
//
// A comparison gives a LaneMask, which does not convert to bool: code that
// branches on a value does not compile for lanes until it says what a mask
// means there (select, any_lane, all_lanes). No heap, no exceptions.
#ifndef CHUTEDYN_ANALYSIS_LANES_HPP
#define CHUTEDYN_ANALYSIS_LANES_HPP

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/math/units.hpp"

namespace chutedyn {

// Lanes' comparison: one integer per lane, all ones where true (a vector
// as wide as the lanes, so selects and tests stay vector instructions).
template <typename T, int W>
struct LaneMask {
  using Bits = std::conditional_t<sizeof(T) == 8, std::int64_t, std::int32_t>;
  using Vec [[gnu::vector_size(sizeof(T) * W), gnu::aligned(alignof(T))]] = Bits;
  Vec m;

  bool operator[](int i) const { return m[i] != 0; }

  friend LaneMask operator!(const LaneMask& a) { return {~a.m}; }
  friend LaneMask operator&(const LaneMask& a, const LaneMask& b) { return {a.m & b.m}; }
  friend LaneMask operator|(const LaneMask& a, const LaneMask& b) { return {a.m | b.m}; }
};

// A mask's lanes are all ones or all zeros (a vector comparison's): every
// lane is read and folded, without a branch per lane.
template <typename T, int W>
inline bool any_lane(const LaneMask<T, W>& a) {
  typename LaneMask<T, W>::Bits r = 0;
  for (int i = 0; i < W; ++i)
    r |= a.m[i];
  return r != 0;
}
template <typename T, int W>
inline bool all_lanes(const LaneMask<T, W>& a) {
  typename LaneMask<T, W>::Bits r = ~typename LaneMask<T, W>::Bits(0);
  for (int i = 0; i < W; ++i)
    r &= a.m[i];
  return r != 0;
}

template <typename T, int W>
struct Lanes {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "lanes of float or double");
  static_assert(W >= 1 && (W & (W - 1)) == 0, "a power of two of lanes (a vector's size)");
  using Element = T;
  static constexpr int kWidth = W;
  using Mask = LaneMask<T, W>;

  // Aligned as T, not as the vector: Eigen's fixed-size storage asks for
  // no more than 16 bytes, and the loads do not need it.
  using Vec [[gnu::vector_size(sizeof(T) * W), gnu::aligned(alignof(T))]] = T;
  Vec v;

  // Uninitialised, like a double.
  Lanes() = default;
  // Every lane x: constants and literals read as they do for T.
  Lanes(T x) {  // implicit: a scalar is every lane's value
    for (int i = 0; i < W; ++i)
      v[i] = x;
  }
  // A constant of another arithmetic type (Scalar(2), Scalar(1e-4)): as
  // T(x), the conversion a float or double scalar's Scalar(x) makes.
  template <typename A, std::enable_if_t<std::is_arithmetic_v<A> && !std::is_same_v<A, T>, int> = 0>
  explicit Lanes(A x) : Lanes(static_cast<T>(x)) {}

  T operator[](int i) const { return v[i]; }
  void set(int i, T x) { v[i] = x; }

  // Lane by lane f(a[i], ...).
  template <class F>
  static Lanes map(F f, const Lanes& a) {
    Lanes r;
    for (int i = 0; i < W; ++i)
      r.v[i] = f(a.v[i]);
    return r;
  }
  template <class F>
  static Lanes map(F f, const Lanes& a, const Lanes& b) {
    Lanes r;
    for (int i = 0; i < W; ++i)
      r.v[i] = f(a.v[i], b.v[i]);
    return r;
  }

  friend Lanes operator+(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v + b.v;
    return r;
  }
  friend Lanes operator-(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v - b.v;
    return r;
  }
  friend Lanes operator*(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v * b.v;
    return r;
  }
  friend Lanes operator/(const Lanes& a, const Lanes& b) {
    Lanes r;
    r.v = a.v / b.v;
    return r;
  }
  friend Lanes operator-(const Lanes& a) {
    Lanes r;
    r.v = -a.v;
    return r;
  }
  friend Lanes operator+(const Lanes& a) { return a; }
  Lanes& operator+=(const Lanes& b) { return *this = *this + b; }
  Lanes& operator-=(const Lanes& b) { return *this = *this - b; }
  Lanes& operator*=(const Lanes& b) { return *this = *this * b; }
  Lanes& operator/=(const Lanes& b) { return *this = *this / b; }

  friend Mask operator<(const Lanes& a, const Lanes& b) { return {a.v < b.v}; }
  friend Mask operator<=(const Lanes& a, const Lanes& b) { return {a.v <= b.v}; }
  friend Mask operator>(const Lanes& a, const Lanes& b) { return {a.v > b.v}; }
  friend Mask operator>=(const Lanes& a, const Lanes& b) { return {a.v >= b.v}; }
  friend Mask operator==(const Lanes& a, const Lanes& b) { return {a.v == b.v}; }
  friend Mask operator!=(const Lanes& a, const Lanes& b) { return {a.v != b.v}; }
};

// Lane by lane: m[i] ? a[i] : b[i].
template <typename T, int W>
inline Lanes<T, W> select(const LaneMask<T, W>& m, const Lanes<T, W>& a, const Lanes<T, W>& b) {
  Lanes<T, W> r;
  r.v = m.m ? a.v : b.v;
  return r;
}

namespace detail {
// Lanes' bits as integers (in a mask's vector) and back, and the sign bit.
template <typename T, int W>
inline LaneMask<T, W> lane_bits(const Lanes<T, W>& a) {
  return {__builtin_bit_cast(typename LaneMask<T, W>::Vec, a.v)};
}
template <typename T, int W>
inline Lanes<T, W> lanes_of_bits(const LaneMask<T, W>& bits) {
  Lanes<T, W> r;
  r.v = __builtin_bit_cast(typename Lanes<T, W>::Vec, bits.m);
  return r;
}
template <typename T, int W>
inline constexpr typename LaneMask<T, W>::Bits kLaneSignBit =
    std::numeric_limits<typename LaneMask<T, W>::Bits>::min();
}  // namespace detail

// The functions the model calls, found by argument-dependent lookup: each
// the element's std:: function per lane (abs, copysign and isfinite by their
// bits, which is what those functions are).
template <typename T, int W>
inline Lanes<T, W> sqrt(const Lanes<T, W>& a) {
  return Lanes<T, W>::map([](T x) { return std::sqrt(x); }, a);
}
template <typename T, int W>
inline Lanes<T, W> abs(const Lanes<T, W>& a) {
  return detail::lanes_of_bits<T, W>({detail::lane_bits(a).m & ~detail::kLaneSignBit<T, W>});
}
template <typename T, int W>
inline Lanes<T, W> sin(const Lanes<T, W>& a) {
  return Lanes<T, W>::map([](T x) { return std::sin(x); }, a);
}
template <typename T, int W>
inline Lanes<T, W> cos(const Lanes<T, W>& a) {
  return Lanes<T, W>::map([](T x) { return std::cos(x); }, a);
}
template <typename T, int W>
inline Lanes<T, W> atan2(const Lanes<T, W>& y, const Lanes<T, W>& x) {
  return Lanes<T, W>::map([](T a, T b) { return std::atan2(a, b); }, y, x);
}
template <typename T, int W>
inline Lanes<T, W> copysign(const Lanes<T, W>& magnitude, const Lanes<T, W>& sign) {
  constexpr auto s = detail::kLaneSignBit<T, W>;
  return detail::lanes_of_bits<T, W>(
      {(detail::lane_bits(magnitude).m & ~s) | (detail::lane_bits(sign).m & s)});
}
// x - x is 0 exactly when x is finite (NaN for infinities and NaN).
template <typename T, int W>
inline LaneMask<T, W> isfinite(const Lanes<T, W>& a) {
  return {(a.v - a.v) == T(0)};
}
// As the element's mul_add (detail/fused.hpp): fused where that fuses.
template <typename T, int W>
inline Lanes<T, W> mul_add(const Lanes<T, W>& a, const Lanes<T, W>& b, const Lanes<T, W>& c) {
  Lanes<T, W> r;
  if constexpr (kFusedMultiplyAdd<T>) {
    for (int i = 0; i < W; ++i)
      r.v[i] = mul_add<T>(a.v[i], b.v[i], c.v[i]);
  } else {
    r.v = a.v * b.v + c.v;  // not contracted: the core builds with -ffp-contract=off
  }
  return r;
}

template <typename T, int W>
inline constexpr bool kFusedMultiplyAdd<Lanes<T, W>> = kFusedMultiplyAdd<T>;
// pi in every lane (math/units.hpp).
template <typename T, int W>
inline const Lanes<T, W> kPi<Lanes<T, W>> = Lanes<T, W>(kPi<T>);

namespace detail {
template <typename T, int W>
struct LaneTraits<Lanes<T, W>> {
  static constexpr bool kLanes = true;
  static constexpr int kWidth = W;
  using Element = T;
  using Mask = LaneMask<T, W>;
  static bool all_finite(const Lanes<T, W>& x) { return all_lanes(isfinite(x)); }
  static Lanes<T, W> choose(const Mask& m, const Lanes<T, W>& a, const Lanes<T, W>& b) {
    return select(m, a, b);
  }
  static Mask all_true() { return !Mask{}; }
  static T get(const Lanes<T, W>& x, int lane) { return x[lane]; }
  static void set(Lanes<T, W>& x, int lane, T v) { x.set(lane, v); }
};
}  // namespace detail

}  // namespace chutedyn

namespace Eigen {
// Lanes as an Eigen scalar: a real type that Eigen does not vectorise
// itself (the lane loops are the vectors), W operations per operation.
template <typename T, int W>
struct NumTraits<chutedyn::Lanes<T, W>> : GenericNumTraits<T> {
  using Real = chutedyn::Lanes<T, W>;
  using NonInteger = chutedyn::Lanes<T, W>;
  using Nested = chutedyn::Lanes<T, W>;
  using Literal = chutedyn::Lanes<T, W>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = W,
    AddCost = W,
    MulCost = W
  };
  static Real epsilon() { return Real(NumTraits<T>::epsilon()); }
  static Real dummy_precision() { return Real(NumTraits<T>::dummy_precision()); }
  static Real highest() { return Real(NumTraits<T>::highest()); }
  static Real lowest() { return Real(NumTraits<T>::lowest()); }
  static int digits10() { return NumTraits<T>::digits10(); }
};
}  // namespace Eigen

#endif  // CHUTEDYN_ANALYSIS_LANES_HPP
