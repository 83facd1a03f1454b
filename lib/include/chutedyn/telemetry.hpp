// The telemetry frame: everything a flight computer logs or a trainer draws
// after a step, in one standard-layout, trivially copyable struct of fixed
// size (plain arrays, no Eigen types), so it can be memcpy'd into a log, a
// queue or a message. The C API's chutedyn_telemetry has the same layout
// (checked field by field at compile time in lib/src/chutedyn_c.cpp).
#ifndef CHUTEDYN_TELEMETRY_HPP
#define CHUTEDYN_TELEMETRY_HPP

#include <cstdint>
#include <type_traits>

namespace chutedyn {

template <typename Scalar>
struct Telemetry {
  std::uint64_t step_count;   // steps since init/reset: the exact time is t0 + step_count * h
  double time_s;              // t0 + step_count * h, in double for either scalar (no drift)
  Scalar state[12];           // u v w p q r theta phi psi x1 y1 z1 (types.hpp, SI, rad)
  Scalar attitude_rad;        // angle between the symmetry axis and the vertical, eq. (4)
  Scalar alpha_c_rad;         // incidence at the canopy, [0, pi]
  Scalar alpha_p_rad;         // incidence at the payload, [0, pi]
  Scalar airspeed_c_m_s;      // canopy airspeed
  Scalar airspeed_p_m_s;      // payload airspeed
  Scalar force_body_n[3];     // aerodynamic forces plus weight (X, Y, Z), body axes
  Scalar moment_body_n_m[3];  // moment about C (L, M, N), body axes
  Scalar max_error_estimate;  // largest component of the last successful step's estimate
  std::uint32_t flags;        // step_flag bits of the last step; bits 16..31: wind/sensor health
  std::uint32_t status;       // Status of the last step (or of init/set_state/restore)
};

static_assert(std::is_standard_layout<Telemetry<float>>::value, "telemetry is plain data");
static_assert(std::is_trivially_copyable<Telemetry<float>>::value, "telemetry is plain data");
static_assert(std::is_standard_layout<Telemetry<double>>::value, "telemetry is plain data");
static_assert(std::is_trivially_copyable<Telemetry<double>>::value, "telemetry is plain data");
// Count and time (16 bytes), 24 scalars, two 32-bit words: no padding for
// either scalar.
static_assert(sizeof(Telemetry<float>) == 16 + 24 * 4 + 8, "telemetry<float> is 120 bytes");
static_assert(sizeof(Telemetry<double>) == 16 + 24 * 8 + 8, "telemetry<double> is 216 bytes");

}  // namespace chutedyn

#endif  // CHUTEDYN_TELEMETRY_HPP
