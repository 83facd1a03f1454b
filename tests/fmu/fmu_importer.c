/* An FMI 2.0 co-simulation importer, as a simulator's is: it loads the
 * unpacked chutedyn.fmu with dlopen, finds its variables by name in
 * modelDescription.xml, and drives the whole life cycle:
 *
 *   - misuse first: a wrong GUID or model type at fmi2Instantiate (NULL), calls
 *     out of order, unknown value references, NaN and out-of-range inputs, a
 *     case that does not exist, a communication step that is not a whole
 *     number of model steps; each must return fmi2Error with a message
 *     through the logger and change nothing;
 *   - the case flown with the CLI's command schedule, every output row
 *     compared with the CLI's CSV of the same case (12 significant digits);
 *   - a rewind through an FMU state and through its serialized bytes: the
 *     repeat equal bit for bit; a damaged, a truncated and a foreign state
 *     refused;
 *   - no allocation in fmi2DoStep, fmi2GetReal, fmi2SetReal or fmi2GetFMUstate
 *     into an existing state (malloc counted, where no sanitizer owns it);
 *   - a model step that fails (a wind of 1e300 m/s): fmi2Discard, the time
 *     and outputs unchanged, and the drop goes on once the wind is sane;
 *   - fmi2Reset and a second initialisation, fmi2Terminate, fmi2FreeInstance.
 *
 *   fmu_importer FMU_DIR CASE CLI_CSV [scalar:float] [wind:WX1,WY1,WZ1] T:C0,C1,...
 *                [T:C0,C1,...]...
 *
 * wind: the wind inputs (Earth axes, m/s) through the whole flight, which
 * the CLI's CSV must show (a case with that steady wind, say).
 *
 * Prints "FAIL: ..." for each failed check and "PASS" at the end; exit 0 only
 * if every check passed. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2.h"

/* ---- allocation counter ---- */
static volatile long g_allocations = 0;
#ifdef CHUTEDYN_FMU_COUNT_ALLOCATIONS
extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void __libc_free(void*);
void* malloc(size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t k) {
  ++g_allocations;
  return __libc_calloc(n, k);
}
void* realloc(void* p, size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void free(void* p) {
  __libc_free(p);
}
#endif

static int g_failures = 0;
#define CHECK(condition, ...)              \
  do {                                     \
    if (!(condition)) {                    \
      ++g_failures;                        \
      printf("FAIL: line %d: ", __LINE__); \
      printf(__VA_ARGS__);                 \
      printf("\n");                        \
    }                                      \
  } while (0)

/* ---- the FMU's functions ---- */
#define DECLARE(result, name, parameters) static name##TYPE p_##name;
CHUTEDYN_FMI2_FUNCTIONS(DECLARE)
#undef DECLARE

/* ---- logger ---- */
static int g_messages = 0;
static char g_last_message[2048];
static fmi2Status g_last_status = fmi2OK;
static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
  (void)env;
  (void)name;
  (void)category;
  va_list args;
  va_start(args, message);
  vsnprintf(g_last_message, sizeof g_last_message, message, args);
  va_end(args);
  g_last_status = status;
  ++g_messages;
}
static void* allocate(size_t n, size_t size) {
  return calloc(n, size);
}
static const fmi2CallbackFunctions g_callbacks = {logger, allocate, free, NULL, NULL};

/* A refusal: the status, and a new message that says what it is about. */
static int refused(fmi2Status got, fmi2Status expected, int messages_before, const char* words) {
  return got == expected && g_messages > messages_before && g_last_status == expected &&
         strstr(g_last_message, words) != NULL;
}
#define EXPECT_REFUSED(call, status, words)                                                   \
  do {                                                                                        \
    const int before_ = g_messages;                                                           \
    const fmi2Status got_ = (call);                                                           \
    CHECK(refused(got_, status, before_, words), "%s: status %d, message '%s' (wanted '%s')", \
          #call, (int)got_, g_messages > before_ ? g_last_message : "", words);               \
  } while (0)

/* ---- modelDescription.xml ---- */
static char* read_file(const char* path, size_t* size) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) return NULL;
  char* text = NULL;
  size_t n = 0, cap = 0;
  for (;;) {
    if (n + 4096 + 1 > cap) {
      cap = cap * 2 + 8192;
      text = realloc(text, cap);
    }
    const size_t k = fread(text + n, 1, 4096, f);
    n += k;
    if (k == 0) break;
  }
  fclose(f);
  text[n] = '\0';
  if (size) *size = n;
  return text;
}

