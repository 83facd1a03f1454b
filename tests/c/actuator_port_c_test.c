/* The actuator port (port/include/chutedyn/port/actuator_port.h) from real C,
 * compiled as C99, with the C API's steerable simulator: flight software's
 * hook, every check of the adapter (NaN held, out of range clamped, stale
 * fallback hold and neutral, the rate limit, the faults stuck, reversed
 * and offset), the flags in the step's result, a failed step that changes
 * nothing, and a run through the port that is a run through
 * chutedyn_command bit for bit. Runs on the host and on every Cortex-M
 * target. Prints the number of checks; fails if any failed or fewer ran. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "chutedyn/c_api.h"
#include "chutedyn/port/actuator_port.h"

static const double kPi = 3.14159265358979323846;
static const chutedyn_real kStep = 0.01f;

static chutedyn_real alpha[6], cl[6] = {0.0f, -0.2975f, -0.3117f, -0.3201f, -0.2697f, -0.08f},
                               cd[6] = {0.8f, 0.7005f, 0.6399f, 0.567f, 0.4328f, 0.31f},
                               cm[6] = {0.0f, -0.026f, 0.0325f, 0.0775f, 0.156f, 0.2015f};

/* Flight software's side: the commands it issued last, and when. */
typedef struct flight_software {
  chutedyn_actuator_commands latest;
  int issued; /* 0: nothing yet (NO_DATA) */
  int fail;   /* nonzero: read() reports a bus error */
  int reads, resets;
} flight_software;

static chutedyn_actuator_read_result fs_read(void* context, uint64_t now_us,
                                             chutedyn_actuator_commands* out) {
  flight_software* fs = (flight_software*)context;
  (void)now_us;
  ++fs->reads;
  if (fs->fail) return CHUTEDYN_ACTUATOR_READ_ERROR;
  if (!fs->issued) return CHUTEDYN_ACTUATOR_READ_NO_DATA;
  *out = fs->latest;
  return CHUTEDYN_ACTUATOR_READ_OK;
}
static void fs_reset(void* context) {
  flight_software* fs = (flight_software*)context;
  ++fs->resets;
  fs->issued = 0;
}
/* Flight software issues a new set at now_us (two channels). */
static void fs_issue(flight_software* fs, uint64_t now_us, float c0, float c1) {
  fs->latest.timestamp_us = now_us;
  fs->latest.command[0] = c0;
  fs->latest.command[1] = c1;
  fs->issued = 1;
}

static chutedyn_sim sim, other;
static flight_software fs;
static chutedyn_actuator_adapter adapter;

/* The steerable flat circular canopy: channel 0 a lateral slip (cy, tau =
 * 0.5 s), channel 1 a yaw moment (cn_apex, no lag). */
