/* libFuzzer target: any byte stream into the NMEA parser and the sensor.
 * Checks the invariants a UART-facing parser must keep whatever arrives:
 * the line never exceeds its buffer, every decoded MWV has a finite,
 * in-range angle and a finite non-negative speed and a known reference and
 * unit, the Earth-axes velocity is finite, and the counters add up. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "chutedyn/port/nmea_mwv.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  chutedyn_nmea_parser parser;
  chutedyn_nmea_wind_sensor sensor;
  uint32_t events = 0;
  size_t i;
  chutedyn_nmea_init(&parser);
  for (i = 0; i < size; ++i) {
    chutedyn_mwv m;
    const chutedyn_nmea_event e = chutedyn_nmea_feed(&parser, data[i], &m);
    if (parser.length > CHUTEDYN_NMEA_MAX_SENTENCE - 2) abort();
    if (e != CHUTEDYN_NMEA_NONE) ++events;
    if (e == CHUTEDYN_NMEA_MWV) {
      float v[3];
      if (!(m.angle_deg >= 0.0f && m.angle_deg < 360.0f)) abort();
      if (!(m.speed >= 0.0f && isfinite(m.speed))) abort();
      if (m.reference != 'R' && m.reference != 'T') abort();
      if (chutedyn_mwv_to_earth(&m, 123.0f, NULL, v) != 0) abort();
      if (!(isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]))) abort();
    }
  }
  {
    const chutedyn_nmea_counters* c = &parser.counters;
    if (c->mwv + c->other + c->bad_checksum + c->too_long + c->truncated + c->malformed != events)
      abort();
  }
  /* The same bytes through the sensor in two arbitrary chunks. */
  chutedyn_nmea_wind_sensor_init(&sensor, 0.0f);
  chutedyn_nmea_wind_sensor_feed(&sensor, data, size / 2, 1000u);
  chutedyn_nmea_wind_sensor_feed(&sensor, data + size / 2, size - size / 2, 2000u);
  if (sensor.has_sample) {
    chutedyn_wind_sensor hook = chutedyn_nmea_wind_sensor_hook(&sensor);
    chutedyn_wind_sample s;
    if (hook.read(hook.context, 3000u, &s) != CHUTEDYN_WIND_READ_OK) abort();
    if (!(isfinite(s.velocity_earth_m_s[0]) && isfinite(s.velocity_earth_m_s[1]))) abort();
  }
  return 0;
}
