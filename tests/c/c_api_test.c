/* The C API (lib/include/chutedyn/c_api.h) from real C, compiled as C99:
 * a drop in a steady wind against its physical limit, every error path of
 * every call, snapshot and restore bit for bit, and the "nothing lost" rule
 * on failed steps. Prints the number of checks; fails if any failed or if
 * fewer ran than expected. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "chutedyn/c_api.h"

static const double kPi = 3.14159265358979323846;

/* The flat circular canopy's table at 0, 20, ..., 90 deg (flat-circular.csv). */
static chutedyn_real alpha[6], cl[6] = {0.0f, -0.2975f, -0.3117f, -0.3201f, -0.2697f, -0.08f},
                               cd[6] = {0.8f, 0.7005f, 0.6399f, 0.567f, 0.4328f, 0.31f},
                               cm[6] = {0.0f, -0.026f, 0.0325f, 0.0775f, 0.156f, 0.2015f};

static chutedyn_table table_of(size_t count) {
  chutedyn_table t;
  t.count = count;
  t.alpha_rad = alpha;
  t.cl = cl;
  t.cd = cd;
  t.cm_apex = cm;
  return t;
}

static chutedyn_params flat_circular(void) {
  chutedyn_params p;
  CHECK_STATUS(chutedyn_params_defaults(&p), CHUTEDYN_STATUS_OK);
  p.nominal_diameter_m = 7.32f;
  p.inflated_diameter_m = 4.9776f;
  p.apex_to_centroid_m = 1.2444f;
  p.canopy_mass_kg = 8.0f;
  p.canopy_inertia_equatorial_kg_m2 = 12.0f;
  p.canopy_inertia_axial_kg_m2 = 20.0f;
  p.payload_mass_kg = 100.0f;
  p.payload_distance_m = 4.5f;
  p.payload_drag_coefficient = 0.9f;
  p.payload_reference_area_m2 = 0.25f;
  p.payload_inertia_equatorial_kg_m2 = 8.0f;
  p.payload_inertia_axial_kg_m2 = 2.0f;
  return p;
}

static chutedyn_config config_of(chutedyn_real step_s, chutedyn_wind_mode mode) {
  chutedyn_config c;
  memset(&c, 0, sizeof c);
  c.step_s = step_s;
  c.start_time_s = 0;
  c.wind_mode = (int32_t)mode;
  return c;
}

