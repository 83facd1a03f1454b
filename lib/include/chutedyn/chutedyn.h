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
#ifndef CHUTEDYN_H
#define CHUTEDYN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* 2: chutedyn_params gained atmosphere and origin_altitude_msl_m.
 * 3: chutedyn_params gained equations_of_motion, table_includes_munk_moment
 *    and the plane-symmetry fields.
 * 4: the two-angle aerodynamic grid (chutedyn_init_grid) and its statuses.
 * 5: the error estimate on request (chutedyn_get_error_estimate) in place of
 *    chutedyn_step_result.max_error_estimate. */
#define CHUTEDYN_C_API_VERSION 5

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

/* Storage for one simulator (checked against the library at init). */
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

/* The values of 0..57 are the C++ chutedyn::Status values (status.hpp);
 * from 100 on they belong to the C API. */
typedef enum chutedyn_status {
  CHUTEDYN_STATUS_OK = 0,
  CHUTEDYN_STATUS_CANOPY_NOMINAL_DIAMETER_INVALID = 1,
  CHUTEDYN_STATUS_CANOPY_INFLATED_DIAMETER_INVALID = 2,
  CHUTEDYN_STATUS_CANOPY_APEX_TO_CENTROID_INVALID = 3,
  CHUTEDYN_STATUS_CANOPY_AXIS_RATIO_INVALID = 4,
  CHUTEDYN_STATUS_CANOPY_MASS_INVALID = 5,
  CHUTEDYN_STATUS_CANOPY_INERTIA_EQUATORIAL_INVALID = 6,
  CHUTEDYN_STATUS_CANOPY_INERTIA_AXIAL_INVALID = 7,
  CHUTEDYN_STATUS_APPARENT_MASS_OVERRIDE_INVALID = 8,
  CHUTEDYN_STATUS_PAYLOAD_MASS_INVALID = 9,
  CHUTEDYN_STATUS_PAYLOAD_DISTANCE_INVALID = 10,
  CHUTEDYN_STATUS_PAYLOAD_DRAG_COEFFICIENT_INVALID = 11,
  CHUTEDYN_STATUS_PAYLOAD_REFERENCE_AREA_INVALID = 12,
  CHUTEDYN_STATUS_PAYLOAD_INERTIA_EQUATORIAL_INVALID = 13,
  CHUTEDYN_STATUS_PAYLOAD_INERTIA_AXIAL_INVALID = 14,
  CHUTEDYN_STATUS_AIR_DENSITY_INVALID = 15,
  CHUTEDYN_STATUS_GRAVITY_INVALID = 16,
  CHUTEDYN_STATUS_TOTAL_MASS_NOT_POSITIVE = 17,
  CHUTEDYN_STATUS_PITCH_COUPLING_SINGULAR = 18,
  CHUTEDYN_STATUS_AXIAL_INERTIA_NOT_POSITIVE = 19,
  CHUTEDYN_STATUS_TABLE_TOO_SHORT = 20,
  CHUTEDYN_STATUS_TABLE_TOO_LONG = 21,
  CHUTEDYN_STATUS_TABLE_VALUE_NOT_FINITE = 22,
  CHUTEDYN_STATUS_TABLE_START_NOT_ZERO = 23,
  CHUTEDYN_STATUS_TABLE_NOT_MONOTONIC = 24,
  CHUTEDYN_STATUS_TABLE_END_BELOW_90_DEG = 25,
  CHUTEDYN_STATUS_TABLE_END_ABOVE_180_DEG = 26,
  CHUTEDYN_STATUS_WIND_PARAMETER_INVALID = 27,
  CHUTEDYN_STATUS_WIND_PROFILE_TOO_SHORT = 28,
  CHUTEDYN_STATUS_WIND_PROFILE_TOO_LONG = 29,
  CHUTEDYN_STATUS_WIND_PROFILE_VALUE_NOT_FINITE = 30,
  CHUTEDYN_STATUS_WIND_PROFILE_NOT_MONOTONIC = 31,
  CHUTEDYN_STATUS_TURBULENCE_PARAMETER_INVALID = 32,
  CHUTEDYN_STATUS_WIND_SUM_FULL = 33,
  CHUTEDYN_STATUS_SENSOR_CONFIG_INVALID = 34,
  CHUTEDYN_STATUS_SENSOR_MISSING_READ = 35,
  CHUTEDYN_STATUS_NOT_INITIALISED = 36,
  CHUTEDYN_STATUS_INITIAL_STATE_NOT_FINITE = 37,
  CHUTEDYN_STATUS_STEP_SIZE_INVALID = 38,
  CHUTEDYN_STATUS_EULER_SINGULARITY = 39,
  CHUTEDYN_STATUS_WIND_NOT_FINITE = 40,
  CHUTEDYN_STATUS_STATE_NOT_FINITE = 41,
  CHUTEDYN_STATUS_TOLERANCE_INVALID = 42,
  CHUTEDYN_STATUS_STEP_SIZE_UNDERFLOW = 43,
  CHUTEDYN_STATUS_TIME_NOT_ON_GRID = 44,
  CHUTEDYN_STATUS_SNAPSHOT_BUFFER_TOO_SMALL = 45,
  CHUTEDYN_STATUS_SNAPSHOT_NOT_A_SNAPSHOT = 46,
  CHUTEDYN_STATUS_SNAPSHOT_VERSION_UNSUPPORTED = 47,
  CHUTEDYN_STATUS_SNAPSHOT_PLATFORM_MISMATCH = 48,
  CHUTEDYN_STATUS_SNAPSHOT_CONFIG_MISMATCH = 49,
  CHUTEDYN_STATUS_SNAPSHOT_CORRUPT = 50,
  CHUTEDYN_STATUS_SNAPSHOT_VALUE_INVALID = 51,
  CHUTEDYN_STATUS_WIND_MODE_INVALID = 52,
  CHUTEDYN_STATUS_ATMOSPHERE_INVALID = 53,
  CHUTEDYN_STATUS_ALTITUDE_OUTSIDE_ATMOSPHERE = 54,
  CHUTEDYN_STATUS_TRIM_NOT_CONVERGED = 55,          /* stability.hpp (C++ only) */
  CHUTEDYN_STATUS_EIGENVALUES_NOT_CONVERGED = 56,   /* stability.hpp (C++ only) */
  CHUTEDYN_STATUS_PLANE_SYMMETRY_INVALID = 57,      /* inertia_y, k2, k2p: finite, >= 0 */
  CHUTEDYN_STATUS_EQUATIONS_OF_MOTION_INVALID = 58, /* neither PAPER nor KIRCHHOFF */
  CHUTEDYN_STATUS_AERO_GRID_SHAPE_INVALID = 59,     /* chutedyn_init_grid: the grid's checks */
  CHUTEDYN_STATUS_AERO_GRID_VALUE_NOT_FINITE = 60,
  CHUTEDYN_STATUS_AERO_GRID_ALPHA_INVALID = 61,
  CHUTEDYN_STATUS_AERO_GRID_AZIMUTH_INVALID = 62,
  CHUTEDYN_STATUS_AERO_GRID_POLE_NOT_UNIQUE = 63,
  CHUTEDYN_STATUS_AERO_GRID_NOT_PLANE_SYMMETRIC = 64,

  /* C API only */
  CHUTEDYN_STATUS_NULL_ARGUMENT = 100,        /* a required pointer is NULL */
  CHUTEDYN_STATUS_SCALAR_MISMATCH = 101,      /* header's chutedyn_real != library's scalar */
  CHUTEDYN_STATUS_API_VERSION_MISMATCH = 102, /* header and library API versions differ */
  CHUTEDYN_STATUS_STORAGE_TOO_SMALL = 103,    /* storage smaller than the library needs */
  CHUTEDYN_STATUS_STORAGE_MISALIGNED = 104,   /* storage not aligned to CHUTEDYN_SIM_ALIGN */
  CHUTEDYN_STATUS_TABLE_POINTER_NULL = 105    /* table count > 0 but an array is NULL */
} chutedyn_status;

