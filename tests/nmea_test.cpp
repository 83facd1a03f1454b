// The NMEA 0183 MWV parser and sensor backend on real-looking sentences,
// broken checksums, truncated and over-long lines, byte by byte.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "chutedyn/port/nmea_mwv.h"

namespace {

// XOR of the characters between '$' and '*', written out independently.
std::string with_checksum(const std::string& body) {
  unsigned x = 0;
  for (char c : body)
    x ^= static_cast<unsigned char>(c);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", x);
  return "$" + body + "*" + hex + "\r\n";
}

struct Fed {
  std::vector<chutedyn_nmea_event> events;
  std::vector<chutedyn_mwv> readings;
};

Fed feed(chutedyn_nmea_parser& p, const std::string& bytes) {
  Fed f;
  for (char c : bytes) {
    chutedyn_mwv m{};
    const chutedyn_nmea_event e = chutedyn_nmea_feed(&p, static_cast<uint8_t>(c), &m);
    if (e != CHUTEDYN_NMEA_NONE) f.events.push_back(e);
    if (e == CHUTEDYN_NMEA_MWV) f.readings.push_back(m);
  }
  return f;
}

TEST(NmeaTest, DecodesRealLookingSentences) {
  // Shapes of what ultrasonic anemometers send (Gill WindSonic: WI talker,
  // relative, m/s; marine instruments: II, knots, true).
  chutedyn_nmea_parser p;
  chutedyn_nmea_init(&p);
  const Fed f =
      feed(p, with_checksum("WIMWV,045.0,R,10.5,N,A") + with_checksum("IIMWV,270.0,T,7.25,M,A") +
                  with_checksum("WIMWV,359.9,T,036.0,K,V"));
  ASSERT_EQ(f.readings.size(), 3u);
  EXPECT_FLOAT_EQ(f.readings[0].angle_deg, 45.0f);
  EXPECT_EQ(f.readings[0].reference, 'R');
  EXPECT_FLOAT_EQ(f.readings[0].speed, 10.5f);
  EXPECT_EQ(f.readings[0].unit, 'N');
  EXPECT_EQ(f.readings[0].status_ok, 1u);
  EXPECT_FLOAT_EQ(f.readings[1].speed, 7.25f);
  EXPECT_EQ(f.readings[1].reference, 'T');
  EXPECT_FLOAT_EQ(f.readings[2].angle_deg, 359.9f);
  EXPECT_EQ(f.readings[2].status_ok, 0u);  // V: the sensor says invalid
  EXPECT_EQ(p.counters.mwv, 3u);
  // The checksum's hex digits may be lower case.
  const std::string body = "WIMWV,012.0,R,2.0,M,A";
  std::string s = with_checksum(body);
  const std::size_t star = s.find('*');
  s[star + 1] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[star + 1])));
  s[star + 2] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[star + 2])));
  EXPECT_EQ(feed(p, s).readings.size(), 1u);
}

TEST(NmeaTest, ArbitrarySplitsAndNoiseBetweenSentences) {
  const std::string stream = std::string("\xff\x00garbage", 9) +
                             with_checksum("WIMWV,180.0,R,5.0,M,A") + "\n\n" +
                             with_checksum(
                                 "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,"
                                 "46.9,M,,") +
                             with_checksum("WIMWV,090.0,R,5.0,M,A");
  chutedyn_nmea_parser p;
  chutedyn_nmea_init(&p);
  const Fed f = feed(p, stream);
  ASSERT_EQ(f.readings.size(), 2u);
  EXPECT_EQ(p.counters.other, 1u);          // a checked GGA sentence, ignored
  EXPECT_EQ(p.counters.bytes_outside, 9u);  // \xff \0 g a r b a g e
  EXPECT_FLOAT_EQ(f.readings[1].angle_deg, 90.0f);
}

