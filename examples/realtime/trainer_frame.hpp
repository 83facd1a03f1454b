// The trainer datagram: one UDP datagram per frame with the canopy's
// position, attitude and velocities, in a fixed-size, versioned,
// little-endian layout that does not depend on the sender's scalar, byte
// order or compiler (every field is written byte by byte).
//
// Layout, version 1, 128 bytes (offsets in bytes; f32/f64 are IEEE 754):
//   0  u32  magic 0x46544443 (the bytes "CDTF")
//   4  u16  version = 1
//   6  u16  size = 128
//   8  u32  sequence number (frame counter of the sender, from 0)
//  12  u32  status of the last step (chutedyn_status / chutedyn::Status)
//  16  u32  step flags of the last step (bits 16..31: wind/sensor health)
//  20  u32  reserved, 0
//  24  u64  step count since the start of the drop
//  32  f64  simulation time, s
//  40  f64  x1, y1, z1: position of the canopy centroid, Earth axes, m (z down)
//  64  f32  theta, phi, psi: Euler angles, rad
//  76  f32  u, v, w: velocity of the centroid, body axes, m/s
//  88  f32  p, q, r: body rates, rad/s
// 100  f32  velocity of the centroid, Earth axes (north, east, down), m/s
// 112  f32  attitude: angle of the symmetry axis to the vertical, rad
// 116  f32  incidence at the canopy, rad
// 120  f32  canopy airspeed, m/s
// 124  u32  CRC-32 (IEEE) of bytes 0..123
// A receiver checks magic, version, size and CRC and rejects anything else.
#ifndef CHUTEDYN_EXAMPLES_TRAINER_FRAME_HPP
#define CHUTEDYN_EXAMPLES_TRAINER_FRAME_HPP

#include <array>
#include <cstddef>
#include <cstdint>

namespace chutedyn::trainer {

inline constexpr std::uint32_t kMagic = 0x46544443u;
inline constexpr std::uint16_t kVersion = 1;
inline constexpr std::size_t kFrameBytes = 128;

struct Frame {
  std::uint32_t sequence = 0;
  std::uint32_t status = 0;
  std::uint32_t flags = 0;
  std::uint64_t step_count = 0;
  double time_s = 0;
  double position_earth_m[3] = {0, 0, 0};
  float euler_rad[3] = {0, 0, 0};  // theta, phi, psi
  float velocity_body_m_s[3] = {0, 0, 0};
  float rates_body_rad_s[3] = {0, 0, 0};
  float velocity_earth_m_s[3] = {0, 0, 0};
  float attitude_rad = 0;
  float alpha_c_rad = 0;
  float airspeed_c_m_s = 0;
};

enum class DecodeResult { ok, wrong_size, wrong_magic, wrong_version, bad_crc };
const char* decode_result_name(DecodeResult r);

std::array<unsigned char, kFrameBytes> encode(const Frame& f);
DecodeResult decode(const unsigned char* data, std::size_t size, Frame& out);

}  // namespace chutedyn::trainer

#endif  // CHUTEDYN_EXAMPLES_TRAINER_FRAME_HPP
