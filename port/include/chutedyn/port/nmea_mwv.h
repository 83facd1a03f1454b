/* NMEA 0183 MWV (wind speed and angle) from a byte stream, and the wind
 * sensor backend built on it.
 *
 *   $--MWV,<angle>,<R|T>,<speed>,<K|M|N|S>,<A|V>*<hh><CR><LF>
 *
 * angle: the direction the wind comes FROM, degrees clockwise from the bow
 * (0 <= angle < 360); R relative (apparent, measured on the moving
 * platform), T true ("theoretical": platform motion removed), still
 * referenced to the bow; speed in km/h (K), m/s (M), knots (N) or statute
 * mph (S); status A valid, V invalid. Any two-letter talker (WI, II, ...).
 *
 * The parser takes bytes as a UART delivers them (one at a time, any split),
 * keeps at most 82 characters (the standard's limit), and never allocates or
 * calls the C library's number parsing. Rules, so that nothing is guessed:
 *   - a sentence starts at '$' (a '$' inside a sentence restarts it: the
 *     previous one was truncated) and ends at CR or LF;
 *   - the checksum is required, two hex digits, either case;
 *   - numbers are plain decimals (digits with at most one '.', at most 9
 *     significant digits); empty speed or angle fields are malformed.
 * Not thread-safe: feed and read from one context, or guard them.
 */
#ifndef CHUTEDYN_PORT_NMEA_MWV_H
#define CHUTEDYN_PORT_NMEA_MWV_H

#include <stddef.h>
#include <stdint.h>

#include "chutedyn/port/wind_sensor.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CHUTEDYN_NMEA_MAX_SENTENCE 82 /* including '$' and CR LF */

typedef enum chutedyn_nmea_event {
  CHUTEDYN_NMEA_NONE = 0,     /* byte consumed, no sentence complete */
  CHUTEDYN_NMEA_MWV,          /* a checked MWV sentence: *out written */
  CHUTEDYN_NMEA_OTHER,        /* a checked sentence of another type: ignored */
  CHUTEDYN_NMEA_BAD_CHECKSUM, /* checksum missing, not hex, or wrong */
  CHUTEDYN_NMEA_TOO_LONG,     /* more than 82 characters before the line end */
  CHUTEDYN_NMEA_TRUNCATED,    /* a new '$' arrived before the line end */
  CHUTEDYN_NMEA_MALFORMED     /* MWV with missing or bad fields */
} chutedyn_nmea_event;

typedef struct chutedyn_mwv {
  float angle_deg;   /* wind from, clockwise from the bow */
  char reference;    /* 'R' or 'T' */
  float speed;       /* in unit */
  char unit;         /* 'K', 'M', 'N' or 'S' */
  uint8_t status_ok; /* 1: status A */
} chutedyn_mwv;

typedef struct chutedyn_nmea_counters {
  uint32_t mwv, other, bad_checksum, too_long, truncated, malformed;
  uint32_t bytes_outside; /* bytes between sentences (noise) */
} chutedyn_nmea_counters;

typedef struct chutedyn_nmea_parser {
  char line[CHUTEDYN_NMEA_MAX_SENTENCE];
  uint32_t length; /* characters in line (from '$') */
  uint8_t in_sentence;
  uint8_t overflowed; /* too long: drop until the line end */
  chutedyn_nmea_counters counters;
} chutedyn_nmea_parser;

void chutedyn_nmea_init(chutedyn_nmea_parser* parser);
chutedyn_nmea_event chutedyn_nmea_feed(chutedyn_nmea_parser* parser, uint8_t byte,
                                       chutedyn_mwv* out);
const char* chutedyn_nmea_event_name(chutedyn_nmea_event event);

/* The air's velocity in Earth axes (x1 north, y1 east, z1 down) from an MWV
 * reading, given the platform's heading (degrees clockwise from north) and,
 * for relative wind, its velocity over the ground in Earth axes (NULL for a
 * fixed mast). Returns 0, or -1 for an unknown unit or reference. */
int chutedyn_mwv_to_earth(const chutedyn_mwv* mwv, float heading_deg,
                          const float platform_velocity_earth_m_s[3], float velocity_earth_m_s[3]);

/* A wind sensor fed with NMEA bytes: the latest MWV becomes the sample,
 * time-stamped when its line end arrived. */
typedef struct chutedyn_nmea_wind_sensor {
  chutedyn_nmea_parser parser;
  float heading_deg;
  float platform_velocity_earth_m_s[3];
  chutedyn_wind_sample latest;
  uint8_t has_sample;
  uint32_t conversion_errors;
} chutedyn_nmea_wind_sensor;

void chutedyn_nmea_wind_sensor_init(chutedyn_nmea_wind_sensor* sensor, float heading_deg);
/* Feeds bytes received by now_us; returns how many complete MWV sentences
 * were accepted as samples. */
uint32_t chutedyn_nmea_wind_sensor_feed(chutedyn_nmea_wind_sensor* sensor, const uint8_t* bytes,
                                        size_t count, uint64_t now_us);
/* The hook for the simulator: context points at sensor. */
chutedyn_wind_sensor chutedyn_nmea_wind_sensor_hook(chutedyn_nmea_wind_sensor* sensor);

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_PORT_NMEA_MWV_H */