TEST(NmeaTest, BrokenChecksumsAreRejected) {
  chutedyn_nmea_parser p;
  chutedyn_nmea_init(&p);
  std::string good = with_checksum("WIMWV,045.0,R,10.5,N,A");
  std::string flipped = good;
  flipped[8] = '6';  // one digit of the angle changed in transit
  std::string bad_digit = good;
  bad_digit[bad_digit.find('*') + 1] = 'G';
  std::string bad_low = good;  // the second digit not hex, in lower case
  bad_low[bad_low.find('*') + 2] = 'g';
  const Fed f = feed(p, flipped + bad_digit + bad_low + "$WIMWV,045.0,R,10.5,N,A\r\n" +
                            "$WIMWV,045.0,R,10.5,N,A*1\r\n" + "$WIMWV,045.0,R,10.5,N,A*166\r\n");
  EXPECT_TRUE(f.readings.empty());
  EXPECT_EQ(p.counters.bad_checksum, 6u);
  EXPECT_EQ(feed(p, good).readings.size(), 1u);  // and the parser recovers
}

TEST(NmeaTest, TruncatedAndOverLongLines) {
  chutedyn_nmea_parser p;
  chutedyn_nmea_init(&p);
  // Cut off mid-sentence by the next '$' (a dropped CR LF, a reset sensor).
  Fed f = feed(p, "$WIMWV,045.0,R,1" + with_checksum("WIMWV,046.0,R,10.5,N,A"));
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[0], CHUTEDYN_NMEA_TRUNCATED);
  EXPECT_EQ(f.events[1], CHUTEDYN_NMEA_MWV);
  // 82 characters with CR LF is the limit: exactly that is accepted ...
  const std::string body = "WIMWV,045.0,R,10.5,N,A";
  std::string longest = "IIXDR";
  while (with_checksum(longest).size() < 82)
    longest += "A";
  ASSERT_EQ(with_checksum(longest).size(), 82u);
  f = feed(p, with_checksum(longest));
  ASSERT_EQ(f.events.size(), 1u);
  EXPECT_EQ(f.events[0], CHUTEDYN_NMEA_OTHER);
  // ... one more is too long, reported once, and the next sentence is fine.
  f = feed(p, with_checksum(longest + "A") + with_checksum(body));
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[0], CHUTEDYN_NMEA_TOO_LONG);
  EXPECT_EQ(f.events[1], CHUTEDYN_NMEA_MWV);
  // A megabyte without a line end never overruns the buffer.
  f = feed(p, "$" + std::string(1 << 20, 'x') + "\n");
  EXPECT_EQ(f.events.size(), 1u);
  EXPECT_LE(p.length, 80u);
}

TEST(NmeaTest, MalformedFieldsAreNamed) {
  chutedyn_nmea_parser p;
  chutedyn_nmea_init(&p);
  for (const char* body :
       {"WIMWV,,R,10.5,N,A", "WIMWV,045.0,R,,N,A", "WIMWV,045.0,X,10.5,N,A",
        "WIMWV,045.0,R,10.5,Q,A", "WIMWV,045.0,R,10.5,N,Z", "WIMWV,045.0,R,10.5,N",
        "WIMWV,045.0,R,10.5,N,A,extra", "WIMWV,360.0,R,10.5,N,A", "WIMWV,-45.0,R,10.5,N,A",
        "WIMWV,045.0,R,1e3,N,A", "WIMWV,4.5.0,R,10.5,N,A", "WIMWV,045.0,R,1234567890,N,A",
        "WIMWV,045.0,RR,10.5,N,A",
        // 10 decimals (leading zeros do not count as digits, decimals do), a
        // lone point, two fields too many, an empty unit and status.
        "WIMWV,0.0000000001,R,10.5,N,A", "WIMWV,.,R,10.5,N,A", "WIMWV,045.0,R,10.5,N,A,x,y",
        "WIMWV,045.0,R,10.5,,A", "WIMWV,045.0,R,10.5,N,"}) {
    const Fed f = feed(p, with_checksum(body));
    ASSERT_EQ(f.events.size(), 1u) << body;
    EXPECT_EQ(f.events[0], CHUTEDYN_NMEA_MALFORMED) << body;
  }
  EXPECT_STREQ(chutedyn_nmea_event_name(CHUTEDYN_NMEA_MALFORMED),
               "MWV sentence with missing or bad fields");
}

