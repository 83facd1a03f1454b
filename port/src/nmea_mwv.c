/* NMEA 0183 MWV parser and the wind-sensor backend on it (nmea_mwv.h). */
#include "chutedyn/port/nmea_mwv.h"

#include <math.h>
#include <string.h>

/* Characters from '$' up to the checksum's last digit: 82 less CR LF. */
#define MAX_CONTENT (CHUTEDYN_NMEA_MAX_SENTENCE - 2)

void chutedyn_nmea_init(chutedyn_nmea_parser* parser) {
  memset(parser, 0, sizeof *parser);
}

static int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

/* A plain decimal in [begin, end): digits with at most one '.', at least one
 * digit, at most 9 significant digits. */
static int parse_decimal(const char* begin, const char* end, float* out) {
  static const float powers[10] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f};
  uint32_t mantissa = 0;
  int digits = 0, decimals = 0, seen_point = 0;
  const char* p;
  for (p = begin; p < end; ++p) {
    if (*p == '.') {
      if (seen_point) return -1;
      seen_point = 1;
      continue;
    }
    if (*p < '0' || *p > '9') return -1;
    if (digits == 9) return -1;
    /* leading zeros do not count against the 9 digits */
    if (mantissa != 0 || *p != '0') ++digits;
    mantissa = mantissa * 10u + (uint32_t)(*p - '0');
    if (seen_point) ++decimals;
    if (decimals > 9) return -1;
  }
  if (p == begin || (end - begin == 1 && seen_point)) return -1;
  *out = (float)mantissa / powers[decimals];
  return 0;
}

/* Checks the sentence in line[0..length) (no CR LF) and decodes it. */
static chutedyn_nmea_event finish(const chutedyn_nmea_parser* parser, chutedyn_mwv* out) {
  const char* s = parser->line;
  const uint32_t n = parser->length;
  uint32_t star = 0, i;
  uint8_t sum = 0;
  const char* field[6];
  const char* field_end[6];
  uint32_t fields = 0;
  chutedyn_mwv m;

  for (i = 1; i < n && s[i] != '*'; ++i)
    sum = (uint8_t)(sum ^ (uint8_t)s[i]);
  star = i;
  if (star + 3 != n) return CHUTEDYN_NMEA_BAD_CHECKSUM; /* no '*', or not 2 digits after */
  {
    const int hi = hex_value(s[star + 1]), lo = hex_value(s[star + 2]);
    if (hi < 0 || lo < 0 || (uint8_t)(hi * 16 + lo) != sum) return CHUTEDYN_NMEA_BAD_CHECKSUM;
  }
  /* Address: $ttMWV, */
  if (star < 7 || s[3] != 'M' || s[4] != 'W' || s[5] != 'V' || s[6] != ',')
    return CHUTEDYN_NMEA_OTHER;
  field[0] = s + 7;
  for (i = 7; i <= star; ++i) {
    if (i == star || s[i] == ',') {
      if (fields == 6) return CHUTEDYN_NMEA_MALFORMED;
      field_end[fields] = s + i;
      ++fields;
      if (i < star && fields < 6) field[fields] = s + i + 1;
    }
  }
  if (fields != 5) return CHUTEDYN_NMEA_MALFORMED;
  for (i = 1; i < 5; i += 2) /* reference, unit, then status: one letter each */
    if (field_end[i] - field[i] != 1) return CHUTEDYN_NMEA_MALFORMED;
  if (field_end[4] - field[4] != 1) return CHUTEDYN_NMEA_MALFORMED;
  if (parse_decimal(field[0], field_end[0], &m.angle_deg) != 0 || !(m.angle_deg < 360.0f))
    return CHUTEDYN_NMEA_MALFORMED;
  if (parse_decimal(field[2], field_end[2], &m.speed) != 0) return CHUTEDYN_NMEA_MALFORMED;
  m.reference = field[1][0];
  m.unit = field[3][0];
  if (m.reference != 'R' && m.reference != 'T') return CHUTEDYN_NMEA_MALFORMED;
  if (m.unit != 'K' && m.unit != 'M' && m.unit != 'N' && m.unit != 'S')
    return CHUTEDYN_NMEA_MALFORMED;
  if (field[4][0] != 'A' && field[4][0] != 'V') return CHUTEDYN_NMEA_MALFORMED;
  m.status_ok = field[4][0] == 'A' ? 1u : 0u;
  *out = m;
  return CHUTEDYN_NMEA_MWV;
}

static chutedyn_nmea_event count(chutedyn_nmea_parser* parser, chutedyn_nmea_event e) {
  chutedyn_nmea_counters* c = &parser->counters;
  switch (e) {
    case CHUTEDYN_NMEA_MWV:
      ++c->mwv;
      break;
    case CHUTEDYN_NMEA_OTHER:
      ++c->other;
      break;
    case CHUTEDYN_NMEA_BAD_CHECKSUM:
      ++c->bad_checksum;
      break;
    case CHUTEDYN_NMEA_TOO_LONG:
      ++c->too_long;
      break;
    case CHUTEDYN_NMEA_TRUNCATED:
      ++c->truncated;
      break;
    case CHUTEDYN_NMEA_MALFORMED:
      ++c->malformed;
      break;
    case CHUTEDYN_NMEA_NONE:
      break;
  }
  return e;
}