static chutedyn_status start_sim(chutedyn_sim* s) {
  chutedyn_params p;
  chutedyn_table t;
  chutedyn_config c;
  chutedyn_controls k;
  chutedyn_real y[CHUTEDYN_STATE_SIZE];
  int i;
  if (chutedyn_params_defaults(&p) != CHUTEDYN_STATUS_OK) return CHUTEDYN_STATUS_NULL_ARGUMENT;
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
  t.count = 6;
  t.alpha_rad = alpha;
  t.cl = cl;
  t.cd = cd;
  t.cm_apex = cm;
  memset(&c, 0, sizeof c);
  c.step_s = kStep;
  c.wind_mode = CHUTEDYN_WIND_HOLD;
  memset(&k, 0, sizeof k);
  k.count = 2;
  k.channel[0].time_constant_s = 0.5f;
  k.channel[0].cy = 0.12f;
  k.channel[1].cn_apex = 0.004f;
  for (i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
    y[i] = 0;
  y[CHUTEDYN_W] = 12.0f; /* near its terminal descent, upright */
  return chutedyn_init_controlled(s, &p, &t, NULL, y, &c, &k);
}

static chutedyn_actuator_config config2(void) {
  return chutedyn_actuator_config_defaults(2u, (float)kStep);
}

static chutedyn_actuator_hook hook_of(flight_software* f) {
  chutedyn_actuator_hook h;
  h.context = f;
  h.read = fs_read;
  h.reset = fs_reset;
  return h;
}

static const chutedyn_real calm[3] = {0, 0, 0};

/* One step through the port; the step's flags in *flags. */
static chutedyn_status port_step(chutedyn_sim* s, uint32_t* flags) {
  chutedyn_command_source src = chutedyn_actuator_adapter_source(&adapter);
  chutedyn_step_result r;
  const chutedyn_status st = chutedyn_step_commanded(s, calm, &src, &r);
  *flags = r.flags;
  return st;
}

static chutedyn_real command_of(const chutedyn_sim* s, int channel) {
  chutedyn_real c[CHUTEDYN_MAX_CONTROL_CHANNELS];
  uint32_t n = 0;
  if (chutedyn_get_controls(s, NULL, c, &n) != CHUTEDYN_STATUS_OK || n != 2u) return -99;
  return c[channel];
}

static uint64_t now_us_of(int step) {
  return (uint64_t)step * 10000u; /* the 10 ms step in microseconds */
}

static void test_config_is_checked(void) {
  chutedyn_actuator_hook h = hook_of(&fs);
  chutedyn_actuator_config c = config2();
  chutedyn_actuator_fault f;
  CHECK_STATUS(chutedyn_actuator_adapter_init(NULL, &h, &c), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, NULL, &c), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
  h.read = NULL;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_MISSING_READ);
  h = hook_of(&fs);
  c.channels = 0;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_CHANNELS_INVALID);
  c.channels = CHUTEDYN_ACTUATOR_MAX_CHANNELS + 1u;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_CHANNELS_INVALID);
  c = config2();
  c.step_s = 0;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_TIMING_INVALID);
  c = config2();
  c.stale_timeout_s = (float)NAN;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_TIMING_INVALID);
  c = config2();
  c.fallback = 2;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_FALLBACK_INVALID);
  c = config2();
  c.max_rate_per_s = -1.0f;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_RATE_INVALID);
  c.max_rate_per_s = (float)INFINITY;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_RATE_INVALID);
  c = config2();
  c.step_s = (float)INFINITY;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_TIMING_INVALID);
  c = config2();
  c.stale_timeout_s = 0.0f;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_TIMING_INVALID);
  c = config2();
  c.step_s = 1e-30f;         /* a limit that rounds to no motion in a step (normal */
  c.max_rate_per_s = 1e-20f; /* numbers: the same with denormals flushed) */
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_ACTUATOR_RATE_INVALID);
  c = config2();
  c.initial_command[0] = -1.5f;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_CONTROL_POSITION_INVALID);
  c = config2();
  c.initial_command[1] = 1.5f;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c),
               CHUTEDYN_STATUS_CONTROL_POSITION_INVALID);
  CHECK(adapter.initialised == 0u);
  CHECK_STATUS(chutedyn_actuator_adapter_reset(NULL), CHUTEDYN_STATUS_NULL_ARGUMENT);
  f.kind = CHUTEDYN_ACTUATOR_FAULT_NONE;
  f.value = 0.0f;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(NULL, 0u, &f), CHUTEDYN_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, &f),
               CHUTEDYN_STATUS_NOT_INITIALISED);
  /* An adapter not initialised gives nothing and changes nothing. */
  {
    float cmd[2] = {0.25f, 0.5f};
    CHECK(chutedyn_actuator_adapter_begin_step(&adapter, 0u, 2u, cmd) ==
          CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND);
    CHECK(cmd[0] == 0.25f && cmd[1] == 0.5f);
  }
  CHECK_STATUS(chutedyn_actuator_adapter_reset(&adapter), CHUTEDYN_STATUS_NOT_INITIALISED);
  /* A timeout of more steps than a counter holds: never stale; a hook
   * without reset resets the adapter alone. */
  c = config2();
  c.stale_timeout_s = 1e30f;
  h.reset = NULL;
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c), CHUTEDYN_STATUS_OK);
  CHECK(adapter.stale_steps == UINT64_MAX);
  CHECK_STATUS(chutedyn_actuator_adapter_reset(&adapter), CHUTEDYN_STATUS_OK);
  h = hook_of(&fs);
  c = config2();
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c), CHUTEDYN_STATUS_OK);
  f.kind = CHUTEDYN_ACTUATOR_FAULT_STUCK;
  f.value = 1.5f;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, &f),
               CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID);
  f.value = -1.5f;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, &f),
               CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID);
  f.kind = CHUTEDYN_ACTUATOR_FAULT_OFFSET;
  f.value = (float)NAN;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, &f),
               CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID);
  f.kind = 7;
  f.value = 0;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, &f),
               CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID);
  f.kind = CHUTEDYN_ACTUATOR_FAULT_REVERSED;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 2u, &f),
               CHUTEDYN_STATUS_CONTROL_CHANNEL_INVALID);
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, NULL),
               CHUTEDYN_STATUS_NULL_ARGUMENT);
  /* A source without functions is refused by the C API. */
  {
    chutedyn_command_source bad = chutedyn_actuator_adapter_source(&adapter);
    chutedyn_step_result r;
    CHECK_STATUS(start_sim(&sim), CHUTEDYN_STATUS_OK);
    bad.end_step = NULL;
    CHECK_STATUS(chutedyn_step_commanded(&sim, calm, &bad, &r), CHUTEDYN_STATUS_NULL_ARGUMENT);
    CHECK_STATUS(chutedyn_step_commanded(&sim, calm, NULL, &r), CHUTEDYN_STATUS_NULL_ARGUMENT);
  }
}