TEST(NmeaTest, ConvertsUnitsAndAnglesToEarthAxes) {
  // Wind FROM the north-east (45 deg true) at 10 m/s blows toward the
  // south-west: v = -10 (cos 45, sin 45) in (north, east).
  chutedyn_mwv m{45.0f, 'T', 10.0f, 'M', 1};
  float v[3];
  ASSERT_EQ(chutedyn_mwv_to_earth(&m, 0.0f, nullptr, v), 0);
  EXPECT_NEAR(v[0], -7.0710678, 1e-5);
  EXPECT_NEAR(v[1], -7.0710678, 1e-5);
  EXPECT_EQ(v[2], 0.0f);
  // The angle is from the bow: heading 90 (east) + 90 = wind from the south.
  m = {90.0f, 'T', 10.0f, 'M', 1};
  ASSERT_EQ(chutedyn_mwv_to_earth(&m, 90.0f, nullptr, v), 0);
  EXPECT_NEAR(v[0], 10.0, 1e-5);
  EXPECT_NEAR(v[1], 0.0, 1e-5);
  // Units: 36 km/h, 19.438 kn, 22.369 mph are all 10 m/s.
  for (chutedyn_mwv u :
       {chutedyn_mwv{0.0f, 'T', 36.0f, 'K', 1}, chutedyn_mwv{0.0f, 'T', 19.4384449f, 'N', 1},
        chutedyn_mwv{0.0f, 'T', 22.3693629f, 'S', 1}}) {
    ASSERT_EQ(chutedyn_mwv_to_earth(&u, 0.0f, nullptr, v), 0);
    EXPECT_NEAR(v[0], -10.0, 1e-4) << u.unit;
  }
  // Relative wind on a platform moving north at 20 m/s in still air: the
  // sensor feels 20 m/s from dead ahead; the air itself is still.
  m = {0.0f, 'R', 20.0f, 'M', 1};
  const float platform[3] = {20.0f, 0.0f, 0.0f};
  ASSERT_EQ(chutedyn_mwv_to_earth(&m, 0.0f, platform, v), 0);
  EXPECT_NEAR(v[0], 0.0, 1e-5);
  EXPECT_NEAR(v[1], 0.0, 1e-5);
  m.unit = 'X';
  EXPECT_EQ(chutedyn_mwv_to_earth(&m, 0.0f, nullptr, v), -1);
}

TEST(NmeaTest, SensorBackendTimestampsAndResets) {
  chutedyn_nmea_wind_sensor s;
  chutedyn_nmea_wind_sensor_init(&s, 0.0f);
  chutedyn_wind_sensor hook = chutedyn_nmea_wind_sensor_hook(&s);
  chutedyn_wind_sample sample{};
  EXPECT_EQ(hook.read(hook.context, 0, &sample), CHUTEDYN_WIND_READ_NO_DATA);
  const std::string a = with_checksum("WIMWV,000.0,T,5.0,M,A");
  // Half a sentence now, the rest later: stamped when the line end arrives.
  const auto* bytes = reinterpret_cast<const uint8_t*>(a.data());
  EXPECT_EQ(chutedyn_nmea_wind_sensor_feed(&s, bytes, 10, 1000), 0u);
  EXPECT_EQ(chutedyn_nmea_wind_sensor_feed(&s, bytes + 10, a.size() - 10, 2500), 1u);
  ASSERT_EQ(hook.read(hook.context, 3000, &sample), CHUTEDYN_WIND_READ_OK);
  EXPECT_EQ(sample.timestamp_us, 2500u);
  EXPECT_NEAR(sample.velocity_earth_m_s[0], -5.0, 1e-6);
  EXPECT_EQ(sample.valid, 1u);
  const std::string v = with_checksum("WIMWV,000.0,T,5.0,M,V");
  chutedyn_nmea_wind_sensor_feed(&s, reinterpret_cast<const uint8_t*>(v.data()), v.size(), 4000);
  ASSERT_EQ(hook.read(hook.context, 4000, &sample), CHUTEDYN_WIND_READ_OK);
  EXPECT_EQ(sample.valid, 0u);
  hook.reset(hook.context);
  EXPECT_EQ(hook.read(hook.context, 5000, &sample), CHUTEDYN_WIND_READ_NO_DATA);
}

}  // namespace