static char* g_description;
static char g_guid[64];

/* The value reference of the variable called name, or exit. */
static fmi2ValueReference vr_of(const char* name) {
  char pattern[256];
  snprintf(pattern, sizeof pattern, "<ScalarVariable name=\"%s\" valueReference=\"", name);
  const char* at = strstr(g_description, pattern);
  if (at == NULL) {
    printf("FAIL: modelDescription.xml has no variable %s\n", name);
    exit(1);
  }
  return (fmi2ValueReference)strtoul(at + strlen(pattern), NULL, 10);
}

/* ---- the CLI's CSV ---- */
#define MAX_ROWS 1000
#define MAX_COLUMNS 24
static double g_csv[MAX_ROWS][MAX_COLUMNS];
static int g_rows = 0, g_columns = 0;
static void read_csv(const char* path) {
  char* text = read_file(path, NULL);
  if (text == NULL) {
    printf("FAIL: cannot read %s\n", path);
    exit(1);
  }
  char* line = strtok(text, "\n");
  for (char* c = line; *c; ++c)
    if (*c == ',') ++g_columns;
  ++g_columns;
  while ((line = strtok(NULL, "\n")) != NULL && g_rows < MAX_ROWS) {
    char* p = line;
    for (int j = 0; j < g_columns && j < MAX_COLUMNS; ++j) {
      g_csv[g_rows][j] = strtod(p, &p);
      if (*p == ',') ++p;
    }
    ++g_rows;
  }
  free(text);
}

/* ---- the schedule ---- */
#define MAX_SCHEDULE 32
static double g_at[MAX_SCHEDULE], g_command[MAX_SCHEDULE][4];
static int g_schedule = 0, g_channels = 0;

/* ---- outputs ---- */
#define OUTPUTS 16
static const char* const kOutputs[OUTPUTS] = {
    "t", "x1", "y1",    "z1",  "u",   "v",        "w",       "p",
    "q", "r",  "theta", "phi", "psi", "attitude", "alpha_c", "airspeed_c"};
static fmi2ValueReference g_output_vr[OUTPUTS + 4];
static int g_output_count = 0;
static fmi2ValueReference g_command_vr[4], g_wind_vr[3];

static void apply_schedule(fmi2Component c, double t) {
  for (int i = 0; i < g_schedule; ++i)
    if (fabs(g_at[i] - t) < 1e-9) {
      const fmi2Status s = p_fmi2SetReal(c, g_command_vr, (size_t)g_channels, g_command[i]);
      CHECK(s == fmi2OK, "commands at t = %g: status %d", t, (int)s);
    }
}

static fmi2Component instantiate(const char* resources) {
  return p_fmi2Instantiate("drop", fmi2CoSimulation, g_guid, resources, &g_callbacks, fmi2False,
                           fmi2False);
}

/* Sets up and initialises an instance on the case with the schedule's t = 0 commands. */
static int initialise(fmi2Component c, const char* case_path) {
  const fmi2ValueReference case_vr = vr_of("case_file");
  int ok = p_fmi2SetString(c, &case_vr, 1, &case_path) == fmi2OK;
  ok = ok && p_fmi2SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK;
  ok = ok && p_fmi2EnterInitializationMode(c) == fmi2OK;
  apply_schedule(c, 0.0);
  ok = ok && p_fmi2ExitInitializationMode(c) == fmi2OK;
  return ok;
}

