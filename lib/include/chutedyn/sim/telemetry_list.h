/* The fields of the telemetry frame, in C and C++: the one definition behind
 * chutedyn::Telemetry<Scalar> (sim/telemetry.hpp) and the C API's
 * chutedyn_telemetry (c_api.h), which therefore have the same layout.
 *
 *   X(type, name, extent)   type: U64, F64 (double in either scalar), REAL
 *                           (the scalar) or U32; extent: [n] or nothing */
#ifndef CHUTEDYN_SIM_TELEMETRY_LIST_H
#define CHUTEDYN_SIM_TELEMETRY_LIST_H

/* clang-format off */
#define CHUTEDYN_TELEMETRY_LIST(X) \
  X(U64, step_count, )          /* steps since init/reset: the exact time is t0 + step_count * h */ \
  X(F64, time_s, )              /* t0 + step_count * h, in double for either scalar (no drift) */ \
  X(REAL, state, [12])          /* u v w p q r theta phi psi x1 y1 z1 (SI, rad) */ \
  X(REAL, attitude_rad, )       /* angle between the symmetry axis and the vertical, eq. (4) */ \
  X(REAL, alpha_c_rad, )        /* incidence at the canopy, [0, pi] */ \
  X(REAL, alpha_p_rad, )        /* incidence at the payload, [0, pi] */ \
  X(REAL, airspeed_c_m_s, )     /* canopy airspeed */ \
  X(REAL, airspeed_p_m_s, )     /* payload airspeed */ \
  X(REAL, force_body_n, [3])    /* aerodynamic forces plus weight (X, Y, Z), body axes */ \
  X(REAL, moment_body_n_m, [3]) /* moment about C (L, M, N), body axes */ \
  X(REAL, max_error_estimate, ) /* largest component of the last successful step's estimate */ \
  X(U32, flags, )               /* step flags of the last step (core/step_flags.hpp) */ \
  X(U32, status, )              /* the Status of the last step (or of init, set_state, restore) */
/* clang-format on */

#endif /* CHUTEDYN_SIM_TELEMETRY_LIST_H */
