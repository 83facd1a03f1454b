// What the integrator needs to know of its scalar to step several drops at
// once in the lanes of one value (analysis/lanes.hpp): for float and double,
// one lane. A lane type specialises LaneTraits.
#ifndef CHUTEDYN_DETAIL_LANE_TRAITS_HPP
#define CHUTEDYN_DETAIL_LANE_TRAITS_HPP

#include <cmath>

namespace chutedyn::detail {

template <class S>
struct LaneTraits {
  static constexpr bool kLanes = false;
  static constexpr int kWidth = 1;
  using Element = S;
  static bool all_finite(S x) { return std::isfinite(x); }
};

// True if every lane of x is finite (x itself, for float and double).
template <class S>
inline bool all_finite(const S& x) {
  return LaneTraits<S>::all_finite(x);
}

}  // namespace chutedyn::detail

#endif  // CHUTEDYN_DETAIL_LANE_TRAITS_HPP
