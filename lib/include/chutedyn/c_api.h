/* chutedyn C API (C99): the fixed-step simulator for C flight software.
 *
 * The caller owns all storage: a chutedyn_sim is opaque bytes of the size and
 * alignment stated here, on the stack, in a static or in a struct; nothing is
 * allocated. Every call returns a chutedyn_status; chutedyn_status_name()
 * names it. The library behind this header is compiled for one scalar type
 * (float or double: CMake's CHUTEDYN_SCALAR); the header's chutedyn_real must
 * match it. Define CHUTEDYN_C_REAL_DOUBLE to 1 (double) or 0 (float) before
 * including it, or let the chutedyn::c CMake target define it. A library of
 * the other scalar refuses chutedyn_init() with
 * CHUTEDYN_STATUS_SCALAR_MISMATCH; it never reads the structs the wrong way.
 *
 * Units SI, angles in radians, axes as in lib/docs/MODEL.md: body axes with
 * z along the symmetry axis toward the payload; Earth axes with z down.
 * The integrator's contract is in examples/README.md ("For integrators").
 */
#ifndef CHUTEDYN_C_API_H
#define CHUTEDYN_C_API_H

#include <stddef.h>
#include <stdint.h>

#include "chutedyn/core/status_list.h"
#include "chutedyn/model/parameter_list.h"
#include "chutedyn/sim/telemetry_list.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The version of this interface (lib/docs/c_api.md says what each changed). */
#define CHUTEDYN_C_API_VERSION 11

/* Every chutedyn_status a function returns is meant to be looked at: the
 * compiler warns where one is ignored (GCC and clang). */
#if defined(__GNUC__) || defined(__clang__)
#define CHUTEDYN_NODISCARD __attribute__((warn_unused_result))
#else
#define CHUTEDYN_NODISCARD
#endif

#ifndef CHUTEDYN_C_REAL_DOUBLE
#define CHUTEDYN_C_REAL_DOUBLE 1
#endif
#if CHUTEDYN_C_REAL_DOUBLE
typedef double chutedyn_real;
#else
typedef float chutedyn_real;
#endif

/* Passed by chutedyn_init() so the library can check that it and this
 * header agree: API version and sizeof(chutedyn_real). */
#define CHUTEDYN_C_ABI_TAG \
  ((uint32_t)((CHUTEDYN_C_API_VERSION << 8) | (uint32_t)sizeof(chutedyn_real)))

/* Storage for one simulator (checked against the library at init). It holds
 * the simulator and its copy of the table: do not copy or move a live one
 * (a copy is refused as not initialised; a snapshot carries a state from one
 * simulator to another). */
#define CHUTEDYN_SIM_STORAGE_BYTES (4096u * (unsigned)sizeof(chutedyn_real) / 4u)
#define CHUTEDYN_SIM_ALIGN 16u
/* Largest snapshot (chutedyn_snapshot_size() gives the exact size). */
#define CHUTEDYN_SNAPSHOT_MAX_BYTES (1024u * (unsigned)sizeof(chutedyn_real) / 4u)
#define CHUTEDYN_TABLE_MAX_POINTS 32u

#if defined(__GNUC__) || defined(__clang__)
#define CHUTEDYN_SIM_ALIGNED __attribute__((aligned(CHUTEDYN_SIM_ALIGN)))
#else
#define CHUTEDYN_SIM_ALIGNED
#endif

typedef struct CHUTEDYN_SIM_ALIGNED chutedyn_sim {
  union {
    unsigned char bytes[CHUTEDYN_SIM_STORAGE_BYTES];
    long double align_long_double; /* 16-byte alignment on x86-64, 8 on ARM EABI */
    double align_double;
    uint64_t align_u64;
    void* align_pointer;
  } storage;
} chutedyn_sim;

/* The statuses: those below 100 are the C++ chutedyn::Status values, from the same
 * list (core/status_list.h); from 100 on they belong to the C API. */
/* clang-format off */
#define CHUTEDYN_C_ONLY_STATUS_LIST(X) \
  X(NULL_ARGUMENT, 100, "C API: a required pointer argument is NULL") \
  X(SCALAR_MISMATCH, 101, "C API: chutedyn_real of the header is not the library's scalar (set CHUTEDYN_C_REAL_DOUBLE to match CHUTEDYN_SCALAR)") \
  X(API_VERSION_MISMATCH, 102, "C API: the header's CHUTEDYN_C_API_VERSION is not the library's") \
  X(STORAGE_TOO_SMALL, 103, "C API: the storage is smaller than the library's simulator") \
  X(STORAGE_MISALIGNED, 104, "C API: the storage is not aligned to CHUTEDYN_SIM_ALIGN") \
  X(TABLE_POINTER_NULL, 105, "C API: a table array (alpha_rad, cl, cd, cm_apex) is NULL")