static void outputs(fmi2Component c, double* values) {
  const fmi2Status s = p_fmi2GetReal(c, g_output_vr, (size_t)g_output_count, values);
  CHECK(s == fmi2OK, "fmi2GetReal of the outputs: status %d", (int)s);
}

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: fmu_importer FMU_DIR CASE CLI_CSV T:C0,C1,...\n");
    return 2;
  }
  const char* dir = argv[1];
  const char* case_path = argv[2];
  double wind[3] = {0, 0, 0};
  int single = 0; /* a float build: the FMU and the CLI compute in float */
  for (int i = 4; i < argc && g_schedule < MAX_SCHEDULE; ++i) {
    char* p = argv[i];
    if (strcmp(p, "scalar:float") == 0) {
      single = 1;
      continue;
    }
    if (strncmp(p, "wind:", 5) == 0) {
      sscanf(p + 5, "%lf,%lf,%lf", &wind[0], &wind[1], &wind[2]);
      continue;
    }
    g_at[g_schedule] = strtod(p, &p);
    int k = 0;
    while (*p == ':' || *p == ',') {
      g_command[g_schedule][k++] = strtod(p + 1, &p);
    }
    g_channels = k;
    ++g_schedule;
  }
  char path[4096];
  snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
  g_description = read_file(path, NULL);
  if (g_description == NULL) {
    printf("FAIL: no %s\n", path);
    return 1;
  }
  const char* guid = strstr(g_description, "guid=\"");
  CHECK(guid != NULL, "no guid in modelDescription.xml");
  if (guid) sscanf(guid + 6, "%63[^\"]", g_guid);
  CHECK(strstr(g_description, "modelIdentifier=\"chutedyn\"") != NULL, "modelIdentifier");
  read_csv(argv[3]);
  CHECK(g_rows > 100 && g_columns == OUTPUTS + g_channels, "the CSV: %d rows, %d columns", g_rows,
        g_columns);

  snprintf(path, sizeof path, "%s/binaries/linux64/chutedyn.so", dir);
  void* so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (so == NULL) {
    printf("FAIL: dlopen %s: %s\n", path, dlerror());
    return 1;
  }
