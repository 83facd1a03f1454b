// Plane symmetry (CanopyParameters::plane_symmetry): the y axis's own
// inertia and apparent mass. Limiting cases: with the y values equal to the
// x values it is the axisymmetric canopy bit for bit; a motion in the x-z
// plane reads only the pitch-plane values (M1 along x, I2 about y) and a
// motion in the y-z plane only the roll-plane ones (M2, I1), so each flies
// exactly as an axisymmetric canopy built from that plane's values; the
// linear modes at the vertical split into a pitch and a roll swing, each
// the axisymmetric canopy's of its plane.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "chutedyn/analysis/stability.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename T>
class PlaneSymmetryTest : public ::testing::Test {};
TYPED_TEST_SUITE(PlaneSymmetryTest, Scalars, );

// The aeroconical canopy with Lamb's coefficients made explicit, and a
// plane-symmetric variant: y inertia 400 against 12 kg m^2 (large, so that
// it shows beside the payload's m l^2 = 2025), k2 0.45 against k1 0.31,
// k2' 1.0 against k1' 0.34.
template <typename S>
struct Canopies {
  ReferenceCase<S> ref = load_reference<S>("aeroconical-still-air.json");
  Parameters<S> axi, plane, as_pitch_plane, as_roll_plane;
  Canopies() {
    axi = ref.params;
    axi.canopy.override_apparent_mass = true;
    axi.canopy.apparent_mass = lamb_coefficients(axi.canopy.ellipsoid_axis_ratio);
    plane = axi;
    plane.canopy.plane_symmetry = {true, S(400), S(0.45), S(1.0)};
    // Axisymmetric canopies with the x-z plane's values (x translation,
    // rotation about y) and with the y-z plane's (y translation, about x).
    as_pitch_plane = axi;
    as_pitch_plane.canopy.inertia_equatorial_kg_m2 = S(400);
    as_pitch_plane.canopy.apparent_mass.k1p = S(1.0);
    as_roll_plane = axi;
    as_roll_plane.canopy.apparent_mass.k1 = S(0.45);
  }
};

template <typename S>
StateVector<S> fly(const Parameters<S>& p, const AeroTableData<S>& table, const InitialState<S>& x0,
                   int steps) {
  AnySimulator<S> sim;
  EXPECT_EQ(sim.init(p, table, x0, S(0.01)), Status::ok);
  for (int i = 0; i < steps; ++i)
    EXPECT_TRUE(sim.step().ok());
  return sim.state();
}

TYPED_TEST(PlaneSymmetryTest, EqualAxesAreTheAxisymmetricCanopyBitForBit) {
  using S = TypeParam;
  Canopies<S> c;
  Parameters<S> same = c.axi;
  same.canopy.plane_symmetry = {true, c.axi.canopy.inertia_equatorial_kg_m2,
                                c.axi.canopy.apparent_mass.k1, c.axi.canopy.apparent_mass.k1p};
  InitialState<S> x0 = c.ref.initial;
  x0.phi_rad = deg_to_rad(S(15));  // a 3-D motion
  x0.r_rad_s = S(0.2);
  const StateVector<S> a = fly(c.axi, c.ref.table, x0, 2000);
  const StateVector<S> b = fly(same, c.ref.table, x0, 2000);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(a(i), b(i)) << i;
  MassProperties<S> m;
  ASSERT_EQ(m.compute(same), Status::ok);
  EXPECT_EQ(m.M1, m.M2);
  EXPECT_EQ(m.I1, m.I2);
}