/* clang-format on */

#define CHUTEDYN_DETAIL_C_STATUS(c_name, name, value, text) CHUTEDYN_STATUS_##c_name = (value),
#define CHUTEDYN_DETAIL_C_ONLY_STATUS(c_name, value, text) CHUTEDYN_STATUS_##c_name = (value),
/* clang-format off */
typedef enum chutedyn_status {
  CHUTEDYN_STATUS_LIST(CHUTEDYN_DETAIL_C_STATUS)
  CHUTEDYN_C_ONLY_STATUS_LIST(CHUTEDYN_DETAIL_C_ONLY_STATUS)
} chutedyn_status;
/* clang-format on */
#undef CHUTEDYN_DETAIL_C_STATUS
#undef CHUTEDYN_DETAIL_C_ONLY_STATUS

/* Never NULL; "unknown status" for a value that is none of the above. */
const char* chutedyn_status_name(chutedyn_status status);

/* The scalar the library was compiled for: 4 (float) or 8 (double). */
uint32_t chutedyn_library_scalar_bytes(void);

/* The physical parameters: chutedyn::Parameters (model/parameters.hpp says
 * what each is), with the fields, their order and their names of
 * model/parameter_list.h: REAL fields are chutedyn_real, FLAG fields
 * int32_t (nonzero is true), ENUM fields int32_t (a chutedyn_atmosphere, a
 * chutedyn_equations_of_motion). They are:
 *   canopy:   nominal_diameter_m (D0), inflated_diameter_m (Dp),
 *             apex_to_centroid_m (d), ellipsoid_axis_ratio (beta, (0, 1]),
 *             canopy_mass_kg, canopy_inertia_equatorial_kg_m2,
 *             canopy_inertia_axial_kg_m2, override_apparent_mass (FLAG: use
 *             k1, k3, k1p, k3p instead of Lamb's), k1, k3, k1p, k3p
 *   payload:  payload_mass_kg, payload_distance_m (l, from C along +z),
 *             payload_drag_coefficient, payload_reference_area_m2,
 *             payload_inertia_equatorial_kg_m2, payload_inertia_axial_kg_m2
 *   environment: air_density_kg_m3 (the constant density), gravity_m_s2,
 *             atmosphere (ENUM), origin_altitude_msl_m (US1976: altitude
 *             above mean sea level of z1 = 0)
 *   equations of motion (lib/docs/kirchhoff.md): equations_of_motion (ENUM),
 *             table_includes_munk_moment (FLAG, KIRCHHOFF only)
 *   plane symmetry (lib/docs/plane_symmetry.md): plane_symmetric (FLAG),
 *             canopy_inertia_y_kg_m2, k2, k2p
 * chutedyn_params_defaults() fills in the C++ defaults. */
#define CHUTEDYN_DETAIL_C_TYPE_REAL chutedyn_real
#define CHUTEDYN_DETAIL_C_TYPE_FLAG int32_t
#define CHUTEDYN_DETAIL_C_TYPE_ENUM int32_t
#define CHUTEDYN_DETAIL_C_PARAMETER(path, c_type, c_name, key, check, status, presence) \
  CHUTEDYN_DETAIL_C_TYPE_##c_type c_name;
typedef struct chutedyn_params {
  CHUTEDYN_PARAMETER_LIST(CHUTEDYN_DETAIL_C_PARAMETER)
} chutedyn_params;
#undef CHUTEDYN_DETAIL_C_PARAMETER

/* Equations of motion (lib/docs/kirchhoff.md). */
typedef enum chutedyn_equations_of_motion {
  CHUTEDYN_EQUATIONS_PAPER = 0,    /* the paper's eq. (1): the default */
  CHUTEDYN_EQUATIONS_KIRCHHOFF = 1 /* Kirchhoff's, with the apparent-mass tensor */
} chutedyn_equations_of_motion;

/* Air density model (lib/docs/atmosphere.md). */
typedef enum chutedyn_atmosphere {
  CHUTEDYN_ATMOSPHERE_CONSTANT_DENSITY = 0, /* air_density_kg_m3 everywhere: the paper's */
  CHUTEDYN_ATMOSPHERE_US1976 = 1            /* 1976 US Standard Atmosphere, -5 to 20 km */
} chutedyn_atmosphere;