static void initial_of(chutedyn_real y[CHUTEDYN_STATE_SIZE]) {
  int i;
  for (i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
    y[i] = 0;
  y[CHUTEDYN_W] = 30.0f;
  y[CHUTEDYN_THETA] = (chutedyn_real)(30.0 * kPi / 180.0);
}

/* CRC-32 (IEEE), to forge a snapshot whose CRC is right but whose values are not. */
static uint32_t crc32_of(const unsigned char* p, size_t n) {
  uint32_t crc = 0xFFFFFFFFu;
  size_t i;
  int b;
  for (i = 0; i < n; ++i) {
    crc ^= p[i];
    for (b = 0; b < 8; ++b)
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

static chutedyn_sim sim;
/* The second simulator's storage also serves, before it is first used, as
 * the misaligned storage of test_init_errors: one buffer less, so that the
 * test fits a 16 KiB part's RAM (the Cortex-M0 target). */
static union {
  chutedyn_sim sim;
  unsigned char raw[sizeof(chutedyn_sim) + 32];
} spare;
static chutedyn_sim* const other = &spare.sim;
static unsigned char snap[CHUTEDYN_SNAPSHOT_MAX_BYTES], forged[CHUTEDYN_SNAPSHOT_MAX_BYTES];

/* The number of shared statuses, from their list. */
#define COUNT_STATUS(c_name, name, value, text) +1
enum { kSharedStatuses = 0 CHUTEDYN_STATUS_LIST(COUNT_STATUS) };
#undef COUNT_STATUS

static void test_status_names(void) {
  int v, unknown = 0;
  for (v = 0; v < kSharedStatuses; ++v) {
    const char* name = chutedyn_status_name((chutedyn_status)v);
    if (name == NULL || strcmp(name, "unknown status") == 0) ++unknown;
  }
  for (v = 100; v <= 105; ++v) {
    const char* name = chutedyn_status_name((chutedyn_status)v);
    if (name == NULL || strcmp(name, "unknown status") == 0) ++unknown;
  }
  CHECK(unknown == 0);
  /* Outside the list (below it, in the gap before the C-only ones, above them). */
  CHECK(strcmp(chutedyn_status_name((chutedyn_status)-1), "unknown status") == 0);
  CHECK(strcmp(chutedyn_status_name((chutedyn_status)kSharedStatuses), "unknown status") == 0);
  CHECK(strcmp(chutedyn_status_name((chutedyn_status)106), "unknown status") == 0);
  CHECK(strcmp(chutedyn_status_name(CHUTEDYN_STATUS_OK), "ok") == 0);
  CHECK(strcmp(chutedyn_status_name((chutedyn_status)kSharedStatuses), "unknown status") == 0);
  CHECK(strcmp(chutedyn_status_name((chutedyn_status)99), "unknown status") == 0);
  CHECK(strstr(chutedyn_status_name(CHUTEDYN_STATUS_TABLE_NOT_MONOTONIC), "strictly increasing") !=
        NULL);
  CHECK(chutedyn_library_scalar_bytes() == sizeof(chutedyn_real));
  CHECK_STATUS(chutedyn_params_defaults(NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
}

static void test_init_errors(void) {
  chutedyn_params p = flat_circular();
  chutedyn_table t = table_of(6);
  chutedyn_config c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_RAMP);
  chutedyn_real y[CHUTEDYN_STATE_SIZE], w[3] = {0, 0, 0}, state[CHUTEDYN_STATE_SIZE];
  unsigned char* raw = spare.raw;
  chutedyn_telemetry tm;
  size_t n = 0;
  initial_of(y);

  /* Header and storage. */
  CHECK_STATUS(chutedyn_init_checked(((CHUTEDYN_C_API_VERSION + 1u) << 8) | sizeof(chutedyn_real),
                                     &sim, sizeof sim, &p, &t, y, &c),
               CHUTEDYN_STATUS_API_VERSION_MISMATCH);
  CHECK_STATUS(
      chutedyn_init_checked(((unsigned)CHUTEDYN_C_API_VERSION << 8) | (12u - sizeof(chutedyn_real)),
                            &sim, sizeof sim, &p, &t, y, &c),
      CHUTEDYN_STATUS_SCALAR_MISMATCH);
  CHECK_STATUS(chutedyn_init(NULL, &p, &t, y, &c), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_init_checked(CHUTEDYN_C_ABI_TAG, &sim, 64, &p, &t, y, &c),
               CHUTEDYN_STATUS_STORAGE_TOO_SMALL);
  CHECK_STATUS(chutedyn_init_checked(CHUTEDYN_C_ABI_TAG, (chutedyn_sim*)(void*)(raw + 1),
                                     sizeof sim, &p, &t, y, &c),
               CHUTEDYN_STATUS_STORAGE_MISALIGNED);
  CHECK_STATUS(chutedyn_init(&sim, NULL, &t, y, &c), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_init(&sim, &p, NULL, y, &c), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, NULL, &c), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);

  /* A failed init leaves nothing usable behind. */
  CHECK_STATUS(chutedyn_step(&sim, w, NULL), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_reset(&sim), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_get_state(&sim, state), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_set_state(&sim, y), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_get_telemetry(&sim, &tm), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_snapshot_size(&sim, &n), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_snapshot(&sim, snap, sizeof snap, &n), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_restore(&sim, snap, sizeof snap), CHUTEDYN_STATUS_NOT_INITIALISED);

  /* Table. */
  t.alpha_rad = NULL;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_POINTER_NULL);
  t = table_of(1);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_TOO_SHORT);
  t = table_of(CHUTEDYN_TABLE_MAX_POINTS + 1);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_TOO_LONG);
  t = table_of(6);
  alpha[3] = alpha[2];
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_NOT_MONOTONIC);
  alpha[3] = (chutedyn_real)(40.0 * kPi / 180.0);
  cd[2] = (chutedyn_real)NAN;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_VALUE_NOT_FINITE);
  cd[2] = 0.6399f;
  alpha[0] = 0.01f;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_START_NOT_ZERO);
  alpha[0] = 0;
  t = table_of(5); /* ends at 60 deg */
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_END_BELOW_90_DEG);
  alpha[5] = (chutedyn_real)(190.0 * kPi / 180.0);
  t = table_of(6);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TABLE_END_ABOVE_180_DEG);
  alpha[5] = (chutedyn_real)(kPi / 2.0);

  /* Every parameter that can be wrong on its own. */
  {
    struct {
      chutedyn_real* field;
      chutedyn_real bad;
      chutedyn_status expected;
    } cases[16];
    int i, k = 0;
#define BAD(f, v, s)                 \
  do {                               \
    cases[k].field = &p.f;           \
    cases[k].bad = (chutedyn_real)v; \
    cases[k].expected = s;           \
    ++k;                             \
  } while (0)
    BAD(nominal_diameter_m, 0, CHUTEDYN_STATUS_CANOPY_NOMINAL_DIAMETER_INVALID);
    BAD(inflated_diameter_m, NAN, CHUTEDYN_STATUS_CANOPY_INFLATED_DIAMETER_INVALID);
    BAD(apex_to_centroid_m, -1, CHUTEDYN_STATUS_CANOPY_APEX_TO_CENTROID_INVALID);
    BAD(ellipsoid_axis_ratio, 1.5, CHUTEDYN_STATUS_CANOPY_AXIS_RATIO_INVALID);
    BAD(canopy_mass_kg, -1, CHUTEDYN_STATUS_CANOPY_MASS_INVALID);
    BAD(canopy_inertia_equatorial_kg_m2, INFINITY,
        CHUTEDYN_STATUS_CANOPY_INERTIA_EQUATORIAL_INVALID);
    BAD(canopy_inertia_axial_kg_m2, -1, CHUTEDYN_STATUS_CANOPY_INERTIA_AXIAL_INVALID);
    BAD(payload_mass_kg, -1, CHUTEDYN_STATUS_PAYLOAD_MASS_INVALID);
    BAD(payload_distance_m, -1, CHUTEDYN_STATUS_PAYLOAD_DISTANCE_INVALID);
    BAD(payload_drag_coefficient, -1, CHUTEDYN_STATUS_PAYLOAD_DRAG_COEFFICIENT_INVALID);
    BAD(payload_reference_area_m2, NAN, CHUTEDYN_STATUS_PAYLOAD_REFERENCE_AREA_INVALID);
    BAD(payload_inertia_equatorial_kg_m2, -1, CHUTEDYN_STATUS_PAYLOAD_INERTIA_EQUATORIAL_INVALID);
    BAD(payload_inertia_axial_kg_m2, -1, CHUTEDYN_STATUS_PAYLOAD_INERTIA_AXIAL_INVALID);
    BAD(air_density_kg_m3, -1, CHUTEDYN_STATUS_AIR_DENSITY_INVALID);
    BAD(gravity_m_s2, NAN, CHUTEDYN_STATUS_GRAVITY_INVALID);
    BAD(k1, -1, CHUTEDYN_STATUS_APPARENT_MASS_OVERRIDE_INVALID);
#undef BAD
    for (i = 0; i < k; ++i) {
      const chutedyn_real keep = *cases[i].field;
      p.override_apparent_mass = cases[i].field == &p.k1;
      *cases[i].field = cases[i].bad;
      CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), cases[i].expected);
      *cases[i].field = keep;
      p.override_apparent_mass = 0;
    }
    p.canopy_mass_kg = 0;
    p.payload_mass_kg = 0;
    CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_TOTAL_MASS_NOT_POSITIVE);
    p = flat_circular();
  }

  /* Configuration and initial state. */
  c.step_s = 0;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_STEP_SIZE_INVALID);
  c.step_s = (chutedyn_real)NAN;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_STEP_SIZE_INVALID);
  c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_RAMP);
  c.wind_mode = 7;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_WIND_MODE_INVALID);
  c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_RAMP);
  c.initial_wind_earth_m_s[1] = (chutedyn_real)INFINITY;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_WIND_NOT_FINITE);
  c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_RAMP);
  y[CHUTEDYN_P] = (chutedyn_real)NAN;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_INITIAL_STATE_NOT_FINITE);
  initial_of(y);
  y[CHUTEDYN_THETA] = (chutedyn_real)(kPi / 2.0);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_EULER_SINGULARITY);
  initial_of(y);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
}