/* Never NULL; "unknown status" for a value that is none of the above. */
const char* chutedyn_status_name(chutedyn_status status);

/* The scalar the library was compiled for: 4 (float) or 8 (double). */
uint32_t chutedyn_library_scalar_bytes(void);

typedef struct chutedyn_params {
  /* canopy */
  chutedyn_real nominal_diameter_m;   /* D0 */
  chutedyn_real inflated_diameter_m;  /* Dp */
  chutedyn_real apex_to_centroid_m;   /* d */
  chutedyn_real ellipsoid_axis_ratio; /* beta, (0, 1]; 0.5 for the paper's canopies */
  chutedyn_real canopy_mass_kg;
  chutedyn_real canopy_inertia_equatorial_kg_m2;
  chutedyn_real canopy_inertia_axial_kg_m2;
  int override_apparent_mass;     /* nonzero: use k1, k3, k1p, k3p below */
  chutedyn_real k1, k3, k1p, k3p; /* apparent-mass coefficients (override only) */
  /* payload */
  chutedyn_real payload_mass_kg;
  chutedyn_real payload_distance_m; /* l, from C along +z */
  chutedyn_real payload_drag_coefficient;
  chutedyn_real payload_reference_area_m2;
  chutedyn_real payload_inertia_equatorial_kg_m2;
  chutedyn_real payload_inertia_axial_kg_m2;
  /* environment */
  chutedyn_real air_density_kg_m3;     /* 1.225 at sea level (the constant-density model's) */
  chutedyn_real gravity_m_s2;          /* 9.80665 */
  int32_t atmosphere;                  /* a chutedyn_atmosphere: CONSTANT_DENSITY (0) or US1976 */
  chutedyn_real origin_altitude_msl_m; /* US1976: altitude above mean sea level of z1 = 0 */
  /* equations of motion (lib/docs/kirchhoff.md) */
  int32_t equations_of_motion;        /* a chutedyn_equations_of_motion: PAPER (0) or KIRCHHOFF */
  int32_t table_includes_munk_moment; /* KIRCHHOFF only: nonzero if the table's CM holds it */
  /* plane symmetry (lib/docs/plane_symmetry.md) */
  int32_t plane_symmetric;              /* nonzero: the y axis's own values below */
  chutedyn_real canopy_inertia_y_kg_m2; /* own inertia about y (canopy_inertia_equatorial: x) */
  chutedyn_real k2, k2p;                /* apparent mass along and about y */
} chutedyn_params;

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