/* The canopy's table: count points, caller's arrays (copied into the
 * chutedyn_sim at init). */
typedef struct chutedyn_table {
  size_t count;                   /* 2 .. CHUTEDYN_TABLE_MAX_POINTS */
  const chutedyn_real* alpha_rad; /* from 0, strictly increasing, ending in [pi/2, pi] */
  const chutedyn_real* cl;
  const chutedyn_real* cd;
  const chutedyn_real* cm_apex;
} chutedyn_table;

/* One point of a two-angle aerodynamic grid (lib/docs/plane_symmetry.md):
 * force = q S0 (cx, cy, cz), moment about the apex = q S0 D0 (cl, cm, cn),
 * body axes. Same layout as chutedyn::AeroGridPoint<Scalar>. */
typedef struct chutedyn_grid_point {
  chutedyn_real cx, cy, cz;
  chutedyn_real cl_apex, cm_apex, cn_apex;
} chutedyn_grid_point;

/* A view of the caller's arrays, NOT copied: they must stay valid and
 * unchanged while the simulator is used (a const table in flash, say). */
typedef struct chutedyn_aero_grid {
  const chutedyn_real* alpha_rad;    /* from 0, strictly increasing, ending in [pi/2, pi] */
  size_t alpha_count;                /* 2 .. 1024 */
  const chutedyn_real* azimuth_rad;  /* from 0, strictly increasing, ending at pi */
  size_t azimuth_count;              /* 2 .. 1024 */
  const chutedyn_grid_point* points; /* alpha_count * azimuth_count, alpha-major */
} chutedyn_aero_grid;

/* State layout (12 values): u v w (m/s, body), p q r (rad/s, body),
 * theta phi psi (rad, 3-2-1 Euler), x1 y1 z1 (m, Earth, z1 down). */
enum {
  CHUTEDYN_U = 0,
  CHUTEDYN_V,
  CHUTEDYN_W,
  CHUTEDYN_P,
  CHUTEDYN_Q,
  CHUTEDYN_R,
  CHUTEDYN_THETA,
  CHUTEDYN_PHI,
  CHUTEDYN_PSI,
  CHUTEDYN_X1,
  CHUTEDYN_Y1,
  CHUTEDYN_Z1,
  CHUTEDYN_STATE_SIZE
};

/* How the wind sample given to chutedyn_step() is used through the step. */
typedef enum chutedyn_wind_mode {
  CHUTEDYN_WIND_HOLD = 0, /* constant over the step; a change restarts the history */
  CHUTEDYN_WIND_RAMP = 1  /* linear from the previous step's sample to this one */
} chutedyn_wind_mode;

typedef struct chutedyn_config {
  chutedyn_real step_s;       /* fixed step, > 0 */
  chutedyn_real start_time_s; /* t0 */
  int32_t wind_mode; /* a chutedyn_wind_mode; anything else: CHUTEDYN_STATUS_WIND_MODE_INVALID */
  chutedyn_real initial_wind_earth_m_s[3]; /* the wind at t0 (its first derivative evaluation) */
} chutedyn_config;

/* Control channels (MODEL.md section 8, lib/docs/control.md): at most
 * CHUTEDYN_MAX_CONTROL_CHANNELS, the fields of chutedyn::ControlChannel in
 * its order. */
#define CHUTEDYN_MAX_CONTROL_CHANNELS 4u
typedef struct chutedyn_control_channel {
  chutedyn_real time_constant_s; /* tau >= 0; 0: the position is the command */
  chutedyn_real cx, cy, cz;      /* force increments per unit position (q_c S0, body axes, at C) */
  chutedyn_real cl_apex, cm_apex, cn_apex; /* moment increments about the apex (q_c S0 D0) */
  chutedyn_real initial_command;           /* in [-1, 1] */
  chutedyn_real initial_position;          /* in [-1, 1]; not used with tau = 0 */
} chutedyn_control_channel;
typedef struct chutedyn_controls {
  uint32_t count; /* channels in use, 0 .. CHUTEDYN_MAX_CONTROL_CHANNELS */
  chutedyn_control_channel channel[CHUTEDYN_MAX_CONTROL_CHANNELS];
} chutedyn_controls;

/* The step's error estimate is not part of its result: it is computed on
 * request (chutedyn_get_error_estimate), so a step costs nothing for it. */
typedef struct chutedyn_step_result {
  chutedyn_status status;
  uint32_t flags; /* step flag bits (core/step_flags.hpp; bits 16..31: port/flags.hpp) */
} chutedyn_step_result;