/* A 60 s descent in a steady 5 m/s wind from the north (x): the canopy
 * drifts with the air, so after the transient its horizontal velocity is
 * the wind's and it has drifted almost wind x time; it descends at its
 * terminal rate. Hold and ramp modes agree exactly for a constant wind. */
static void test_steady_wind_drift(void) {
  chutedyn_params p = flat_circular();
  chutedyn_table t = table_of(6);
  chutedyn_config ramp = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_RAMP);
  chutedyn_config hold = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_HOLD);
  chutedyn_real y[CHUTEDYN_STATE_SIZE], a[CHUTEDYN_STATE_SIZE], b[CHUTEDYN_STATE_SIZE];
  chutedyn_real w[3] = {5.0f, 0.0f, 0.0f}, x_at_50 = 0;
  chutedyn_step_result r;
  chutedyn_telemetry tm;
  int i, failed = 0;
  initial_of(y);
  ramp.initial_wind_earth_m_s[0] = hold.initial_wind_earth_m_s[0] = 5.0f;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &ramp), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &hold), CHUTEDYN_STATUS_OK);
  for (i = 0; i < 6000; ++i) {
    if (chutedyn_step(&sim, w, &r) != CHUTEDYN_STATUS_OK || r.status != CHUTEDYN_STATUS_OK)
      ++failed;
    if (chutedyn_step(other, w, NULL) != CHUTEDYN_STATUS_OK) ++failed;
    if (i == 4999) {
      CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
      x_at_50 = a[CHUTEDYN_X1];
    }
  }
  CHECK(failed == 0);
  /* The error estimate on request: its largest component is the array's. */
  {
    chutedyn_real estimate[CHUTEDYN_STATE_SIZE], largest = -1, top = 0;
    CHECK_STATUS(chutedyn_get_error_estimate(&sim, estimate, &largest), CHUTEDYN_STATUS_OK);
    for (i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
      if (estimate[i] > top) top = estimate[i];
    CHECK(largest == top);
    CHECK((double)largest > 0 && (double)largest < 1e-3);
    CHECK_STATUS(chutedyn_get_error_estimate(&sim, NULL, NULL), CHUTEDYN_STATUS_OK);
    CHECK_STATUS(chutedyn_get_error_estimate(NULL, estimate, &largest),
                 CHUTEDYN_STATUS_NULL_ARGUMENT);
  }
  CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_state(other, b), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(a, b, sizeof a) == 0);
  /* A copy of a live storage is no simulator (it would view the original's
   * table): refused, and the original flies on. */
  memcpy(other, &sim, sizeof sim);
  CHECK_STATUS(chutedyn_step(other, w, NULL), CHUTEDYN_STATUS_NOT_INITIALISED);
  CHECK_STATUS(chutedyn_get_state(other, b), CHUTEDYN_STATUS_NOT_INITIALISED);
  /* The last 10 s: the drift rate is the wind's (within 1 %: the attitude
   * oscillation moves the centroid a little). */
  CHECK(fabs((double)(a[CHUTEDYN_X1] - x_at_50) / 10.0 - 5.0) < 0.05);
  CHECK(fabs((double)a[CHUTEDYN_Y1]) < 1.0);
  CHECK(chutedyn_get_telemetry(&sim, &tm) == CHUTEDYN_STATUS_OK);
  CHECK(tm.step_count == 6000u);
  CHECK(fabs(tm.time_s - 6000.0 * (double)ramp.step_s) < 1e-9);
  CHECK(memcmp(tm.state, a, sizeof a) == 0);
  CHECK(tm.status == CHUTEDYN_STATUS_OK);
  /* Airspeed ~ the terminal descent rate of this canopy: 6 to 9 m/s. */
  CHECK((double)tm.airspeed_c_m_s > 6.0 && (double)tm.airspeed_c_m_s < 9.0);
  CHECK((double)tm.alpha_c_rad >= 0 && (double)tm.alpha_c_rad <= kPi);
  CHECK((double)tm.attitude_rad >= 0 && (double)tm.attitude_rad < 0.7);
  /* Reset: back to the initial state and time. */
  CHECK_STATUS(chutedyn_reset(&sim), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(a, y, sizeof a) == 0);
  CHECK_STATUS(chutedyn_get_telemetry(&sim, &tm), CHUTEDYN_STATUS_OK);
  CHECK(tm.step_count == 0u && tm.time_s == 0.0);
}

