/* The wind-sensor hook: how the simulator reads a wind sensor, from C or C++.
 *
 * A backend fills a chutedyn_wind_sensor (a context pointer and two function
 * pointers); the C++ adapter chutedyn::SensorWind (sensor_wind.hpp) calls
 * read() once at the start of every step and checks what it gets. No heap,
 * no globals: the backend's state lives behind context, owned by the caller.
 *
 * Axes and units: the air's velocity in Earth axes, m/s (x1 north, y1 east,
 * z1 down, as lib/docs/MODEL.md; the NMEA backend needs north and east).
 * Timestamps are microseconds on the simulation's clock (the time the
 * simulator passes as now_us: t0 + n h).
 */
#ifndef CHUTEDYN_PORT_WIND_SENSOR_H
#define CHUTEDYN_PORT_WIND_SENSOR_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct chutedyn_wind_sample {
  uint64_t timestamp_us;       /* when it was measured; a new sample has a new timestamp */
  float velocity_earth_m_s[3]; /* air velocity, Earth axes */
  uint8_t valid;               /* nonzero: the sensor vouches for it (e.g. NMEA status A) */
} chutedyn_wind_sample;

typedef enum chutedyn_wind_read_result {
  CHUTEDYN_WIND_READ_OK = 0,      /* *sample written: the latest sample (may be a repeat) */
  CHUTEDYN_WIND_READ_NO_DATA = 1, /* no sample yet; *sample untouched */
  CHUTEDYN_WIND_READ_ERROR = 2    /* sensor or bus error; *sample untouched */
} chutedyn_wind_read_result;

typedef struct chutedyn_wind_sensor {
  void* context;
  /* Required. The latest sample at or before now_us. Called once per step,
   * from the simulator's context; must not block. */
  chutedyn_wind_read_result (*read)(void* context, uint64_t now_us, chutedyn_wind_sample* sample);
  /* Optional (may be NULL): back to the initial state, called by the
   * simulator's init() and reset() (a log replay rewinds). */
  void (*reset)(void* context);
} chutedyn_wind_sensor;

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_PORT_WIND_SENSOR_H */