/* The telemetry frame, with the fields (and so the layout) of
 * chutedyn::Telemetry<Scalar> (sim/telemetry_list.h). */
#define CHUTEDYN_DETAIL_C_TELEMETRY_U64 uint64_t
#define CHUTEDYN_DETAIL_C_TELEMETRY_F64 double
#define CHUTEDYN_DETAIL_C_TELEMETRY_REAL chutedyn_real
#define CHUTEDYN_DETAIL_C_TELEMETRY_U32 uint32_t
#define CHUTEDYN_DETAIL_C_TELEMETRY_FIELD(type, name, extent) \
  CHUTEDYN_DETAIL_C_TELEMETRY_##type name extent;
typedef struct chutedyn_telemetry {
  CHUTEDYN_TELEMETRY_LIST(CHUTEDYN_DETAIL_C_TELEMETRY_FIELD)
} chutedyn_telemetry;
#undef CHUTEDYN_DETAIL_C_TELEMETRY_FIELD

/* The storage's life: chutedyn_init() (or chutedyn_init_grid()) is the
 * initialiser, the one call that takes storage in any state (never
 * initialised, a stack frame reused, a simulator abandoned there) and reads
 * nothing of it; chutedyn_fini() ends the simulator and clears its marker.
 * Every other call first checks that the storage holds a live simulator
 * (its marker, its own address and a 64-bit seal of all its bytes, renewed
 * by every call that changes it) and returns CHUTEDYN_STATUS_NOT_INITIALISED
 * otherwise: no byte pattern in the storage leads to undefined behaviour. A
 * copy of a live chutedyn_sim (memcpy), or one changed by anything but these
 * calls, is not live.
 *
 * chutedyn_init checks the header against the library, the parameters,
 * table and config, computes the model and evaluates the derivatives at the
 * initial state. On any failure *sim is left not initialised. Call through
 * chutedyn_init(). */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_init_checked(
    uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes, const chutedyn_params* params,
    const chutedyn_table* table, const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
    const chutedyn_config* config);

CHUTEDYN_NODISCARD static inline chutedyn_status chutedyn_init(
    chutedyn_sim* sim, const chutedyn_params* params, const chutedyn_table* table,
    const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE], const chutedyn_config* config) {
  return chutedyn_init_checked(CHUTEDYN_C_ABI_TAG, sim, sizeof(*sim), params, table, initial_state,
                               config);
}

/* As chutedyn_init(), with aerodynamic data over two angles (the incidence
 * and the azimuth of the cross-flow) in place of the single-angle table.
 * The grid's arrays are viewed, not copied (see chutedyn_aero_grid). */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_init_grid_checked(
    uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes, const chutedyn_params* params,
    const chutedyn_aero_grid* grid, const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
    const chutedyn_config* config);

CHUTEDYN_NODISCARD static inline chutedyn_status chutedyn_init_grid(
    chutedyn_sim* sim, const chutedyn_params* params, const chutedyn_aero_grid* grid,
    const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE], const chutedyn_config* config) {
  return chutedyn_init_grid_checked(CHUTEDYN_C_ABI_TAG, sim, sizeof(*sim), params, grid,
                                    initial_state, config);
}

/* As chutedyn_init() or chutedyn_init_grid() (exactly one of table and
 * grid), with control channels; controls may be NULL (none). */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_init_controlled_checked(
    uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes, const chutedyn_params* params,
    const chutedyn_table* table, const chutedyn_aero_grid* grid,
    const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE], const chutedyn_config* config,
    const chutedyn_controls* controls);

CHUTEDYN_NODISCARD static inline chutedyn_status chutedyn_init_controlled(
    chutedyn_sim* sim, const chutedyn_params* params, const chutedyn_table* table,
    const chutedyn_aero_grid* grid, const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
    const chutedyn_config* config, const chutedyn_controls* controls) {
  return chutedyn_init_controlled_checked(CHUTEDYN_C_ABI_TAG, sim, sizeof(*sim), params, table,
                                          grid, initial_state, config, controls);
}