/* Failed steps change nothing: a NaN wind, then the singularity; the run
 * goes on exactly as one that never saw them. */
static void test_failed_steps_keep_everything(void) {
  chutedyn_params p = flat_circular();
  chutedyn_table t = table_of(6);
  chutedyn_config c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_RAMP);
  chutedyn_real y[CHUTEDYN_STATE_SIZE], a[CHUTEDYN_STATE_SIZE], b[CHUTEDYN_STATE_SIZE],
      before[CHUTEDYN_STATE_SIZE];
  chutedyn_real w[3] = {1.0f, 2.0f, 0.0f}, bad[3] = {0.0f, (chutedyn_real)NAN, 0.0f};
  chutedyn_step_result r;
  chutedyn_telemetry tm;
  int i;
  initial_of(y);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  for (i = 0; i < 300; ++i) {
    w[0] = (chutedyn_real)(1.0 + 0.5 * sin(0.05 * i)); /* a live, varying wind */
    CHECK_STATUS(chutedyn_step(&sim, w, NULL), CHUTEDYN_STATUS_OK);
    CHECK_STATUS(chutedyn_step(other, w, NULL), CHUTEDYN_STATUS_OK);
    if (i == 150) {
      CHECK_STATUS(chutedyn_get_state(&sim, before), CHUTEDYN_STATUS_OK);
      CHECK_STATUS(chutedyn_step(&sim, bad, &r), CHUTEDYN_STATUS_WIND_NOT_FINITE);
      CHECK(r.status == CHUTEDYN_STATUS_WIND_NOT_FINITE);
      CHECK_STATUS(chutedyn_step(&sim, NULL, NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
      CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
      CHECK(memcmp(a, before, sizeof a) == 0);
      CHECK_STATUS(chutedyn_get_telemetry(&sim, &tm), CHUTEDYN_STATUS_OK);
      CHECK(tm.step_count == 151u && tm.status == CHUTEDYN_STATUS_WIND_NOT_FINITE);
    }
  }
  CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_state(other, b), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(a, b, sizeof a) == 0);

  /* Just short of theta = 90 deg and pitching up fast: the step crosses it. */
  a[CHUTEDYN_THETA] = (chutedyn_real)(kPi / 2.0 - 0.002);
  a[CHUTEDYN_Q] = 2.0f;
  CHECK_STATUS(chutedyn_set_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_step(&sim, w, &r), CHUTEDYN_STATUS_EULER_SINGULARITY);
  CHECK_STATUS(chutedyn_get_state(&sim, b), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(a, b, sizeof a) == 0);
  /* set_state refuses bad states and keeps the current one. */
  a[CHUTEDYN_U] = (chutedyn_real)NAN;
  CHECK_STATUS(chutedyn_set_state(&sim, a), CHUTEDYN_STATUS_INITIAL_STATE_NOT_FINITE);
  a[CHUTEDYN_U] = 0;
  a[CHUTEDYN_Q] = 0;
  a[CHUTEDYN_THETA] = (chutedyn_real)(kPi / 2.0);
  CHECK_STATUS(chutedyn_set_state(&sim, a), CHUTEDYN_STATUS_EULER_SINGULARITY);
  CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(a, b, sizeof a) == 0);
  CHECK_STATUS(chutedyn_set_state(&sim, NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_get_state(&sim, NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_get_state(NULL, a), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_get_telemetry(&sim, NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_reset(NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
}

/* Snapshot at step 100 of a gusty run, go on 200 steps, restore, repeat the
 * 200 steps: the same bits. Then every way a buffer can be wrong. */
static void test_snapshots(void) {
  chutedyn_params p = flat_circular();
  chutedyn_table t = table_of(6);
  chutedyn_config c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_RAMP);
  chutedyn_config c2 = config_of((chutedyn_real)0.02, CHUTEDYN_WIND_RAMP);
  chutedyn_real y[CHUTEDYN_STATE_SIZE], first[CHUTEDYN_STATE_SIZE], again[CHUTEDYN_STATE_SIZE],
      now[CHUTEDYN_STATE_SIZE], w[3];
  chutedyn_telemetry tm1, tm2;
  size_t size = 0, written = 0;
  int i;
  initial_of(y);
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  for (i = 0; i < 100; ++i) {
    w[0] = (chutedyn_real)(3.0 * sin(0.1 * i));
    w[1] = 1.0f;
    w[2] = 0;
    CHECK_STATUS(chutedyn_step(&sim, w, NULL), CHUTEDYN_STATUS_OK);
  }
  CHECK_STATUS(chutedyn_snapshot_size(&sim, &size), CHUTEDYN_STATUS_OK);
  CHECK(size > 32 && size <= CHUTEDYN_SNAPSHOT_MAX_BYTES);
  CHECK_STATUS(chutedyn_snapshot(&sim, snap, size - 1, &written),
               CHUTEDYN_STATUS_SNAPSHOT_BUFFER_TOO_SMALL);
  CHECK(written == 0);
  CHECK_STATUS(chutedyn_snapshot(&sim, NULL, size, &written), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_snapshot_size(&sim, NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_snapshot(&sim, snap, sizeof snap, &written), CHUTEDYN_STATUS_OK);
  CHECK(written == size);
  for (i = 100; i < 300; ++i) {
    w[0] = (chutedyn_real)(3.0 * sin(0.1 * i));
    CHECK_STATUS(chutedyn_step(&sim, w, NULL), CHUTEDYN_STATUS_OK);
  }
  CHECK_STATUS(chutedyn_get_state(&sim, first), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_telemetry(&sim, &tm1), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_restore(&sim, snap, size), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_telemetry(&sim, &tm2), CHUTEDYN_STATUS_OK);
  CHECK(tm2.step_count == 100u);
  for (i = 100; i < 300; ++i) {
    w[0] = (chutedyn_real)(3.0 * sin(0.1 * i));
    CHECK_STATUS(chutedyn_step(&sim, w, NULL), CHUTEDYN_STATUS_OK);
  }
  CHECK_STATUS(chutedyn_get_state(&sim, again), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_telemetry(&sim, &tm2), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(first, again, sizeof first) == 0);
  CHECK(memcmp(&tm1, &tm2, sizeof tm1) == 0);

  /* Into a second simulator initialised the same way (a restart after a
   * reboot): the same bits too. */
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_restore(other, snap, size), CHUTEDYN_STATUS_OK);
  for (i = 100; i < 300; ++i) {
    w[0] = (chutedyn_real)(3.0 * sin(0.1 * i));
    CHECK_STATUS(chutedyn_step(other, w, NULL), CHUTEDYN_STATUS_OK);
  }
  CHECK_STATUS(chutedyn_get_state(other, again), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(first, again, sizeof first) == 0);

  /* Refusals: each leaves the simulator as it was. */
  CHECK_STATUS(chutedyn_get_state(&sim, now), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c2), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_restore(other, snap, size), CHUTEDYN_STATUS_SNAPSHOT_CONFIG_MISMATCH);
  CHECK_STATUS(chutedyn_restore(&sim, NULL, size), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_restore(&sim, snap, 10), CHUTEDYN_STATUS_SNAPSHOT_NOT_A_SNAPSHOT);
  CHECK_STATUS(chutedyn_restore(&sim, snap, size - 4), CHUTEDYN_STATUS_SNAPSHOT_CORRUPT);
  memcpy(forged, snap, size);
  forged[0] ^= 0xFFu; /* magic */
  CHECK_STATUS(chutedyn_restore(&sim, forged, size), CHUTEDYN_STATUS_SNAPSHOT_NOT_A_SNAPSHOT);
  memcpy(forged, snap, size);
  forged[4] = 99; /* format version */
  CHECK_STATUS(chutedyn_restore(&sim, forged, size), CHUTEDYN_STATUS_SNAPSHOT_VERSION_UNSUPPORTED);
  memcpy(forged, snap, size);
  forged[6] = (unsigned char)(12u - sizeof(chutedyn_real)); /* the other scalar */
  CHECK_STATUS(chutedyn_restore(&sim, forged, size), CHUTEDYN_STATUS_SNAPSHOT_PLATFORM_MISMATCH);
  memcpy(forged, snap, size);
  forged[7] = 3; /* byte order */
  CHECK_STATUS(chutedyn_restore(&sim, forged, size), CHUTEDYN_STATUS_SNAPSHOT_PLATFORM_MISMATCH);
  memcpy(forged, snap, size);
  forged[size - 1] ^= 0x01u; /* one bit of the payload */
  CHECK_STATUS(chutedyn_restore(&sim, forged, size), CHUTEDYN_STATUS_SNAPSHOT_CORRUPT);
  {
    /* A NaN in u (payload: steps u64, cos-theta sign, then the state) with
     * a correct CRC: caught by the value check. */
    const chutedyn_real nan = (chutedyn_real)NAN;
    uint32_t crc;
    memcpy(forged, snap, size);
    memcpy(forged + 32 + 8 + sizeof(chutedyn_real), &nan, sizeof nan);
    crc = crc32_of(forged + 32, size - 32);
    memcpy(forged + 12, &crc, 4);
    CHECK_STATUS(chutedyn_restore(&sim, forged, size), CHUTEDYN_STATUS_SNAPSHOT_VALUE_INVALID);
  }
  CHECK_STATUS(chutedyn_get_state(&sim, again), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(now, again, sizeof now) == 0);
}

/* The standard atmosphere through the C API: at 10 km the density is
 * 0.41351 kg/m^3 (the 1976 table), so the terminal descent rate is
 * sqrt(1.225 / 0.41351) = 1.7212 times the sea-level one; 60 s from 10 km
 * descends about 700 m, where the density is 8 % higher: the rate at the end
 * is within 5 % of the 10 km value and clearly above sea level's. */
static void test_standard_atmosphere(void) {
  chutedyn_params p = flat_circular();
  chutedyn_table t = table_of(6);
  chutedyn_config c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_HOLD);
  chutedyn_real y[CHUTEDYN_STATE_SIZE], a[CHUTEDYN_STATE_SIZE], b[CHUTEDYN_STATE_SIZE];
  chutedyn_real w[3] = {0, 0, 0};
  double ratio;
  int i, failed = 0;
  initial_of(y);
  y[CHUTEDYN_THETA] = 0;
  y[CHUTEDYN_W] = 7.0f;
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK); /* sea level */
  p.atmosphere = CHUTEDYN_ATMOSPHERE_US1976;
  p.origin_altitude_msl_m = 10000.0f;
  y[CHUTEDYN_W] = 12.0f;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  for (i = 0; i < 6000; ++i) {
    if (chutedyn_step(&sim, w, NULL) != CHUTEDYN_STATUS_OK) ++failed;
    if (chutedyn_step(other, w, NULL) != CHUTEDYN_STATUS_OK) ++failed;
  }
  CHECK(failed == 0);
  CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_state(other, b), CHUTEDYN_STATUS_OK);
  ratio = (double)a[CHUTEDYN_W] / (double)b[CHUTEDYN_W];
  CHECK(ratio > 1.7212 / 1.05 && ratio < 1.7212);
  CHECK((double)a[CHUTEDYN_Z1] > 600 && (double)a[CHUTEDYN_Z1] < 800);
  /* A model number that is not one, and a release above 20 km. */
  p.atmosphere = 7;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_ATMOSPHERE_INVALID);
  p.atmosphere = CHUTEDYN_ATMOSPHERE_US1976;
  p.origin_altitude_msl_m = 25000.0f;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_ALTITUDE_OUTSIDE_ATMOSPHERE);
}