TYPED_TEST(PlaneSymmetryTest, EachPlaneFliesAsTheAxisymmetricCanopyOfItsValues) {
  using S = TypeParam;
  Canopies<S> c;
  MassProperties<S> m;
  ASSERT_EQ(m.compute(c.plane), Status::ok);
  EXPECT_NE(m.M1, m.M2);
  EXPECT_GT(m.I2, m.I1);
  // Pitch: theta, u, w, q only.
  InitialState<S> pitch = c.ref.initial;
  const StateVector<S> a = fly(c.plane, c.ref.table, pitch, 2000);
  const StateVector<S> b = fly(c.as_pitch_plane, c.ref.table, pitch, 2000);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(a(i), b(i)) << "pitch " << i;
  EXPECT_EQ(d(a(state::phi)), 0.0);
  // Roll: phi, v, w, p only.
  InitialState<S> roll = c.ref.initial;
  roll.theta_rad = 0;
  roll.phi_rad = deg_to_rad(S(30));
  const StateVector<S> e = fly(c.plane, c.ref.table, roll, 2000);
  const StateVector<S> f = fly(c.as_roll_plane, c.ref.table, roll, 2000);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(e(i), f(i)) << "roll " << i;
  // And the two planes really differ: the roll swing is not the pitch one.
  EXPECT_GT(std::abs(d(a(state::theta)) - d(e(state::phi))), 1e-3);
}

// The linear modes at the vertical trim: the axisymmetric canopy's pitch
// and roll swings are one pair twice; here they split into two, each the
// swing of the axisymmetric canopy built from its plane's values (at the
// vertical the two planes decouple exactly).
TEST(PlaneSymmetry, ModesSplitIntoAPitchAndARollSwing) {
  Canopies<double> c;
  const auto swings = [&](const Parameters<double>& p) {
    StabilityModel<double> model;
    EXPECT_EQ(model.init(p, c.ref.table), Status::ok);
    Trim<double> trim;
    EXPECT_EQ(find_trim(model, 0.0, trim), Status::ok);
    StateMatrix<double> jac;
    EXPECT_EQ(linearise(model, trim.state, jac), Status::ok);
    ModeSet<double> set;
    EXPECT_EQ(modes_of(jac, trim.descent_rate_m_s, p.payload.distance_m, set), Status::ok);
    std::vector<Mode<double>> out;
    for (int i = 0; i < set.count; ++i)
      if (set.modes[i].oscillatory()) out.push_back(set.modes[i]);
    return out;
  };
  const auto pitch_ref = swings(c.as_pitch_plane), roll_ref = swings(c.as_roll_plane);
  ASSERT_EQ(pitch_ref.size(), 2u);  // the axisymmetric pair: pitch and roll alike
  ASSERT_EQ(roll_ref.size(), 2u);
  EXPECT_NEAR(pitch_ref[0].imag_rad_s, pitch_ref[1].imag_rad_s, 1e-7);
  const auto plane = swings(c.plane);
  ASSERT_EQ(plane.size(), 2u);
  const auto contains = [&](const Mode<double>& m) {
    for (const Mode<double>& x : plane)
      if (std::abs(x.real_per_s - m.real_per_s) < 1e-7 &&
          std::abs(x.imag_rad_s - m.imag_rad_s) < 1e-7)
        return true;
    return false;
  };
  EXPECT_TRUE(contains(pitch_ref[0]));
  EXPECT_TRUE(contains(roll_ref[0]));
  // The larger inertia about y makes the pitch swing the slower one.
  EXPECT_GT(pitch_ref[0].period_s(), roll_ref[0].period_s() * 1.05);
  EXPECT_GT(std::abs(plane[0].period_s() / plane[1].period_s() - 1), 0.05);
}

TEST(PlaneSymmetry, InvalidValuesAreNamed) {
  Canopies<double> c;
  Parameters<double> p = c.plane;
  p.canopy.plane_symmetry.inertia_y_kg_m2 = -1;
  EXPECT_EQ(p.validate(), Status::plane_symmetry_invalid);
  p = c.plane;
  p.canopy.plane_symmetry.k2 = std::nan("");
  EXPECT_EQ(p.validate(), Status::plane_symmetry_invalid);
  p = c.plane;
  p.canopy.plane_symmetry.k2p = -0.1;
  EXPECT_EQ(p.validate(), Status::plane_symmetry_invalid);
  // Off, the fields are still checked: every input is checked, used or not.
  p.canopy.plane_symmetry.enabled = false;
  EXPECT_EQ(p.validate(), Status::plane_symmetry_invalid);
  EXPECT_NE(std::string(status_name(Status::plane_symmetry_invalid)).find("plane_symmetry"),
            std::string::npos);
}

}  // namespace
}  // namespace chutedyn::test
