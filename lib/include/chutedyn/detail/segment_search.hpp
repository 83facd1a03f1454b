// The segment of a strictly increasing array that holds a value, found in
// a number of iterations fixed by the array's length: the lookup tables'
// cost does not depend on the query.
#ifndef CHUTEDYN_SEGMENT_SEARCH_HPP
#define CHUTEDYN_SEGMENT_SEARCH_HPP

#include <cstddef>

#include "chutedyn/detail/lane_traits.hpp"

namespace chutedyn {
namespace detail {

// Largest i <= count - 2 with x(i) <= a (0 when a < x(1), NaN included), in
// ceil(log2(count - 1)) iterations whatever a is; the comparison becomes a
// select. count >= 2; x(i) reads point i.
template <class Point, typename Scalar>
inline std::size_t segment_index_of(const Point& x, std::size_t count, Scalar a) {
  std::size_t base = 0;
  std::size_t n = count - 1;  // number of segments
  while (n > 1) {
    const std::size_t half = n / 2;
    base = (x(base + half) <= a) ? base + half : base;
    n -= half;
  }
  return base;
}

// The search in an array.
template <typename Scalar>
inline std::size_t segment_index(const Scalar* x, std::size_t count, Scalar a) {
  return segment_index_of([x](std::size_t i) { return x[i]; }, count, a);
}

// The search in lane `lane` of an array of lanes (LaneTraits).
template <typename Lanes, typename Element>
inline std::size_t segment_index_of_lane(const Lanes* x, std::size_t count, Element a, int lane) {
  return segment_index_of([x, lane](std::size_t i) { return LaneTraits<Lanes>::get(x[i], lane); },
                          count, a);
}

}  // namespace detail
}  // namespace chutedyn

#endif  // CHUTEDYN_SEGMENT_SEARCH_HPP