/* Kirchhoff's equations and plane symmetry through the C API. With k1 = k3
 * in still air Kirchhoff's equations are the paper's (to rounding); with
 * Lamb's k3 = 1.115 against k1 = 0.31 the Munk moment changes the swing.
 * A plane-symmetric canopy whose y values equal its x values flies the
 * axisymmetric canopy's drop bit for bit. */
static void fly_both(int steps, chutedyn_real a[CHUTEDYN_STATE_SIZE],
                     chutedyn_real b[CHUTEDYN_STATE_SIZE]) {
  const chutedyn_real w[3] = {0, 0, 0};
  int i, failed = 0;
  for (i = 0; i < steps; ++i) {
    if (chutedyn_step(&sim, w, NULL) != CHUTEDYN_STATUS_OK) ++failed;
    if (chutedyn_step(other, w, NULL) != CHUTEDYN_STATUS_OK) ++failed;
  }
  CHECK(failed == 0);
  CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_state(other, b), CHUTEDYN_STATUS_OK);
}

static void test_equations_and_plane_symmetry(void) {
  chutedyn_params p = flat_circular();
  chutedyn_table t = table_of(6);
  chutedyn_config c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_HOLD);
  chutedyn_real y[CHUTEDYN_STATE_SIZE], a[CHUTEDYN_STATE_SIZE], b[CHUTEDYN_STATE_SIZE];
  const double tol = sizeof(chutedyn_real) == 4 ? 1e-3 : 1e-9;
  int i;
  initial_of(y);
  y[CHUTEDYN_THETA] = (chutedyn_real)(10.0 * kPi / 180.0);
  y[CHUTEDYN_W] = 7.0f;
  p.override_apparent_mass = 1;
  p.k1 = p.k3 = 0.7f;
  p.k1p = 0.34f;
  p.k3p = 0;
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  p.equations_of_motion = CHUTEDYN_EQUATIONS_KIRCHHOFF;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  fly_both(1000, a, b);
  for (i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
    CHECK(fabs((double)a[i] - (double)b[i]) <= tol * (1.0 + fabs((double)b[i])));
  /* Lamb's coefficients: the swings part (more than 0.01 rad apart after 10 s). */
  p.override_apparent_mass = 0;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  p.equations_of_motion = CHUTEDYN_EQUATIONS_PAPER;
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  fly_both(1000, a, b);
  CHECK(fabs((double)a[CHUTEDYN_THETA] - (double)b[CHUTEDYN_THETA]) > 0.01);
  p.equations_of_motion = 2;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_EQUATIONS_OF_MOTION_INVALID);
  p.equations_of_motion = CHUTEDYN_EQUATIONS_PAPER;
  /* Plane symmetry with the x axis's values: the axisymmetric drop. */
  y[CHUTEDYN_PHI] = 0.2f;
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  p.plane_symmetric = 1;
  p.canopy_inertia_y_kg_m2 = p.canopy_inertia_equatorial_kg_m2;
  p.override_apparent_mass = 1;
  p.k1 = p.k2 = 0.31f;
  p.k1p = p.k2p = 0.34f;
  p.k3 = 1.115f;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  p.plane_symmetric = 0;
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  fly_both(500, a, b);
  CHECK(memcmp(a, b, sizeof a) == 0);
  p.plane_symmetric = 1;
  p.k2 = -0.1f;
  CHECK_STATUS(chutedyn_init(&sim, &p, &t, y, &c), CHUTEDYN_STATUS_PLANE_SYMMETRY_INVALID);
}

