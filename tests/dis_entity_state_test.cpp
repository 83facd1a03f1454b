// The DIS Entity State PDU (examples/realtime/dis_entity_state.hpp): the
// layout at its offsets in network order, and its values against hand
// computations on the WGS84 Earth: the location is the tangent plane's
// ECEF point, the orientation's Euler angles rebuild the body's axes in
// ECEF, the velocity is the body velocity turned into ECEF, the time in
// DIS units.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "dis_entity_state.hpp"

namespace chutedyn {
namespace {

using Pdu = std::array<unsigned char, dis::kEntityStateBytes>;

std::uint64_t be(const Pdu& p, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v = (v << 8) | p[at + static_cast<std::size_t>(i)];
  return v;
}
// An f32 field, widened to double for the comparisons.
double be_f32(const Pdu& p, std::size_t at) {
  const auto bits = static_cast<std::uint32_t>(be(p, at, 4));
  float f = 0;
  std::memcpy(&f, &bits, sizeof f);
  return static_cast<double>(f);
}
double be_f64(const Pdu& p, std::size_t at) {
  const std::uint64_t bits = be(p, at, 8);
  double d = 0;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

dis::DropOnEarth at(double lat_deg, double lon_deg, double h_m) {
  dis::DropOnEarth d;
  earth::Geodetic<double> g;
  g.latitude_rad = deg_to_rad(lat_deg);
  g.longitude_rad = deg_to_rad(lon_deg);
  g.height_m = h_m;
  EXPECT_EQ(d.plane.init(g), Status::ok);
  return d;
}

StateVector<double> state_of(double theta_deg, double phi_deg, double psi_deg) {
  StateVector<double> y = StateVector<double>::Zero();
  y(state::theta) = deg_to_rad(theta_deg);
  y(state::phi) = deg_to_rad(phi_deg);
  y(state::psi) = deg_to_rad(psi_deg);
  return y;
}

// Rz(psi) Ry(theta) Rx(phi): the body's axes in ECEF from DIS's angles.
Matrix3<double> from_dis_angles(double psi, double theta, double phi) {
  const double cs = std::cos(psi), ss = std::sin(psi), ct = std::cos(theta), st = std::sin(theta),
               cf = std::cos(phi), sf = std::sin(phi);
  Matrix3<double> c;
  c << ct * cs, sf * st * cs - cf * ss, cf * st * cs + sf * ss,  //
      ct * ss, sf * st * ss + cf * cs, cf * st * ss - sf * cs,   //
      -st, sf * ct, cf * ct;
  return c;
}

TEST(DisEntityState, HeaderIdentityAndLayoutInNetworkOrder) {
  dis::EntityIdentity id;
  id.exercise = 3;
  id.site = 0x0102;
  id.application = 0x0304;
  id.entity = 0x0506;
  id.marking = "CHUTEDYN-LONG-NAME";
  const Pdu p = dis::encode_entity_state(id, at(51, -1.8, 500), 0, state_of(0, 0, 0));
  EXPECT_EQ(p[0], 7);  // DIS 7
  EXPECT_EQ(p[1], 3);  // exercise
  EXPECT_EQ(p[2], 1);  // entity state
  EXPECT_EQ(p[3], 1);  // entity information family
  EXPECT_EQ(be(p, 8, 2), 144u);
  EXPECT_EQ(be(p, 12, 2), 0x0102u);
  EXPECT_EQ(be(p, 14, 2), 0x0304u);
  EXPECT_EQ(be(p, 16, 2), 0x0506u);
  EXPECT_EQ(p[19], 0);   // no variable parameters
  EXPECT_EQ(p[20], 1);   // platform
  EXPECT_EQ(p[21], 2);   // air
  EXPECT_EQ(p[88], 3);   // dead reckoning DRM(RPW)
  EXPECT_EQ(p[128], 1);  // ASCII
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(&p[129]), 11), "CHUTEDYN-LO");
  EXPECT_EQ(be(p, 140, 4), 0u);
}

TEST(DisEntityState, HangingAtTheEquatorHeadingEastHasTheHandComputedAngles) {
  // At latitude 0, longitude 0 the tangent plane's north is ECEF +z, east
  // +y and down -x. Heading east (psi 90 deg), level: the body's x is
  // east (0, 1, 0), its y south (0, 0, -1), its z down (-1, 0, 0). Then
  // Rz(psi) Ry(theta) Rx(phi) with these columns gives psi = 90 deg
  // (atan2(c10 = 1, c00 = 0)), theta = 0 (asin(-c20 = 0)) and phi = -90 deg
  // (atan2(c21 = -1, c22 = 0)).
  const Pdu p = dis::encode_entity_state({}, at(0, 0, 0), 0, state_of(0, 0, 90));
  EXPECT_NEAR(be_f32(p, 72), kPi<double> / 2, 1e-6);
  EXPECT_NEAR(be_f32(p, 76), 0.0, 1e-6);
  EXPECT_NEAR(be_f32(p, 80), -kPi<double> / 2, 1e-6);
  // The release point itself: (a, 0, 0).
  EXPECT_DOUBLE_EQ(be_f64(p, 48), 6378137.0);
  EXPECT_DOUBLE_EQ(be_f64(p, 56), 0.0);
  EXPECT_DOUBLE_EQ(be_f64(p, 64), 0.0);
}

TEST(DisEntityState, AnglesRebuildTheBodyAxesAnywhere) {
  const double places[][3] = {{51.07, -1.8, 300}, {-33.9, 151.2, 1200}, {70, 179, 0}};
  const double attitudes[][3] = {{10, 0, 0}, {-25, 12, 200}, {40, -30, -135}, {0, 0, 359}};
  for (const auto& pl : places)
    for (const auto& a : attitudes) {
      const dis::DropOnEarth d = at(pl[0], pl[1], pl[2]);
      const StateVector<double> y = state_of(a[0], a[1], a[2]);
      const Pdu p = dis::encode_entity_state({}, d, 0, y);
      const Matrix3<double> expected =
          d.plane.ned_to_ecef_rotation() * body_to_earth(EulerTrig<double>::from_angles(
                                               y(state::theta), y(state::phi), y(state::psi)));
      const Matrix3<double> rebuilt = from_dis_angles(be_f32(p, 72), be_f32(p, 76), be_f32(p, 80));
      // float angles: 1e-7 rad each, a few 1e-7 in the matrix.
      EXPECT_LT((rebuilt - expected).cwiseAbs().maxCoeff(), 1e-6) << pl[0] << " " << a[2];
    }
}

TEST(DisEntityState, LocationAndVelocityAreThePlanesInEcef) {
  const dis::DropOnEarth d = at(51.07, -1.8, 1500);
  StateVector<double> y = state_of(0, 0, 0);
  y(state::x1) = 120;  // 120 m north, 40 m west, 900 m below the release
  y(state::y1) = -40;
  y(state::z1) = 900;
  y(state::w) = 6.93;  // hanging: body z is down
  y(state::q) = 0.25;
  const Pdu p = dis::encode_entity_state({}, d, 1800.0, y);
  const Vector3<double> x = d.plane.ned_to_ecef(Vector3<double>(120, -40, 900));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(be_f64(p, 48 + 8 * static_cast<std::size_t>(i)), x(i));  // f64: exactly
  earth::Geodetic<double> g;
  ASSERT_EQ(earth::ecef_to_geodetic(x, g), Status::ok);
  // 900 m lower, and the plane's rise at 126 m from its origin (s^2 / 2R: 1.2 mm).
  EXPECT_NEAR(g.height_m, 600.0, 0.01);
  // Descending at 6.93 m/s: the ECEF velocity is 6.93 m/s along the local down.
  const Vector3<double> down = d.plane.ned_to_ecef_rotation().col(2);
  const Vector3<double> v(be_f32(p, 36), be_f32(p, 40), be_f32(p, 44));
  EXPECT_LT((v - 6.93 * down).norm(), 1e-5);
  EXPECT_EQ(be_f32(p, 120), 0.25);  // q, body axes (exact in f32)
  // Half an hour: 2^30 units of 3600 / 2^31 s, shifted one bit, relative.
  EXPECT_EQ(be(p, 4, 4), 0x80000000u);
}

TEST(DisEntityState, MarkingsAreOneToElevenPrintableAsciiCharacters) {
  EXPECT_TRUE(dis::valid_marking("C"));
  EXPECT_TRUE(dis::valid_marking("DROP 7 ~!{}"));  // 11, space and punctuation
  EXPECT_FALSE(dis::valid_marking(""));
  EXPECT_FALSE(dis::valid_marking("TWELVE CHARS"));
  EXPECT_FALSE(dis::valid_marking("A\tB"));
  EXPECT_FALSE(dis::valid_marking("A\x7f"));
  EXPECT_FALSE(dis::valid_marking("caf\xc3\xa9"));
  EXPECT_FALSE(dis::valid_marking(std::string("A\0B", 3)));
}

}  // namespace
}  // namespace chutedyn
