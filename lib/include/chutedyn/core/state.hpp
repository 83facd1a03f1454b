// The state vector (MODEL.md section 1): its 12 components in the paper's
// order, the named initial values, and the 13-component vector of the
// quaternion attitude form.
#ifndef CHUTEDYN_CORE_STATE_HPP
#define CHUTEDYN_CORE_STATE_HPP

#include "chutedyn/math/types.hpp"

namespace chutedyn {

inline constexpr int kStateSize = 12;

// The 12 states, in the order of state::.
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

// How a simulator integrates the attitude (lib/docs/quaternion.md). euler:
// the paper's three angles, eq. (3a-3c), singular at theta = +-90 deg (a
// step there fails with euler_singularity). quaternion: four parameters
// with no singularity, renormalised after every step; the simulator still
// reports the 12-state form, Euler angles, through state() and the outputs.
enum class AttitudeForm { euler, quaternion };

// The integrated vector of the quaternion form: u v w p q r, q0..q3, x1 y1 z1.
inline constexpr int kQuaternionStateSize = 13;
template <typename Scalar>
using QuaternionStateVector = Eigen::Matrix<Scalar, kQuaternionStateSize, 1>;
namespace qstate {
inline constexpr int q0 = 6;  // q0..q3 at 6..9
inline constexpr int x1 = 10;
inline constexpr int y1 = 11;
inline constexpr int z1 = 12;
}  // namespace qstate

}  // namespace chutedyn

#endif  // CHUTEDYN_CORE_STATE_HPP
