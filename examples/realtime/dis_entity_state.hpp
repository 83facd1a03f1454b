// The drop as a DIS entity (IEEE 1278.1-2012, DIS version 7): an Entity
// State PDU of 144 bytes, big-endian (network order), no variable
// parameters, that trainers and simulators on a DIS network draw and dead
// reckon. Offsets in bytes:
//   0  u8   protocol version 7        1  u8  exercise
//   2  u8   PDU type 1 (entity state) 3  u8  protocol family 1 (entity information)
//   4  u32  timestamp: (t mod 3600 s) in units of 3600 / 2^31 s, shifted
//           left one bit; bit 0 = 0 (relative time, the drop's clock)
//   8  u16  length 144                10  u8  PDU status 0, 11 u8 padding 0
//  12  u16  site, application, entity (the entity identifier)
//  18  u8   force (0 other)           19  u8  variable parameters 0
//  20  u8 x 8 entity type: kind, domain, country (u16), category,
//           subcategory, specific, extra; 28: the alternative type, the same
//  36  f32  x 3 linear velocity, ECEF, m/s
//  48  f64  x 3 location of the canopy centroid, ECEF (WGS84), m
//  72  f32  x 3 orientation psi, theta, phi of the body axes from the ECEF
//           axes (z-y-x rotations, rad)
//  84  u32  appearance 0
//  88  u8   dead reckoning algorithm 3 (DRM R, P, W: rotating, constant
//           velocity, world coordinates); 89: 15 bytes of 0
// 104  f32  x 3 linear acceleration 0 (not used by algorithm 3)
// 116  f32  x 3 angular velocity, body axes (p, q, r), rad/s
// 128  u8   marking character set 1 (ASCII); 129: 11 characters, 0-padded
// 140  u32  capabilities 0
// The body axes are the model's (MODEL.md section 1): x, y across the
// canopy, z its symmetry axis toward the payload. The Earth axes (x1 north,
// y1 east, z1 down) are the tangent plane at the release point
// (lib/docs/earth.md): the position at t = 0 is the release point.
#ifndef CHUTEDYN_EXAMPLES_REALTIME_DIS_ENTITY_STATE_HPP
#define CHUTEDYN_EXAMPLES_REALTIME_DIS_ENTITY_STATE_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "chutedyn/chutedyn.hpp"
#include "chutedyn/earth/wgs84.hpp"

namespace chutedyn::dis {

inline constexpr std::size_t kEntityStateBytes = 144;

// Who the entity is on the exercise (SISO-REF-010 enumerations; the
// defaults: a platform (kind 1) in the air domain (2), country and
// category 0, "other").
struct EntityIdentity {
  std::uint8_t exercise = 1;
  std::uint16_t site = 1, application = 1, entity = 1;
  std::uint8_t force = 0;
  std::uint8_t kind = 1, domain = 2;
  std::uint16_t country = 0;
  std::uint8_t category = 0, subcategory = 0, specific = 0, extra = 0;
  std::string marking = "CHUTEDYN";  // valid_marking(); the encoder writes 11 at most
};

// A marking a DIS receiver can show: 1 to 11 printable ASCII characters
// (character set 1), no more (the field is 11 bytes; nothing is cut).
bool valid_marking(const std::string& text);

// Where the drop is: the tangent plane at the release point and the
// model's position there at t = 0 (the Earth axes' offset).
struct DropOnEarth {
  earth::LocalTangentPlane<double> plane;
  double x0_m = 0, y0_m = 0, z0_m = 0;
};

// The PDU of the state y (the model's 12 states: SI, rad) at time t_s.
std::array<unsigned char, kEntityStateBytes> encode_entity_state(const EntityIdentity& id,
                                                                 const DropOnEarth& drop,
                                                                 double t_s,
                                                                 const StateVector<double>& y);

// The orientation's psi, theta, phi (rad) of a body whose axes are
// C_ecef_body's columns in ECEF (DIS's z-y-x Euler angles).
std::array<double, 3> ecef_euler_angles(const Matrix3<double>& c_ecef_body);

}  // namespace chutedyn::dis

#endif  // CHUTEDYN_EXAMPLES_REALTIME_DIS_ENTITY_STATE_HPP