chutedyn_nmea_event chutedyn_nmea_feed(chutedyn_nmea_parser* parser, uint8_t byte,
                                       chutedyn_mwv* out) {
  const char c = (char)byte;
  if (c == '$') {
    const int was_open = parser->in_sentence && !parser->overflowed;
    parser->in_sentence = 1;
    parser->overflowed = 0;
    parser->line[0] = '$';
    parser->length = 1;
    return was_open ? count(parser, CHUTEDYN_NMEA_TRUNCATED) : CHUTEDYN_NMEA_NONE;
  }
  if (!parser->in_sentence) {
    if (c != '\r' && c != '\n') ++parser->counters.bytes_outside;
    return CHUTEDYN_NMEA_NONE;
  }
  if (c == '\r' || c == '\n') {
    const int overflowed = parser->overflowed;
    parser->in_sentence = 0;
    parser->overflowed = 0;
    if (overflowed) return CHUTEDYN_NMEA_NONE; /* reported when it overflowed */
    return count(parser, finish(parser, out));
  }
  if (parser->overflowed) return CHUTEDYN_NMEA_NONE;
  if (parser->length == MAX_CONTENT) {
    parser->overflowed = 1;
    return count(parser, CHUTEDYN_NMEA_TOO_LONG);
  }
  parser->line[parser->length++] = c;
  return CHUTEDYN_NMEA_NONE;
}

const char* chutedyn_nmea_event_name(chutedyn_nmea_event event) {
  switch (event) {
    case CHUTEDYN_NMEA_NONE:
      return "none";
    case CHUTEDYN_NMEA_MWV:
      return "MWV sentence";
    case CHUTEDYN_NMEA_OTHER:
      return "other sentence (ignored)";
    case CHUTEDYN_NMEA_BAD_CHECKSUM:
      return "bad or missing checksum";
    case CHUTEDYN_NMEA_TOO_LONG:
      return "sentence longer than 82 characters";
    case CHUTEDYN_NMEA_TRUNCATED:
      return "sentence cut short by a new '$'";
    case CHUTEDYN_NMEA_MALFORMED:
      return "MWV sentence with missing or bad fields";
  }
  return "unknown event";
}

int chutedyn_mwv_to_earth(const chutedyn_mwv* mwv, float heading_deg,
                          const float platform_velocity_earth_m_s[3], float velocity_earth_m_s[3]) {
  const float deg = 3.14159265358979f / 180.0f;
  float speed_m_s, from_rad;
  switch (mwv->unit) {
    case 'K':
      speed_m_s = mwv->speed / 3.6f;
      break;
    case 'M':
      speed_m_s = mwv->speed;
      break;
    case 'N':
      speed_m_s = mwv->speed * (1852.0f / 3600.0f);
      break;
    case 'S':
      speed_m_s = mwv->speed * 0.44704f;
      break;
    default:
      return -1;
  }
  if (mwv->reference != 'R' && mwv->reference != 'T') return -1;
  /* The wind comes from the bearing heading + angle: it blows the other way. */
  from_rad = (heading_deg + mwv->angle_deg) * deg;
  velocity_earth_m_s[0] = -speed_m_s * cosf(from_rad);
  velocity_earth_m_s[1] = -speed_m_s * sinf(from_rad);
  velocity_earth_m_s[2] = 0.0f;
  /* Apparent wind is relative to the platform: add its ground velocity. */
  if (mwv->reference == 'R' && platform_velocity_earth_m_s != NULL) {
    int i;
    for (i = 0; i < 3; ++i)
      velocity_earth_m_s[i] += platform_velocity_earth_m_s[i];
  }
  return 0;
}

void chutedyn_nmea_wind_sensor_init(chutedyn_nmea_wind_sensor* sensor, float heading_deg) {
  memset(sensor, 0, sizeof *sensor);
  chutedyn_nmea_init(&sensor->parser);
  sensor->heading_deg = heading_deg;
}

uint32_t chutedyn_nmea_wind_sensor_feed(chutedyn_nmea_wind_sensor* sensor, const uint8_t* bytes,
                                        size_t count_bytes, uint64_t now_us) {
  uint32_t accepted = 0;
  size_t i;
  for (i = 0; i < count_bytes; ++i) {
    chutedyn_mwv m;
    if (chutedyn_nmea_feed(&sensor->parser, bytes[i], &m) != CHUTEDYN_NMEA_MWV) continue;
    if (chutedyn_mwv_to_earth(&m, sensor->heading_deg, sensor->platform_velocity_earth_m_s,
                              sensor->latest.velocity_earth_m_s) != 0) {
      ++sensor->conversion_errors;
      continue;
    }
    sensor->latest.timestamp_us = now_us;
    sensor->latest.valid = m.status_ok;
    sensor->has_sample = 1;
    ++accepted;
  }
  return accepted;
}

static chutedyn_wind_read_result nmea_read(void* context, uint64_t now_us,
                                           chutedyn_wind_sample* sample) {
  const chutedyn_nmea_wind_sensor* sensor = (const chutedyn_nmea_wind_sensor*)context;
  (void)now_us;
  if (!sensor->has_sample) return CHUTEDYN_WIND_READ_NO_DATA;
  *sample = sensor->latest;
  return CHUTEDYN_WIND_READ_OK;
}

static void nmea_reset(void* context) {
  chutedyn_nmea_wind_sensor* sensor = (chutedyn_nmea_wind_sensor*)context;
  float platform[3];
  memcpy(platform, sensor->platform_velocity_earth_m_s, sizeof platform);
  chutedyn_nmea_wind_sensor_init(sensor, sensor->heading_deg);
  memcpy(sensor->platform_velocity_earth_m_s, platform, sizeof platform);
}

chutedyn_wind_sensor chutedyn_nmea_wind_sensor_hook(chutedyn_nmea_wind_sensor* sensor) {
  chutedyn_wind_sensor hook;
  hook.context = sensor;
  hook.read = nmea_read;
  hook.reset = nmea_reset;
  return hook;
}
