// What the core asks of its scalar so that the same code flies one drop in
// float or double and several at once in the lanes of one value
// (analysis/lanes.hpp, which specialises LaneTraits). For float and double
// everything here is the plain operation: one lane.
//
// A comparison of lanes is a mask. The core says what a mask means where
// it branches: choose (lane by lane), every (a check that must hold in
// every lane) and flag_if (a step flag raised if any lane raises it).
#ifndef CHUTEDYN_DETAIL_LANE_TRAITS_HPP
#define CHUTEDYN_DETAIL_LANE_TRAITS_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace chutedyn {

namespace detail {

template <class S>
struct LaneTraits {
  static constexpr bool kLanes = false;
  static constexpr int kWidth = 1;
  using Element = S;
  using Mask = bool;
  static bool all_finite(S x) { return std::isfinite(x); }
  static S choose(bool m, S a, S b) { return m ? a : b; }
  static bool all_true() { return true; }
  static Element get(S x, int /*lane*/) { return x; }
  static void set(S& x, int /*lane*/, Element v) { x = v; }
};

// True if every lane of x is finite (x itself, for float and double).
template <class S>
inline bool all_finite(const S& x) {
  return LaneTraits<S>::all_finite(x);
}

}  // namespace detail

// The scalar's mask: bool for float and double.
template <class S>
using MaskOf = typename detail::LaneTraits<S>::Mask;

// m ? a : b, lane by lane; both a and b are evaluated.
template <class S>
inline S choose(const MaskOf<S>& m, const S& a, const S& b) {
  return detail::LaneTraits<S>::choose(m, a, b);
}

// m ? a() : b(): for float and double only the chosen one is evaluated (a
// division on the path not taken is then not done: the compiler may not
// speculate it, -ftrapping-math), for lanes both, chosen lane by lane.
template <class M, class A, class B>
inline auto choose_lazy(const M& m, A a, B b) {
  if constexpr (std::is_same_v<M, bool>) {
    return m ? a() : b();
  } else {
    return choose(m, a(), b());
  }
}

namespace detail {
// True if m holds in every lane (m itself for float and double): a check.
template <class M>
inline bool every(const M& m) {
  if constexpr (std::is_same_v<M, bool>) {
    return m;
  } else {
    return all_lanes(m);
  }
}
// True if m holds in any lane.
template <class M>
inline bool any(const M& m) {
  if constexpr (std::is_same_v<M, bool>) {
    return m;
  } else {
    return any_lane(m);
  }
}
// a and b, lane by lane.
template <class M>
inline M both(const M& a, const M& b) {
  if constexpr (std::is_same_v<M, bool>) {
    return a && b;
  } else {
    return a & b;
  }
}
// bit if m holds in any lane.
template <class M>
inline std::uint32_t flag_if(const M& m, std::uint32_t bit) {
  return any(m) ? bit : 0u;
}
}  // namespace detail

}  // namespace chutedyn

#endif  // CHUTEDYN_DETAIL_LANE_TRAITS_HPP
