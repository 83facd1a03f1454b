// Fixed-size vector and matrix types of the core (Eigen, no dynamic sizes:
// nothing allocates).
#ifndef CHUTEDYN_MATH_TYPES_HPP
#define CHUTEDYN_MATH_TYPES_HPP

#include <Eigen/Core>

namespace chutedyn {

template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar>
using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <typename Scalar>
using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

}  // namespace chutedyn

#endif  // CHUTEDYN_MATH_TYPES_HPP
