// Fixed-size vector and matrix types, and the layout of the 12-state vector.
#ifndef CHUTEDYN_TYPES_HPP
#define CHUTEDYN_TYPES_HPP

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

inline constexpr int kStateSize = 12;

// The 12 states (MODEL.md section 1), in this order.
template <typename Scalar>
using StateVector = Eigen::Matrix<Scalar, kStateSize, 1>;

namespace state {
inline constexpr int u = 0;      // body velocity of C along x, m/s
inline constexpr int v = 1;      // along y, m/s
inline constexpr int w = 2;      // along z (symmetry axis, toward payload), m/s
inline constexpr int p = 3;      // body rate about x, rad/s
inline constexpr int q = 4;      // about y, rad/s
inline constexpr int r = 5;      // about z, rad/s
inline constexpr int theta = 6;  // Euler angles, 3-2-1 sequence, rad
inline constexpr int phi = 7;
inline constexpr int psi = 8;
inline constexpr int x1 = 9;  // Earth position of C, m (z1 down)
inline constexpr int y1 = 10;
inline constexpr int z1 = 11;
}  // namespace state

// Named initial values; to_vector() gives the state vector.
template <typename Scalar>
struct InitialState {
  Scalar u_m_s = 0, v_m_s = 0, w_m_s = 0;
  Scalar p_rad_s = 0, q_rad_s = 0, r_rad_s = 0;
  Scalar theta_rad = 0, phi_rad = 0, psi_rad = 0;
  Scalar x1_m = 0, y1_m = 0, z1_m = 0;

  StateVector<Scalar> to_vector() const {
    StateVector<Scalar> y;
    y << u_m_s, v_m_s, w_m_s, p_rad_s, q_rad_s, r_rad_s, theta_rad, phi_rad, psi_rad, x1_m, y1_m,
        z1_m;
    return y;
  }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_TYPES_HPP