/* The canopy's table: count points, caller's arrays (copied at init). */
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

/* The step's error estimate is not part of its result: it is computed on
 * request (chutedyn_get_error_estimate), so a step costs nothing for it. */
typedef struct chutedyn_step_result {
  chutedyn_status status;
  uint32_t flags; /* step flag bits (see status.hpp step_flag, wind_flag) */
} chutedyn_step_result;

/* Same layout as chutedyn::Telemetry<Scalar> (telemetry.hpp). */
typedef struct chutedyn_telemetry {
  uint64_t step_count;
  double time_s;
  chutedyn_real state[CHUTEDYN_STATE_SIZE];
  chutedyn_real attitude_rad;
  chutedyn_real alpha_c_rad;
  chutedyn_real alpha_p_rad;
  chutedyn_real airspeed_c_m_s;
  chutedyn_real airspeed_p_m_s;
  chutedyn_real force_body_n[3];
  chutedyn_real moment_body_n_m[3];
  chutedyn_real max_error_estimate;
  uint32_t flags;
  uint32_t status; /* a chutedyn_status value */
} chutedyn_telemetry;

/* Checks the header against the library, the parameters, table and config,
 * computes the model and evaluates the derivatives at the initial state.
 * On any failure *sim is left uninitialised (other calls then return
 * CHUTEDYN_STATUS_NOT_INITIALISED). Call through chutedyn_init(). */
