#include "dis_entity_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace chutedyn::dis {
namespace {

void put_u8(unsigned char* p, std::uint8_t v) {
  p[0] = v;
}
void put_u16(unsigned char* p, std::uint16_t v) {
  p[0] = static_cast<unsigned char>(v >> 8);
  p[1] = static_cast<unsigned char>(v);
}
void put_u32(unsigned char* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    p[i] = static_cast<unsigned char>(v >> (24 - 8 * i));
}
void put_u64(unsigned char* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i)
    p[i] = static_cast<unsigned char>(v >> (56 - 8 * i));
}
void put_f32(unsigned char* p, float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  put_u32(p, bits);
}
void put_f64(unsigned char* p, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  put_u64(p, bits);
}

void put_type(unsigned char* p, const EntityIdentity& id) {
  put_u8(p + 0, id.kind);
  put_u8(p + 1, id.domain);
  put_u16(p + 2, id.country);
  put_u8(p + 4, id.category);
  put_u8(p + 5, id.subcategory);
  put_u8(p + 6, id.specific);
  put_u8(p + 7, id.extra);
}

// DIS time: the part of the hour in units of 3600 / 2^31 s, bit 0 clear
// (relative: the drop's own clock).
std::uint32_t timestamp(double t_s) {
  double within = std::fmod(t_s, 3600.0);
  if (!(within >= 0)) within = 0;  // a negative or non-finite time: the hour's start
  const double units = std::floor(within / 3600.0 * 2147483648.0);
  const auto u = static_cast<std::uint32_t>(std::min(units, 2147483647.0));
  return u << 1;
}

}  // namespace

std::array<double, 3> ecef_euler_angles(const Matrix3<double>& c) {
  // C = Rz(psi) Ry(theta) Rx(phi): c(2,0) = -sin(theta).
  const double s = std::max(-1.0, std::min(1.0, -c(2, 0)));
  return {std::atan2(c(1, 0), c(0, 0)), std::asin(s), std::atan2(c(2, 1), c(2, 2))};
}

bool valid_marking(const std::string& text) {
  if (text.empty() || text.size() > 11) return false;
  for (const char c : text)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

std::array<unsigned char, kEntityStateBytes> encode_entity_state(const EntityIdentity& id,
                                                                 const DropOnEarth& drop,
                                                                 double t_s,
                                                                 const StateVector<double>& y) {
  std::array<unsigned char, kEntityStateBytes> pdu{};
  unsigned char* p = pdu.data();
  put_u8(p + 0, 7);
  put_u8(p + 1, id.exercise);
  put_u8(p + 2, 1);
  put_u8(p + 3, 1);
  put_u32(p + 4, timestamp(t_s));
  put_u16(p + 8, static_cast<std::uint16_t>(kEntityStateBytes));
  put_u16(p + 12, id.site);
  put_u16(p + 14, id.application);
  put_u16(p + 16, id.entity);
  put_u8(p + 18, id.force);
  put_type(p + 20, id);
  put_type(p + 28, id);
  const EulerTrig<double> e =
      EulerTrig<double>::from_angles(y(state::theta), y(state::phi), y(state::psi));
  const Matrix3<double> c_ned_body = body_to_earth(e);
  const Matrix3<double>& c_ecef_ned = drop.plane.ned_to_ecef_rotation();
  const Vector3<double> v_ecef =
      c_ecef_ned * (c_ned_body * Vector3<double>(y(state::u), y(state::v), y(state::w)));
  for (int i = 0; i < 3; ++i)
    put_f32(p + 36 + 4 * i, static_cast<float>(v_ecef(i)));
  const Vector3<double> x_ecef = drop.plane.ned_to_ecef(Vector3<double>(
      y(state::x1) - drop.x0_m, y(state::y1) - drop.y0_m, y(state::z1) - drop.z0_m));
  for (int i = 0; i < 3; ++i)
    put_f64(p + 48 + 8 * i, x_ecef(i));
  const std::array<double, 3> euler = ecef_euler_angles(c_ecef_ned * c_ned_body);
  for (int i = 0; i < 3; ++i)
    put_f32(p + 72 + 4 * i, static_cast<float>(euler[static_cast<std::size_t>(i)]));
  put_u8(p + 88, 3);
  put_f32(p + 116, static_cast<float>(y(state::p)));
  put_f32(p + 120, static_cast<float>(y(state::q)));
  put_f32(p + 124, static_cast<float>(y(state::r)));
  put_u8(p + 128, 1);
  for (std::size_t i = 0; i < 11 && i < id.marking.size(); ++i)
    put_u8(p + 129 + i, static_cast<std::uint8_t>(id.marking[i]));
  return pdu;
}

}  // namespace chutedyn::dis