#define LOOKUP(result, name, parameters)                       \
  *(void**)(&p_##name) = dlsym(so, #name); /* POSIX's idiom */ \
  if (p_##name == NULL) {                                      \
    printf("FAIL: the FMU does not export %s\n", #name);       \
    return 1;                                                  \
  }
  CHUTEDYN_FMI2_FUNCTIONS(LOOKUP)
#undef LOOKUP
  CHECK(strcmp(p_fmi2GetVersion(), "2.0") == 0, "fmi2GetVersion");
  CHECK(strcmp(p_fmi2GetTypesPlatform(), "default") == 0, "fmi2GetTypesPlatform");

  for (int i = 0; i < OUTPUTS; ++i)
    g_output_vr[g_output_count++] = vr_of(kOutputs[i]);
  for (int i = 0; i < g_channels; ++i) {
    char name[16];
    snprintf(name, sizeof name, "a_%d", i);
    g_output_vr[g_output_count++] = vr_of(name);
    snprintf(name, sizeof name, "command_%d", i);
    g_command_vr[i] = vr_of(name);
  }
  g_wind_vr[0] = vr_of("wind_x1");
  g_wind_vr[1] = vr_of("wind_y1");
  g_wind_vr[2] = vr_of("wind_z1");
  const fmi2ValueReference step_vr = vr_of("integration.step");
  const fmi2ValueReference mass_vr = vr_of("payload.mass");
  const fmi2ValueReference case_vr = vr_of("case_file");
  const fmi2ValueReference x1_vr = vr_of("x1");
  char resources[4200];
  snprintf(resources, sizeof resources, "file://%s/resources", dir);

  /* ---- misuse at instantiation ---- */
  int before = g_messages;
  CHECK(p_fmi2Instantiate("drop", fmi2CoSimulation, "{not-the-guid}", resources, &g_callbacks,
                          fmi2False, fmi2False) == NULL &&
            g_messages > before && strstr(g_last_message, "fmuGUID") != NULL,
        "a wrong GUID was not refused with a message");
  before = g_messages;
  CHECK(p_fmi2Instantiate("drop", fmi2ModelExchange, g_guid, resources, &g_callbacks, fmi2False,
                          fmi2False) == NULL &&
            g_messages > before,
        "model exchange was not refused with a message");
  CHECK(p_fmi2Instantiate("drop", fmi2CoSimulation, g_guid, resources, NULL, fmi2False,
                          fmi2False) == NULL,
        "NULL callbacks were not refused");
  CHECK(p_fmi2DoStep(NULL, 0, 0.1, fmi2True) == fmi2Error, "a NULL component");

  fmi2Component a = instantiate(resources);
  if (a == NULL) {
    printf("FAIL: fmi2Instantiate: %s\n", g_last_message);
    return 1;
  }
  /* ---- calls out of order, unknown references, bad values ---- */
  double values[OUTPUTS + 4];
  EXPECT_REFUSED(p_fmi2DoStep(a, 0, 0.1, fmi2True), fmi2Error, "fmi2DoStep");
  EXPECT_REFUSED(p_fmi2GetReal(a, g_output_vr, 1, values), fmi2Error,
                 "fmi2EnterInitializationMode");
  EXPECT_REFUSED(p_fmi2EnterInitializationMode(a), fmi2Error, "fmi2SetupExperiment");
  const char* missing = "/nonexistent/case.json";
  CHECK(p_fmi2SetString(a, &case_vr, 1, &missing) == fmi2OK, "case_file set");
  CHECK(p_fmi2SetupExperiment(a, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK, "setup");
  EXPECT_REFUSED(p_fmi2EnterInitializationMode(a), fmi2Error, "case_file");
  const fmi2ValueReference unknown = 9999;
  const double one = 1, nan = NAN, half = 0.5;
  EXPECT_REFUSED(p_fmi2SetReal(a, &unknown, 1, &one), fmi2Error, "9999");
  EXPECT_REFUSED(p_fmi2SetReal(a, &g_wind_vr[0], 1, &nan), fmi2Error, "wind_x1 is not finite");
  EXPECT_REFUSED(p_fmi2SetReal(a, &x1_vr, 1, &one), fmi2Error, "x1 is an output");
  const fmi2Integer an_integer = 1;
  EXPECT_REFUSED(p_fmi2SetInteger(a, &unknown, 1, &an_integer), fmi2Error, "no variable");
  EXPECT_REFUSED(p_fmi2GetDirectionalDerivative(a, &x1_vr, 1, &mass_vr, 1, &one, values), fmi2Error,
                 "not provided");
  /* The case, then commands and parameters. */
  CHECK(p_fmi2SetString(a, &case_vr, 1, &case_path) == fmi2OK, "case_file set");
  CHECK(p_fmi2SetReal(a, g_wind_vr, 3, wind) == fmi2OK, "the wind inputs");
  CHECK(p_fmi2EnterInitializationMode(a) == fmi2OK, "fmi2EnterInitializationMode: %s",
        g_last_message);
  const fmi2ValueReference command3 = 213;
  if (g_channels < 4)
    EXPECT_REFUSED(p_fmi2SetReal(a, &command3, 1, &half), fmi2Error, "control channels");
  fmi2String got_case = NULL;
  CHECK(p_fmi2GetString(a, &case_vr, 1, &got_case) == fmi2OK && got_case &&
            strcmp(got_case, case_path) == 0,
        "case_file reads back");
  apply_schedule(a, 0.0);
  CHECK(p_fmi2ExitInitializationMode(a) == fmi2OK, "fmi2ExitInitializationMode: %s",
        g_last_message);
  EXPECT_REFUSED(p_fmi2SetReal(a, &step_vr, 1, &half), fmi2Error, "fixed parameter");
  double h = 0;
  CHECK(p_fmi2GetReal(a, &step_vr, 1, &h) == fmi2OK && h > 0, "integration.step");
  EXPECT_REFUSED(p_fmi2DoStep(a, 0, 1.5 * h, fmi2True), fmi2Error, "whole number of model steps");
  EXPECT_REFUSED(p_fmi2DoStep(a, 1.0, 10 * h, fmi2True), fmi2Error, "currentCommunicationPoint");
  EXPECT_REFUSED(p_fmi2DoStep(a, 0, -h, fmi2True), fmi2Error, "communicationStepSize");

  /* ---- the drop against the CLI's CSV ---- */
  const double dt = g_csv[1][0] - g_csv[0][0];
  double worst = 0;
  int worst_row = 0, worst_column = 0;
  double at10[OUTPUTS + 4];
  fmi2FMUstate saved = NULL;
  double first[200][OUTPUTS + 4];
  const int from = (int)floor(10.0 / dt + 0.5), to = (int)floor(20.0 / dt + 0.5);
  long allocations = 0;
  for (int n = 0; n < g_rows; ++n) {
    const double t = n * dt;
    /* The commands of this time first: the CLI's row at a command time shows
     * a channel without lag at its new command. */
    apply_schedule(a, t);
    outputs(a, values);
    for (int j = 0; j < g_output_count; ++j) {
      /* p, q, r and the angles in deg in the CSV, rad in the FMU */
      const double v = (j >= 7 && j <= 14) ? values[j] * (180.0 / M_PI) : values[j];
      const double want = g_csv[n][j];
      /* Double: 12 significant digits printed, half a unit of the 12th twice
       * over (the conversion to degrees), and 1e-12 of the unit near zero.
       * Float: 9 digits, which print a float exactly, and the CLI's
       * conversion to degrees in float (2 ulp, 2.4e-7). */
      const double e = single ? fabs(v - want) / (2.5e-7 * fabs(want) + 1e-30)
                              : fabs(v - want) / (1e-11 * fabs(want) + 1e-12);
      if (e > worst) {
        worst = e;
        worst_row = n;
        worst_column = j;
      }
    }
    if (n == from) {
      memcpy(at10, values, sizeof at10);
      CHECK(p_fmi2GetFMUstate(a, &saved) == fmi2OK, "fmi2GetFMUstate: %s", g_last_message);
    }
    if (n >= from && n < to) memcpy(first[n - from], values, sizeof values);
    if (n == g_rows - 1) break;
    const long before_step = g_allocations;
    const fmi2Status s = p_fmi2DoStep(a, t, dt, fmi2False);
    if (n >= from && n < to) allocations += g_allocations - before_step;
    CHECK(s == fmi2OK, "fmi2DoStep at t = %g: %s", t, g_last_message);
    if (s != fmi2OK) break;
  }
  CHECK(worst <= 1, "row %d column %d differs from the CLI's CSV by %g of the tolerance", worst_row,
        worst_column, worst);
  printf("outputs against the CLI's CSV: %d rows x %d columns, worst %.3g of the tolerance\n",
         g_rows, g_output_count, worst);

  /* ---- rewinds ---- */
  const double t_end = (g_rows - 1) * dt;
  long rewind_allocations = g_allocations;
  CHECK(p_fmi2SetFMUstate(a, saved) == fmi2OK, "fmi2SetFMUstate: %s", g_last_message);
  outputs(a, values);
  CHECK(memcmp(values, at10, sizeof values) == 0, "the outputs after the rewind");
  rewind_allocations = g_allocations - rewind_allocations;
  for (int pass = 0; pass < 2; ++pass) {
    for (int n = from; n < to; ++n) {
      const double t = n * dt;
      apply_schedule(a, t);
      outputs(a, values);
      CHECK(memcmp(values, first[n - from], sizeof values) == 0,
            "pass %d: t = %g differs from the first flight", pass, t);
      const long before_step = g_allocations;
      CHECK(p_fmi2DoStep(a, t, dt, fmi2False) == fmi2OK, "rerun step");
      allocations += g_allocations - before_step;
    }
    if (pass == 0) {
      /* Through bytes: serialize, deserialize into a new state, set it. */
      size_t size = 0;
      CHECK(p_fmi2SerializedFMUstateSize(a, saved, &size) == fmi2OK && size > 0, "size");
      fmi2Byte* bytes = malloc(size);
      CHECK(p_fmi2SerializeFMUstate(a, saved, bytes, size) == fmi2OK, "serialize");
      fmi2FMUstate copy = NULL;
      CHECK(p_fmi2DeSerializeFMUstate(a, bytes, size, &copy) == fmi2OK, "deserialize: %s",
            g_last_message);
      bytes[size / 2] ^= 0x10;
      fmi2FMUstate damaged = NULL;
      EXPECT_REFUSED(p_fmi2DeSerializeFMUstate(a, bytes, size, &damaged), fmi2Error, "damaged");
      bytes[size / 2] ^= 0x10;
      EXPECT_REFUSED(p_fmi2DeSerializeFMUstate(a, bytes, size - 9, &damaged), fmi2Error,
                     "fmi2DeSerializeFMUstate");
      EXPECT_REFUSED(p_fmi2DeSerializeFMUstate(a, bytes, 5, &damaged), fmi2Error,
                     "not a serialized state");
      CHECK(damaged == NULL, "a refused state was made");
      /* Foreign: another instance with another payload mass refuses it. */
      fmi2Component b = instantiate(resources);
      const double heavier = 140;
      CHECK(b != NULL && p_fmi2SetReal(b, &mass_vr, 1, &heavier) == fmi2OK, "instance b");
      CHECK(initialise(b, case_path), "instance b initialised: %s", g_last_message);
      fmi2FMUstate in_b = NULL;
      CHECK(p_fmi2DeSerializeFMUstate(b, bytes, size, &in_b) == fmi2OK, "deserialize in b");
      EXPECT_REFUSED(p_fmi2SetFMUstate(b, in_b), fmi2Error, "refused");
      double mass = 0;
      CHECK(p_fmi2GetReal(b, &mass_vr, 1, &mass) == fmi2OK && mass == 140, "b's payload mass");
      /* fmi2Reset: back to the start values, initialised again on the default case. */
      CHECK(p_fmi2FreeFMUstate(b, &in_b) == fmi2OK && in_b == NULL, "free in b");
      CHECK(p_fmi2Reset(b) == fmi2OK, "reset");
      CHECK(p_fmi2SetupExperiment(b, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK &&
                p_fmi2EnterInitializationMode(b) == fmi2OK &&
                p_fmi2ExitInitializationMode(b) == fmi2OK,
            "the default case after fmi2Reset: %s", g_last_message);
      CHECK(p_fmi2GetReal(b, &mass_vr, 1, &mass) == fmi2OK && mass != 140,
            "the payload mass after fmi2Reset: %g", mass);
      CHECK(p_fmi2DoStep(b, 0, dt, fmi2True) == fmi2OK, "the default case steps");
      CHECK(p_fmi2Terminate(b) == fmi2OK, "terminate b");
      EXPECT_REFUSED(p_fmi2DoStep(b, dt, dt, fmi2True), fmi2Error, "fmi2Terminate");
      p_fmi2FreeInstance(b);
      /* A rebuild in initialization mode that the simulator refuses keeps
       * the last build (the outputs as they were); the next good one
       * replaces it, and the instance flies on. */
      fmi2Component r = instantiate(resources);
      const fmi2ValueReference r_case_vr = vr_of("case_file");
      CHECK(r != NULL && p_fmi2SetString(r, &r_case_vr, 1, &case_path) == fmi2OK &&
                p_fmi2SetupExperiment(r, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK &&
                p_fmi2EnterInitializationMode(r) == fmi2OK,
            "instance r: %s", g_last_message);
      double first[32], again[32];
      outputs(r, first);
      const double negative = -5, lighter = 90;
      CHECK(p_fmi2SetReal(r, &mass_vr, 1, &negative) == fmi2OK, "a negative payload mass is set");
      EXPECT_REFUSED(p_fmi2GetReal(r, g_output_vr, (size_t)g_output_count, again), fmi2Error,
                     "refused the case");
      CHECK(p_fmi2SetReal(r, &mass_vr, 1, &lighter) == fmi2OK, "payload mass 90");
      outputs(r, again);
      CHECK(memcmp(first, again, sizeof(double) * (size_t)g_output_count) == 0,
            "the rebuilt instance's outputs at t = 0");
      CHECK(p_fmi2GetReal(r, &mass_vr, 1, &mass) == fmi2OK && mass == 90, "r's payload mass");
      CHECK(p_fmi2ExitInitializationMode(r) == fmi2OK && p_fmi2DoStep(r, 0, dt, fmi2True) == fmi2OK,
            "r steps after the refused rebuild: %s", g_last_message);
      p_fmi2FreeInstance(r);
      free(bytes);
      CHECK(p_fmi2SetFMUstate(a, copy) == fmi2OK, "set the deserialized state");
      CHECK(p_fmi2FreeFMUstate(a, &copy) == fmi2OK, "free the copy");
    }
  }
  /* Saving into the state that exists allocates nothing either. */
  long get_allocations = g_allocations;
  CHECK(p_fmi2GetFMUstate(a, &saved) == fmi2OK, "fmi2GetFMUstate again");
  get_allocations = g_allocations - get_allocations;
#ifdef CHUTEDYN_FMU_COUNT_ALLOCATIONS
  CHECK(allocations == 0 && rewind_allocations == 0 && get_allocations == 0,
        "allocations: %ld in fmi2DoStep and fmi2GetReal, %ld in fmi2SetFMUstate, %ld in "
        "fmi2GetFMUstate",
        allocations, rewind_allocations, get_allocations);
  printf("allocations in %d steps, the rewinds and the saves: %ld\n", 3 * (to - from),
         allocations + rewind_allocations + get_allocations);
#else
  (void)allocations;
  (void)rewind_allocations;
  (void)get_allocations;
  printf("allocations not counted (a sanitizer owns malloc)\n");
#endif

  /* ---- a step that fails ---- */
  const double t_now = to * dt;
  const double storm = 1e300, calm = 0;
  outputs(a, at10);
  CHECK(p_fmi2SetReal(a, &g_wind_vr[0], 1, &storm) == fmi2OK, "a finite wind is an input");
  EXPECT_REFUSED(p_fmi2DoStep(a, t_now, dt, fmi2False), fmi2Discard, "failed");
  double last = -1;
  CHECK(
      p_fmi2GetRealStatus(a, fmi2LastSuccessfulTime, &last) == fmi2OK && fabs(last - t_now) < 1e-9,
      "fmi2LastSuccessfulTime %g, not %g", last, t_now);
  outputs(a, values);
  CHECK(memcmp(values, at10, sizeof values) == 0, "a failed step changed the outputs");
  CHECK(p_fmi2SetReal(a, &g_wind_vr[0], 1, &calm) == fmi2OK, "calm again");
  CHECK(p_fmi2DoStep(a, t_now, dt, fmi2False) == fmi2OK, "the drop goes on: %s", g_last_message);
  outputs(a, values);
  CHECK(fabs(values[0] - (t_now + dt)) < 1e-9 && values[3] > at10[3], "t %g, z1 %g after %g",
        values[0], values[3], at10[3]);
  (void)t_end;

  CHECK(p_fmi2Terminate(a) == fmi2OK, "terminate");
  CHECK(p_fmi2FreeFMUstate(a, &saved) == fmi2OK, "free the state");
  p_fmi2FreeInstance(a);
  dlclose(so);
  free(g_description);
  if (g_failures == 0) printf("PASS\n");
  return g_failures == 0 ? 0 : 1;
}