chutedyn_status chutedyn_init_checked(uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes,
                                      const chutedyn_params* params, const chutedyn_table* table,
                                      const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                                      const chutedyn_config* config);

static inline chutedyn_status chutedyn_init(chutedyn_sim* sim, const chutedyn_params* params,
                                            const chutedyn_table* table,
                                            const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                                            const chutedyn_config* config) {
  return chutedyn_init_checked(CHUTEDYN_C_ABI_TAG, sim, sizeof(*sim), params, table, initial_state,
                               config);
}

/* As chutedyn_init(), with aerodynamic data over two angles (the incidence
 * and the azimuth of the cross-flow) in place of the single-angle table.
 * The grid's arrays are viewed, not copied (see chutedyn_aero_grid). */
chutedyn_status chutedyn_init_grid_checked(uint32_t abi_tag, chutedyn_sim* sim,
                                           size_t storage_bytes, const chutedyn_params* params,
                                           const chutedyn_aero_grid* grid,
                                           const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                                           const chutedyn_config* config);

static inline chutedyn_status chutedyn_init_grid(
    chutedyn_sim* sim, const chutedyn_params* params, const chutedyn_aero_grid* grid,
    const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE], const chutedyn_config* config) {
  return chutedyn_init_grid_checked(CHUTEDYN_C_ABI_TAG, sim, sizeof(*sim), params, grid,
                                    initial_state, config);
}

/* Parameters as the paper's reference values would be filled in: everything
 * zero but the axis ratio (0.5), density (1.225) and gravity (9.80665); the
 * constant-density atmosphere. */
chutedyn_status chutedyn_params_defaults(chutedyn_params* params);

/* One step with the wind sample (Earth axes, m/s) as input. On failure the
 * state, time, history and wind samples stay as before the call. result may
 * be NULL. */
chutedyn_status chutedyn_step(chutedyn_sim* sim, const chutedyn_real wind_earth_m_s[3],
                              chutedyn_step_result* result);

/* Back to the initial state, time and the initial wind. */
chutedyn_status chutedyn_reset(chutedyn_sim* sim);

chutedyn_status chutedyn_get_state(const chutedyn_sim* sim,
                                   chutedyn_real state[CHUTEDYN_STATE_SIZE]);
/* Replaces the state (time kept) and restarts the history; refused with
 * nothing changed if not finite or at the Euler singularity. */
chutedyn_status chutedyn_set_state(chutedyn_sim* sim,
                                   const chutedyn_real state[CHUTEDYN_STATE_SIZE]);
chutedyn_status chutedyn_get_telemetry(const chutedyn_sim* sim, chutedyn_telemetry* telemetry);
/* The local error estimate of the last successful step, per state, and its
 * largest component (either pointer may be NULL); zero after init, reset,
 * set_state and a restart of the history. Computed when called, from what
 * the step kept (the same value whenever it is asked). */
chutedyn_status chutedyn_get_error_estimate(const chutedyn_sim* sim,
                                            chutedyn_real estimate[CHUTEDYN_STATE_SIZE],
                                            chutedyn_real* largest);

/* Snapshots of the complete simulator state, history included. */
chutedyn_status chutedyn_snapshot_size(const chutedyn_sim* sim, size_t* bytes);
chutedyn_status chutedyn_snapshot(const chutedyn_sim* sim, void* buffer, size_t capacity,
                                  size_t* written);
/* Everything is checked before anything changes. */
chutedyn_status chutedyn_restore(chutedyn_sim* sim, const void* buffer, size_t size);

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_H */