/* The command of one channel, held from the start of the next step. Outside
 * [-1, 1]: clamped, and the next step's flags have the core's
 * control_command_clamped bit (1u << 15); NaN or infinity:
 * CHUTEDYN_STATUS_CONTROL_COMMAND_NOT_FINITE, the previous command kept; no
 * such channel: CHUTEDYN_STATUS_CONTROL_CHANNEL_INVALID. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_command(chutedyn_sim* sim, uint32_t channel,
                                                    chutedyn_real command);

/* A source of each step's commands: an actuator adapter
 * (port/include/chutedyn/port/actuator_port.h: chutedyn_actuator_adapter_source())
 * or the caller's own. Both functions are required.
 *   begin_step  called once at the start of the step, at now_us (the step's
 *               start time in microseconds, rounded): commands[0, count)
 *               hold the pending commands on entry and this step's on
 *               return. Returns flags: bits 16..31 (the port's,
 *               port/flags.hpp) go into the step's result, the others are
 *               dropped.
 *   end_step    called once after it: kept is nonzero if the step
 *               succeeded (keep what begin_step did), 0 if it failed or
 *               was refused (undo it: the step will be tried again).
 * A command that is not finite fails the step with
 * CHUTEDYN_STATUS_CONTROL_COMMAND_NOT_FINITE; one outside [-1, 1] is
 * clamped and flagged as by chutedyn_command(). */
typedef struct chutedyn_command_source {
  void* context;
  uint32_t (*begin_step)(void* context, uint64_t now_us, uint32_t count, float* commands);
  void (*end_step)(void* context, int kept);
} chutedyn_command_source;

/* The channels' positions and commands at the current time (entries past
 * *count are set to 0); any pointer but sim may be NULL. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_get_controls(
    const chutedyn_sim* sim, chutedyn_real positions[CHUTEDYN_MAX_CONTROL_CHANNELS],
    chutedyn_real commands[CHUTEDYN_MAX_CONTROL_CHANNELS], uint32_t* count);

/* Parameters as the paper's reference values would be filled in: everything
 * zero but the axis ratio (0.5), density (1.225) and gravity (9.80665); the
 * constant-density atmosphere. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_params_defaults(chutedyn_params* params);

/* One step with the wind sample (Earth axes, m/s) as input. On failure the
 * state, time, history and wind samples stay as before the call. result may
 * be NULL. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_step(chutedyn_sim* sim,
                                                 const chutedyn_real wind_earth_m_s[3],
                                                 chutedyn_step_result* result);

/* As chutedyn_step(), with this step's commands from source (see
 * chutedyn_command_source). On failure nothing changes: the source's step
 * is undone (end_step(0)) and the pending commands stay as before the
 * call. A source with a NULL function: CHUTEDYN_STATUS_NULL_ARGUMENT. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_step_commanded(chutedyn_sim* sim,
                                                           const chutedyn_real wind_earth_m_s[3],
                                                           const chutedyn_command_source* source,
                                                           chutedyn_step_result* result);

/* Back to the initial state, time and the initial wind. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_reset(chutedyn_sim* sim);

CHUTEDYN_NODISCARD chutedyn_status chutedyn_get_state(const chutedyn_sim* sim,
                                                      chutedyn_real state[CHUTEDYN_STATE_SIZE]);
/* Replaces the state (time kept) and restarts the history; refused with
 * nothing changed if not finite or at the Euler singularity. */
CHUTEDYN_NODISCARD chutedyn_status
chutedyn_set_state(chutedyn_sim* sim, const chutedyn_real state[CHUTEDYN_STATE_SIZE]);
CHUTEDYN_NODISCARD chutedyn_status chutedyn_get_telemetry(const chutedyn_sim* sim,
                                                          chutedyn_telemetry* telemetry);
/* The local error estimate of the last successful step, per state, and its
 * largest component (either pointer may be NULL); zero after init, reset,
 * set_state and a restart of the history. Computed when called, from what
 * the step kept (the same value whenever it is asked). */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_get_error_estimate(
    const chutedyn_sim* sim, chutedyn_real estimate[CHUTEDYN_STATE_SIZE], chutedyn_real* largest);

/* Snapshots of the complete simulator state, history included. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_snapshot_size(const chutedyn_sim* sim, size_t* bytes);
CHUTEDYN_NODISCARD chutedyn_status chutedyn_snapshot(const chutedyn_sim* sim, void* buffer,
                                                     size_t capacity, size_t* written);
/* Everything is checked before anything changes. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_restore(chutedyn_sim* sim, const void* buffer,
                                                    size_t size);

/* Ends the simulator in the storage and clears its marker (the storage may
 * then be reused or freed; other calls return NOT_INITIALISED). OK if it
 * held a live simulator, CHUTEDYN_STATUS_NOT_INITIALISED if not (the marker
 * is cleared either way). */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_fini(chutedyn_sim* sim);

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_C_API_H */
