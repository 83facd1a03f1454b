// Compensated (Kahan) accumulation of the state.
//
// Why: every step adds a small increment to a large state. In float, at 3 km
// one ULP of a position is 0.24 mm against ~75 mm moved per step, so plain
// addition rounds away up to 0.2 % of every increment, and the rounding is
// biased when the increment hardly changes (a steady descent). Carrying the
// rounding error of each addition in a second vector and feeding it back
// into the next makes the accumulated state as accurate as if it were kept
// in twice the precision. It has no products, so FMA contraction cannot
// break it; it must not be compiled with -ffast-math (which reassociates).
#ifndef CHUTEDYN_COMPENSATED_SUM_HPP
#define CHUTEDYN_COMPENSATED_SUM_HPP

#include <Eigen/Core>

namespace chutedyn {

// sum += increment, with compensation holding what the stored sum has in
// excess of the exact one.
template <typename DerivedSum, typename DerivedComp, typename DerivedInc>
inline void compensated_add(Eigen::MatrixBase<DerivedSum>& sum,
                            Eigen::MatrixBase<DerivedComp>& compensation,
                            const Eigen::MatrixBase<DerivedInc>& increment) {
  for (Eigen::Index i = 0; i < sum.size(); ++i) {
    const auto corrected = increment(i) - compensation(i);
    const auto next = sum(i) + corrected;
    compensation(i) = (next - sum(i)) - corrected;
    sum(i) = next;
  }
}

}  // namespace chutedyn

#endif  // CHUTEDYN_COMPENSATED_SUM_HPP