/* Commands through the port arrive from the step they are issued for on;
 * NaN holds the last valid one, out of range is clamped, each flagged. */
static void test_checks_each_command(void) {
  chutedyn_actuator_hook h = hook_of(&fs);
  chutedyn_actuator_config c = config2();
  uint32_t flags = 0;
  memset(&fs, 0, sizeof fs);
  CHECK_STATUS(start_sim(&sim), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c), CHUTEDYN_STATUS_OK);
  /* Nothing issued yet: the initial commands, flagged. */
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND) != 0u);
  CHECK(command_of(&sim, 0) == 0 && command_of(&sim, 1) == 0);
  fs_issue(&fs, now_us_of(1), 0.5f, -0.25f);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & 0xFE000000u) == 0u);
  CHECK(command_of(&sim, 0) == (chutedyn_real)0.5f && command_of(&sim, 1) == (chutedyn_real)-0.25f);
  /* A repeat (same timestamp) is nothing new and no fault. */
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & 0xFE000000u) == 0u);
  fs_issue(&fs, now_us_of(3), (float)NAN, 3.0f);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_NOT_FINITE) != 0u);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_OUT_OF_RANGE) != 0u);
  CHECK((flags & (1u << 15)) == 0u); /* the adapter clamped, not the core */
  CHECK(command_of(&sim, 0) == (chutedyn_real)0.5f && command_of(&sim, 1) == 1);
  fs_issue(&fs, now_us_of(4), (float)-INFINITY, -2.0f);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK(command_of(&sim, 0) == (chutedyn_real)0.5f && command_of(&sim, 1) == -1);
  /* An older timestamp and a bus error: nothing new, flagged. */
  fs_issue(&fs, now_us_of(2), 0.0f, 0.0f);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND) != 0u);
  CHECK(command_of(&sim, 0) == (chutedyn_real)0.5f && command_of(&sim, 1) == -1);
  fs.fail = 1;
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND) != 0u);
  fs.fail = 0;
  CHECK(adapter.track.health.not_finite == 2u && adapter.track.health.out_of_range == 2u);
  CHECK(adapter.track.health.no_command == 3u && adapter.track.health.new_commands == 3u);
  /* Reset: the hook's reset, the initial commands. */
  CHECK_STATUS(chutedyn_actuator_adapter_reset(&adapter), CHUTEDYN_STATUS_OK);
  CHECK(fs.resets == 1 && adapter.track.health.new_commands == 0u);
}

