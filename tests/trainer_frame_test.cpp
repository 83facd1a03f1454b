// The trainer datagram's documented layout (examples/realtime/trainer_frame.hpp):
// bytes at their offsets in little-endian order, a lossless round trip, and
// every rejection.
#include <gtest/gtest.h>

#include <cstring>

#include "trainer_frame.hpp"

namespace chutedyn::trainer {
namespace {

Frame sample_frame() {
  Frame f;
  f.sequence = 0x01020304u;
  f.status = 39;
  f.flags = 0x00100200u;
  f.step_count = 0x1122334455667788ull;
  f.time_s = 1.5;
  f.position_earth_m[0] = -2.0;
  f.position_earth_m[1] = 1e6 + 0.125;  // a position far out keeps its double precision
  f.position_earth_m[2] = 3000.25;
  for (int i = 0; i < 3; ++i) {
    f.euler_rad[i] = 0.1f * static_cast<float>(i + 1);
    f.velocity_body_m_s[i] = 1.0f + static_cast<float>(i);
    f.rates_body_rad_s[i] = -0.5f * static_cast<float>(i);
    f.velocity_earth_m_s[i] = 7.25f * static_cast<float>(i);
  }
  f.attitude_rad = 0.25f;
  f.alpha_c_rad = 0.5f;
  f.airspeed_c_m_s = 7.5f;
  return f;
}

TEST(TrainerFrame, BytesAreWhereTheLayoutSays) {
  const auto b = encode(sample_frame());
  ASSERT_EQ(b.size(), 128u);
  EXPECT_EQ(std::memcmp(b.data(), "CDTF", 4), 0);
  EXPECT_EQ(b[4], 1);  // version 1, little-endian u16
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 128);
  EXPECT_EQ(b[7], 0);
  const unsigned char seq[] = {0x04, 0x03, 0x02, 0x01};
  EXPECT_EQ(std::memcmp(b.data() + 8, seq, 4), 0);
  EXPECT_EQ(b[12], 39);
  const unsigned char steps[] = {0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11};
  EXPECT_EQ(std::memcmp(b.data() + 24, steps, 8), 0);
  // 1.5 = 0x3FF8000000000000; -2.0 = 0xC000000000000000; 7.5f = 0x40F00000.
  const unsigned char t[] = {0, 0, 0, 0, 0, 0, 0xF8, 0x3F};
  EXPECT_EQ(std::memcmp(b.data() + 32, t, 8), 0);
  const unsigned char x[] = {0, 0, 0, 0, 0, 0, 0, 0xC0};
  EXPECT_EQ(std::memcmp(b.data() + 40, x, 8), 0);
  const unsigned char airspeed[] = {0, 0, 0xF0, 0x40};
  EXPECT_EQ(std::memcmp(b.data() + 120, airspeed, 4), 0);
  EXPECT_EQ(b[20] | b[21] | b[22] | b[23], 0);  // reserved
}

TEST(TrainerFrame, RoundTripIsExact) {
  const Frame in = sample_frame();
  const auto b = encode(in);
  Frame out;
  ASSERT_EQ(decode(b.data(), b.size(), out), DecodeResult::ok);
  EXPECT_EQ(out.sequence, in.sequence);
  EXPECT_EQ(out.status, in.status);
  EXPECT_EQ(out.flags, in.flags);
  EXPECT_EQ(out.step_count, in.step_count);
  EXPECT_EQ(out.time_s, in.time_s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(out.position_earth_m[i], in.position_earth_m[i]);
    EXPECT_EQ(out.euler_rad[i], in.euler_rad[i]);
    EXPECT_EQ(out.velocity_body_m_s[i], in.velocity_body_m_s[i]);
    EXPECT_EQ(out.rates_body_rad_s[i], in.rates_body_rad_s[i]);
    EXPECT_EQ(out.velocity_earth_m_s[i], in.velocity_earth_m_s[i]);
  }
  EXPECT_EQ(out.attitude_rad, in.attitude_rad);
  EXPECT_EQ(out.alpha_c_rad, in.alpha_c_rad);
  EXPECT_EQ(out.airspeed_c_m_s, in.airspeed_c_m_s);
}

TEST(TrainerFrame, RejectsWhatIsNotAVersion1Frame) {
  const auto good = encode(sample_frame());
  Frame out;
  EXPECT_EQ(decode(good.data(), 127, out), DecodeResult::wrong_size);
  auto b = good;
  b[0] = 'X';
  EXPECT_EQ(decode(b.data(), b.size(), out), DecodeResult::wrong_magic);
  b = good;
  b[4] = 2;
  EXPECT_EQ(decode(b.data(), b.size(), out), DecodeResult::wrong_version);
  b = good;
  b[6] = 64;
  EXPECT_EQ(decode(b.data(), b.size(), out), DecodeResult::wrong_version);
  b = good;
  b[50] ^= 0x01;
  EXPECT_EQ(decode(b.data(), b.size(), out), DecodeResult::bad_crc);
  EXPECT_STREQ(decode_result_name(DecodeResult::bad_crc), "CRC mismatch");
}

}  // namespace
}  // namespace chutedyn::trainer