/* The two-angle grid (API version 4, lib/docs/plane_symmetry.md): the
 * flat circular table sampled at azimuths 0, 45, ..., 180 deg is, in the
 * x-z plane, the table's drop; the caller's arrays are viewed, not copied;
 * its checks are named. */
static chutedyn_real grid_azimuth[5];
static chutedyn_grid_point grid_points[6 * 5];

static void fill_grid(void) {
  size_t i, j;
  for (j = 0; j < 5; ++j)
    grid_azimuth[j] = (chutedyn_real)(kPi * (double)j / 4.0);
  for (i = 0; i < 6; ++i) {
    const double a = (double)alpha[i];
    const double cn = (double)cl[i] * cos(a) + (double)cd[i] * sin(a);
    const double ct = (double)cd[i] * cos(a) - (double)cl[i] * sin(a);
    for (j = 0; j < 5; ++j) {
      const double z = (double)grid_azimuth[j];
      const double sz = (j == 0 || j == 4) ? 0.0 : sin(z);
      chutedyn_grid_point* g = &grid_points[i * 5 + j];
      g->cx = (chutedyn_real)(-cn * cos(z));
      g->cy = (chutedyn_real)(-cn * sz);
      g->cz = (chutedyn_real)(-ct);
      g->cl_apex = (chutedyn_real)((double)cm[i] * sz);
      g->cm_apex = (chutedyn_real)(-(double)cm[i] * cos(z));
      g->cn_apex = 0;
    }
  }
}

