/* The port layer used from real C (compiled as C99, not C++): a backend
 * written against wind_sensor.h, the NMEA parser and the NMEA sensor, and
 * every error path of the parser. Prints the number of checks and fails if
 * any check failed or if fewer checks ran than expected. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "chutedyn/port/nmea_mwv.h"
#include "chutedyn/port/wind_sensor.h"

/* A backend in C: a constant wind, counting its calls. */
typedef struct constant_sensor {
  chutedyn_wind_sample sample;
  int reads, resets;
} constant_sensor;

static chutedyn_wind_read_result constant_read(void* context, uint64_t now_us,
                                               chutedyn_wind_sample* out) {
  constant_sensor* s = (constant_sensor*)context;
  ++s->reads;
  s->sample.timestamp_us = now_us;
  *out = s->sample;
  return CHUTEDYN_WIND_READ_OK;
}

static void constant_reset(void* context) {
  ++((constant_sensor*)context)->resets;
}

static void sentence(char* out, size_t size, const char* body) {
  unsigned x = 0;
  const char* p;
  for (p = body; *p != '\0'; ++p)
    x ^= (unsigned char)*p;
  snprintf(out, size, "$%s*%02X\r\n", body, x);
}

static chutedyn_nmea_event feed_text(chutedyn_nmea_parser* p, const char* text, chutedyn_mwv* m) {
  chutedyn_nmea_event last = CHUTEDYN_NMEA_NONE;
  for (; *text != '\0'; ++text) {
    const chutedyn_nmea_event e = chutedyn_nmea_feed(p, (uint8_t)*text, m);
    if (e != CHUTEDYN_NMEA_NONE) last = e;
  }
  return last;
}

int main(void) {
  char line[128];
  chutedyn_mwv m;
  chutedyn_nmea_parser parser;
  chutedyn_nmea_wind_sensor nmea;
  chutedyn_wind_sensor hook;
  chutedyn_wind_sample s;
  constant_sensor cs;
  float v[3];
  const int expected_checks = 25;

  /* The hook struct from C. */
  memset(&cs, 0, sizeof cs);
  cs.sample.velocity_earth_m_s[1] = 4.0f;
  cs.sample.valid = 1;
  hook.context = &cs;
  hook.read = constant_read;
  hook.reset = constant_reset;
  CHECK(hook.read(hook.context, 1234u, &s) == CHUTEDYN_WIND_READ_OK);
  CHECK(s.timestamp_us == 1234u && s.velocity_earth_m_s[1] == 4.0f && s.valid == 1);
  hook.reset(hook.context);
  CHECK(cs.reads == 1 && cs.resets == 1);

  /* The parser: a good sentence and each error path. */
  chutedyn_nmea_init(&parser);
  sentence(line, sizeof line, "WIMWV,225.0,T,10.0,M,A");
  CHECK(feed_text(&parser, line, &m) == CHUTEDYN_NMEA_MWV);
  CHECK(m.angle_deg == 225.0f && m.reference == 'T' && m.speed == 10.0f && m.unit == 'M');
  CHECK(chutedyn_mwv_to_earth(&m, 0.0f, NULL, v) == 0);
  CHECK(fabsf(v[0] - 7.0710678f) < 1e-5f && fabsf(v[1] - 7.0710678f) < 1e-5f);
  CHECK(feed_text(&parser, "$WIMWV,225.0,T,10.0,M,A*00\r\n", &m) == CHUTEDYN_NMEA_BAD_CHECKSUM);
  CHECK(feed_text(&parser, "$WIMWV,225.0,T,10.0,M,A\r\n", &m) == CHUTEDYN_NMEA_BAD_CHECKSUM);
  sentence(line, sizeof line, "WIMWV,225.0,T,,M,A");
  CHECK(feed_text(&parser, line, &m) == CHUTEDYN_NMEA_MALFORMED);
  sentence(line, sizeof line, "GPRMC,1,2,3");
  CHECK(feed_text(&parser, line, &m) == CHUTEDYN_NMEA_OTHER);
  CHECK(feed_text(&parser, "$WIMWV,22$", &m) == CHUTEDYN_NMEA_TRUNCATED);
  chutedyn_nmea_init(&parser);
  {
    int i;
    chutedyn_nmea_event e = CHUTEDYN_NMEA_NONE, first = CHUTEDYN_NMEA_NONE;
    e = chutedyn_nmea_feed(&parser, (uint8_t)'$', &m);
    for (i = 0; i < 200; ++i) {
      e = chutedyn_nmea_feed(&parser, (uint8_t)'A', &m);
      if (e != CHUTEDYN_NMEA_NONE && first == CHUTEDYN_NMEA_NONE) first = e;
    }
    CHECK(first == CHUTEDYN_NMEA_TOO_LONG);
    CHECK(chutedyn_nmea_feed(&parser, (uint8_t)'\n', &m) == CHUTEDYN_NMEA_NONE);
  }
  CHECK(parser.counters.too_long == 1u && parser.length <= 80u);
  CHECK(strcmp(chutedyn_nmea_event_name(CHUTEDYN_NMEA_BAD_CHECKSUM), "bad or missing checksum") ==
        0);
  m.unit = 'Z';
  CHECK(chutedyn_mwv_to_earth(&m, 0.0f, NULL, v) == -1);
  m.unit = 'M';
  m.reference = 'Q';
  CHECK(chutedyn_mwv_to_earth(&m, 0.0f, NULL, v) == -1);

  /* The NMEA sensor through the hook, as the simulator uses it. */
  chutedyn_nmea_wind_sensor_init(&nmea, 90.0f);
  hook = chutedyn_nmea_wind_sensor_hook(&nmea);
  CHECK(hook.read(hook.context, 0u, &s) == CHUTEDYN_WIND_READ_NO_DATA);
  sentence(line, sizeof line, "WIMWV,090.0,R,10.0,M,A"); /* from the south on an east heading */
  CHECK(chutedyn_nmea_wind_sensor_feed(&nmea, (const uint8_t*)line, strlen(line), 5000u) == 1u);
  CHECK(hook.read(hook.context, 6000u, &s) == CHUTEDYN_WIND_READ_OK);
  CHECK(s.timestamp_us == 5000u && s.valid == 1);
  CHECK(fabsf(s.velocity_earth_m_s[0] - 10.0f) < 1e-4f && fabsf(s.velocity_earth_m_s[1]) < 1e-4f);
  sentence(line, sizeof line, "WIMWV,090.0,R,10.0,X,A");
  CHECK(chutedyn_nmea_wind_sensor_feed(&nmea, (const uint8_t*)line, strlen(line), 7000u) == 0u);
  hook.reset(hook.context);
  CHECK(hook.read(hook.context, 8000u, &s) == CHUTEDYN_WIND_READ_NO_DATA);

  printf("%d checks, %d failed\n", checks, failures);
  if (checks != expected_checks) {
    fprintf(stderr, "expected %d checks to run, ran %d\n", expected_checks, checks);
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