/* No new command for longer than the timeout: hold or neutral. */
static void test_stale_fallback(int neutral) {
  chutedyn_actuator_hook h = hook_of(&fs);
  chutedyn_actuator_config c = config2();
  uint32_t flags = 0;
  int k, first_stale = -1;
  memset(&fs, 0, sizeof fs);
  c.stale_timeout_s = 0.2f; /* 20 steps */
  c.fallback = neutral ? CHUTEDYN_ACTUATOR_FALLBACK_NEUTRAL : CHUTEDYN_ACTUATOR_FALLBACK_HOLD;
  CHECK_STATUS(start_sim(&sim), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c), CHUTEDYN_STATUS_OK);
  fs_issue(&fs, now_us_of(0), 0.75f, 0.5f);
  for (k = 0; k < 40; ++k) {
    CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
    if ((flags & CHUTEDYN_ACTUATOR_FLAG_STALE) != 0u && first_stale < 0) first_stale = k;
  }
  /* Issued at step 0: at step 20 it is 0.2 s old (not more), at 21 stale. */
  CHECK(first_stale == 21);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_FALLBACK) != 0u);
  if (neutral) {
    CHECK(command_of(&sim, 0) == 0 && command_of(&sim, 1) == 0);
  } else {
    CHECK(command_of(&sim, 0) == (chutedyn_real)0.75f &&
          command_of(&sim, 1) == (chutedyn_real)0.5f);
  }
  CHECK(adapter.track.health.stale == 19u && adapter.track.health.fallback == 19u);
  /* A new command takes over at once. */
  fs_issue(&fs, now_us_of(40), -0.5f, 0.25f);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & (CHUTEDYN_ACTUATOR_FLAG_STALE | CHUTEDYN_ACTUATOR_FLAG_FALLBACK)) == 0u);
  CHECK(command_of(&sim, 0) == (chutedyn_real)-0.5f);
}

/* The rate limit: 2 per second at 10 ms is 0.02 per step. */
static void test_rate_limit(void) {
  chutedyn_actuator_hook h = hook_of(&fs);
  chutedyn_actuator_config c = config2();
  uint32_t flags = 0;
  int k, limited = 0;
  memset(&fs, 0, sizeof fs);
  c.max_rate_per_s = 2.0f;
  CHECK_STATUS(start_sim(&sim), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c), CHUTEDYN_STATUS_OK);
  fs_issue(&fs, now_us_of(0), 1.0f, -0.1f);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED) != 0u);
  CHECK(fabs((double)command_of(&sim, 0) - 0.02) < 1e-6);
  CHECK(fabs((double)command_of(&sim, 1) + 0.02) < 1e-6);
  for (k = 1; k < 60; ++k) {
    CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
    limited += (flags & CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED) != 0u;
  }
  /* 1 in 50 steps of 0.02 (float rounding may take one more). */
  CHECK(limited >= 49 && limited <= 50);
  CHECK(command_of(&sim, 0) == 1 && command_of(&sim, 1) == (chutedyn_real)-0.1f);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED) == 0u);
}

/* Faults: stuck, reversed, offset; the yaw channel turns the canopy the
 * way its command says, the other way reversed. */
static void test_faults(void) {
  chutedyn_actuator_hook h = hook_of(&fs);
  chutedyn_actuator_config c = config2();
  chutedyn_actuator_fault f;
  chutedyn_real y[CHUTEDYN_STATE_SIZE];
  uint32_t flags = 0;
  double r_normal, r_reversed;
  int k;
  memset(&fs, 0, sizeof fs);
  CHECK_STATUS(start_sim(&sim), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c), CHUTEDYN_STATUS_OK);
  fs_issue(&fs, now_us_of(0), 0.0f, 1.0f);
  for (k = 0; k < 100; ++k)
    CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_state(&sim, y), CHUTEDYN_STATUS_OK);
  r_normal = (double)y[CHUTEDYN_R];
  CHECK(r_normal > 0.01); /* cn_apex > 0 at +1: a positive yaw rate */
  CHECK_STATUS(start_sim(&sim), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_reset(&adapter), CHUTEDYN_STATUS_OK);
  f.kind = CHUTEDYN_ACTUATOR_FAULT_REVERSED;
  f.value = 0;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 1u, &f), CHUTEDYN_STATUS_OK);
  fs_issue(&fs, now_us_of(0), 0.0f, 1.0f);
  for (k = 0; k < 100; ++k)
    CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK((flags & CHUTEDYN_ACTUATOR_FLAG_FAULT_INJECTED) != 0u);
  CHECK(command_of(&sim, 1) == -1);
  CHECK_STATUS(chutedyn_get_state(&sim, y), CHUTEDYN_STATUS_OK);
  r_reversed = (double)y[CHUTEDYN_R];
  /* The mirror image (the upright canopy is axisymmetric). */
  CHECK(fabs(r_reversed + r_normal) <= 1e-4 * fabs(r_normal));
  f.kind = CHUTEDYN_ACTUATOR_FAULT_STUCK;
  f.value = 0.3f;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 1u, &f), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK(command_of(&sim, 1) == (chutedyn_real)0.3f);
  f.kind = CHUTEDYN_ACTUATOR_FAULT_OFFSET;
  f.value = -0.4f;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 1u, &f), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, &f), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK(command_of(&sim, 1) == (chutedyn_real)0.6f);
  CHECK(command_of(&sim, 0) == (chutedyn_real)-0.4f);
  f.value = -2.5f; /* 1 - 2.5, clamped */
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 1u, &f), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK(command_of(&sim, 1) == -1);
  /* Cleared: flight software's command again, at once. */
  f.kind = CHUTEDYN_ACTUATOR_FAULT_NONE;
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 0u, &f), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_set_fault(&adapter, 1u, &f), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
  CHECK(command_of(&sim, 1) == 1 && (flags & CHUTEDYN_ACTUATOR_FLAG_FAULT_INJECTED) == 0u);
}

