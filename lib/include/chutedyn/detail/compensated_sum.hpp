// Compensated (Kahan) accumulation of the state: the one place the steppers
// add an increment to a state.
//
// Why: every step adds a small increment to a large state. In float, at 3 km
// one ULP of a position is 0.24 mm against ~75 mm moved per step, so plain
// addition rounds away up to 0.2 % of every increment, and the rounding is
// biased when the increment hardly changes (a steady descent). Carrying the
// rounding error of each addition in a second vector and feeding it back
// into the next makes the accumulated state as accurate as if it were kept
// in twice the precision. It has no products, so fused multiply-adds cannot
// break it; it must not be compiled with -ffast-math (which reassociates).
#ifndef CHUTEDYN_DETAIL_COMPENSATED_SUM_HPP
#define CHUTEDYN_DETAIL_COMPENSATED_SUM_HPP

namespace chutedyn::detail {

// sum_next = sum + increment, with compensation what sum holds in excess of
// the exact sum and comp_next what sum_next does. T: a scalar, or a
// fixed-size Eigen vector (the same operations on every component).
// sum_next and comp_next must not be sum or compensation; increment may be
// either of them (it is read first).
template <class T>
inline void compensated_add(const T& sum, const T& compensation, const T& increment, T& sum_next,
                            T& comp_next) {
  const T corrected = increment - compensation;
  sum_next = sum + corrected;
  comp_next = (sum_next - sum) - corrected;
}

// The same, component by component, for fixed-size vectors, without a
// vector temporary: increment may be sum_next's or comp_next's storage
// (each component is read before it is written).
template <class V>
inline void compensated_add_components(const V& sum, const V& compensation, const V& increment,
                                       V& sum_next, V& comp_next) {
  for (int i = 0; i < V::RowsAtCompileTime; ++i) {
    typename V::Scalar next, comp_next_i;
    compensated_add(sum(i), compensation(i), increment(i), next, comp_next_i);
    sum_next(i) = next;
    comp_next(i) = comp_next_i;
  }
}

}  // namespace chutedyn::detail

#endif  // CHUTEDYN_DETAIL_COMPENSATED_SUM_HPP