static void test_two_angle_grid(void) {
  chutedyn_params p = flat_circular();
  chutedyn_table t = table_of(6);
  chutedyn_config c = config_of((chutedyn_real)0.01, CHUTEDYN_WIND_HOLD);
  chutedyn_real y[CHUTEDYN_STATE_SIZE], a[CHUTEDYN_STATE_SIZE], b[CHUTEDYN_STATE_SIZE];
  chutedyn_aero_grid g;
  const double tol = sizeof(chutedyn_real) == 4 ? 2e-3 : 1e-9;
  int i;
  fill_grid();
  g.alpha_rad = alpha;
  g.alpha_count = 6;
  g.azimuth_rad = grid_azimuth;
  g.azimuth_count = 5;
  g.points = grid_points;
  initial_of(y);
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, &g, y, &c), CHUTEDYN_STATUS_OK);
  fly_both(1000, a, b);
  for (i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
    CHECK(fabs((double)a[i] - (double)b[i]) <= tol * (1.0 + fabs((double)b[i])));
  CHECK(fabs((double)a[CHUTEDYN_X1]) > 1.0); /* it swings and drifts */
  /* A drive force along body x: the same start drifts further downrange. */
  for (i = 0; i < 6 * 5; ++i)
    grid_points[i].cx += (chutedyn_real)0.05;
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, &g, y, &c), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_init(other, &p, &t, y, &c), CHUTEDYN_STATUS_OK);
  fly_both(1000, a, b);
  CHECK(fabs((double)a[CHUTEDYN_X1] - (double)b[CHUTEDYN_X1]) > 1.0);
  /* The checks, named (and the simulator left uninitialised). */
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, NULL, y, &c), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_step(&sim, a, NULL), CHUTEDYN_STATUS_NOT_INITIALISED);
  grid_points[2].cx += (chutedyn_real)0.01; /* alpha = 0, azimuth 90 deg */
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, &g, y, &c), CHUTEDYN_STATUS_AERO_GRID_POLE_NOT_UNIQUE);
  grid_points[2].cx -= (chutedyn_real)0.01;
  grid_points[5 + 4].cn_apex = 0.01f; /* alpha = 20 deg, azimuth 180 deg */
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, &g, y, &c),
               CHUTEDYN_STATUS_AERO_GRID_NOT_PLANE_SYMMETRIC);
  grid_points[5 + 4].cn_apex = 0;
  g.azimuth_count = 1;
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, &g, y, &c), CHUTEDYN_STATUS_AERO_GRID_SHAPE_INVALID);
  g.azimuth_count = 4; /* ends at 135 deg */
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, &g, y, &c), CHUTEDYN_STATUS_AERO_GRID_AZIMUTH_INVALID);
  g.azimuth_count = 5;
  g.points = NULL;
  CHECK_STATUS(chutedyn_init_grid(&sim, &p, &g, y, &c), CHUTEDYN_STATUS_AERO_GRID_SHAPE_INVALID);
  CHECK(strstr(chutedyn_status_name(CHUTEDYN_STATUS_AERO_GRID_POLE_NOT_UNIQUE), "azimuth") != NULL);
}

int main(void) {
  alpha[0] = 0;
  alpha[1] = (chutedyn_real)(20.0 * kPi / 180.0);
  alpha[2] = (chutedyn_real)(30.0 * kPi / 180.0);
  alpha[3] = (chutedyn_real)(40.0 * kPi / 180.0);
  alpha[4] = (chutedyn_real)(60.0 * kPi / 180.0);
  alpha[5] = (chutedyn_real)(kPi / 2.0);
  test_status_names();
  test_init_errors();
  test_steady_wind_drift();
  test_failed_steps_keep_everything();
  test_snapshots();
  test_standard_atmosphere();
  test_equations_and_plane_symmetry();
  test_two_angle_grid();
  printf("%d checks, %d failed (chutedyn_real is %s)\n", checks, failures,
         sizeof(chutedyn_real) == 8 ? "double" : "float");
  if (checks < 115) {
    fprintf(stderr, "only %d checks ran\n", checks);
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