/* A failed step changes nothing: not the simulator, not its pending
 * commands, not the adapter (the repeat reads the hook again and gives the
 * same); a run through the port is the run through chutedyn_command. */
static void test_failed_step_and_equivalence(void) {
  chutedyn_actuator_hook h = hook_of(&fs);
  chutedyn_actuator_config c = config2();
  chutedyn_actuator_track before;
  chutedyn_real a[CHUTEDYN_STATE_SIZE], b[CHUTEDYN_STATE_SIZE];
  chutedyn_real bad_wind[3] = {0, 0, 0};
  chutedyn_command_source src;
  chutedyn_step_result r;
  uint32_t flags = 0;
  int k;
  memset(&fs, 0, sizeof fs);
  c.max_rate_per_s = 1.0f;
  CHECK_STATUS(start_sim(&sim), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(start_sim(&other), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_actuator_adapter_init(&adapter, &h, &c), CHUTEDYN_STATUS_OK);
  for (k = 0; k < 300; ++k) {
    if (k % 20 == 0) fs_issue(&fs, now_us_of(k), (float)sin(0.01 * k), (float)cos(0.013 * k));
    if (k == 150) {
      before = adapter.track;
      bad_wind[0] = (chutedyn_real)NAN;
      src = chutedyn_actuator_adapter_source(&adapter);
      CHECK_STATUS(chutedyn_step_commanded(&sim, bad_wind, &src, &r),
                   CHUTEDYN_STATUS_WIND_NOT_FINITE);
      CHECK(memcmp(&before, &adapter.track, sizeof before) == 0);
      CHECK(adapter.in_step == 0u);
    }
    CHECK_STATUS(port_step(&sim, &flags), CHUTEDYN_STATUS_OK);
    /* The same commands by hand, into the other simulator. */
    CHECK_STATUS(chutedyn_command(&other, 0u, command_of(&sim, 0)), CHUTEDYN_STATUS_OK);
    CHECK_STATUS(chutedyn_command(&other, 1u, command_of(&sim, 1)), CHUTEDYN_STATUS_OK);
    CHECK_STATUS(chutedyn_step(&other, calm, &r), CHUTEDYN_STATUS_OK);
  }
  CHECK_STATUS(chutedyn_get_state(&sim, a), CHUTEDYN_STATUS_OK);
  CHECK_STATUS(chutedyn_get_state(&other, b), CHUTEDYN_STATUS_OK);
  CHECK(memcmp(a, b, sizeof a) == 0);
  CHECK(fabs((double)a[CHUTEDYN_Y1]) > 0.1); /* the slip channel moved it sideways */
}

int main(void) {
  alpha[0] = 0;
  alpha[1] = (chutedyn_real)(20.0 * kPi / 180.0);
  alpha[2] = (chutedyn_real)(30.0 * kPi / 180.0);
  alpha[3] = (chutedyn_real)(40.0 * kPi / 180.0);
  alpha[4] = (chutedyn_real)(60.0 * kPi / 180.0);
  alpha[5] = (chutedyn_real)(kPi / 2.0);
  test_config_is_checked();
  test_checks_each_command();
  test_stale_fallback(0);
  test_stale_fallback(1);
  test_rate_limit();
  test_faults();
  test_failed_step_and_equivalence();
  printf("%d checks, %d failed (chutedyn_real is %s)\n", checks, failures,
         sizeof(chutedyn_real) == 8 ? "double" : "float");
  if (checks < 1500) {
    fprintf(stderr, "only %d checks ran\n", checks);
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
