// Steady glides with control channels held (analysis/stability.hpp's
// find_glide, `chutedyn modes --controls`): the glide against the
// simulated flight it predicts, against the planar trims without
// controls, and the authority table.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_support.hpp"
#include "modes.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

host::Case steerable_case() {
  host::Case c;
  std::string error;
  EXPECT_TRUE(host::load_case(case_path("aeroconical-steerable.json"), c, error)) << error;
  return c;
}

// Two independent paths to one number: Newton's glide at slip_x = 1, and
// the simulator flown there until its swing has died out.
TEST(ControlModesTest, TheGlideIsWhereTheControlledFlightSettles) {
  const host::Case c = steerable_case();
  std::vector<host::TrimModes> glides;
  std::string error;
  ASSERT_TRUE(host::find_glides(c, {1.0, 0.0, 0.0}, glides, error)) << error;
  ASSERT_EQ(glides.size(), 1u);  // the stable canopy has one
  const Trim<double>& g = glides[0].trim;
  EXPECT_NEAR(g.track_rad, 0.0, 1e-9);
  EXPECT_GT(g.horizontal_speed_m_s, 1.0);

  const auto& ref = lasting_reference<double>("aeroconical-steerable.json");
  Simulator<double, StillAir<double>, AttitudeForm::euler, Abm4, Steerable<PaperModel, 4>> sim;
  typename decltype(sim)::ControlSetupType setup;
  const auto all = host::make_controls<double>(c);
  setup.count = all.count;
  for (int i = 0; i < all.count; ++i)
    setup.channel[i] = all.channel[i];
  InitialState<double> x0 = ref.initial;
  ASSERT_EQ(sim.init(ref.params, ref.table, x0, 0.01, setup), Status::ok);
  ASSERT_EQ(sim.command(0, 1.0), Status::ok);
  // The slowest mode halves in 8.1 s: after 150 s its part is 2^-18.
  for (int n = 0; n < 15000; ++n)
    ASSERT_TRUE(sim.step().ok());
  const StateVector<double> a = sim.state();
  for (int n = 0; n < 100; ++n)
    ASSERT_TRUE(sim.step().ok());
  const StateVector<double>& b = sim.state();
  EXPECT_NEAR(b(state::x1) - a(state::x1), g.horizontal_speed_m_s, 1e-4);
  EXPECT_NEAR(b(state::z1) - a(state::z1), g.descent_rate_m_s, 1e-4);
  EXPECT_NEAR(b(state::theta), g.state(state::theta), 1e-5);
  EXPECT_NEAR(b(state::u), g.state(state::u), 1e-5);
  EXPECT_NEAR(b(state::w), g.state(state::w), 1e-5);
}

// Without controls the glide's five unknowns find the planar trims.
TEST(ControlModesTest, WithoutControlsTheGlidesAreThePlanarTrims) {
  host::Case c;
  std::string error;
  ASSERT_TRUE(host::load_case(case_path("flat-circular-still-air.json"), c, error)) << error;
  std::vector<host::TrimModes> trims, glides;
  ASSERT_TRUE(host::find_trims(c, trims, error)) << error;
  ASSERT_TRUE(host::find_glides(c, {}, glides, error)) << error;
  ASSERT_GE(trims.size(), 2u);  // vertical (unstable) and gliding at the trim angle
  for (const host::TrimModes& t : trims) {
    bool matched = false;
    for (const host::TrimModes& g : glides)
      matched =
          matched ||
          (std::abs(g.trim.descent_rate_m_s - t.trim.descent_rate_m_s) < 1e-9 &&
           std::abs(g.trim.horizontal_speed_m_s - std::abs(t.trim.horizontal_speed_m_s)) < 1e-9 &&
           std::abs(g.trim.alpha_c_rad - t.trim.alpha_c_rad) < 1e-9);
    EXPECT_TRUE(matched) << "trim at " << t.trim.alpha_c_rad << " rad";
  }
  // The axisymmetric canopy glides in any direction: at the trim angle
  // every glide has the same speed and descent rate.
  for (const host::TrimModes& g : glides) {
    if (g.trim.alpha_c_rad > 0.1) {
      EXPECT_NEAR(g.trim.horizontal_speed_m_s, std::abs(trims.back().trim.horizontal_speed_m_s),
                  1e-9);
    }
  }
}

TEST(ControlModesTest, TheAuthorityTableShowsWhatEachChannelDoes) {
  const host::Case c = steerable_case();
  std::vector<host::Authority> table;
  std::string error;
  ASSERT_TRUE(host::control_authority(c, table, error)) << error;
  ASSERT_EQ(table.size(), 6u);  // three channels, +1 and -1
  const double deg = kPi<double> / 180;
  for (const host::Authority& a : table) {
    ASSERT_TRUE(a.found) << a.channel << " " << a.position;
    if (a.channel == "turn") {
      // A yaw moment: no horizontal speed, and the canopy spins up.
      EXPECT_NEAR(a.glide.horizontal_speed_m_s, 0.0, 1e-9);
      EXPECT_GT(a.glide.yaw_acceleration_rad_s2 * a.position, 0.1);
      continue;
    }
    EXPECT_GT(a.glide.horizontal_speed_m_s, 2.0) << a.channel;
    EXPECT_NEAR(a.glide.yaw_acceleration_rad_s2, 0.0, 1e-9) << a.channel;
    const double track =
        a.channel == "slip_x" ? (a.position > 0 ? 0.0 : 180.0) : (a.position > 0 ? 90.0 : -90.0);
    EXPECT_NEAR(std::remainder(a.glide.track_rad / deg - track, 360.0), 0.0, 1e-6)
        << a.channel << " " << a.position;
  }
  // Through the CLI, with --controls checked.
  const std::string dir = scratch_dir("cli-modes-controls");
  const std::string path = "'" + case_path("aeroconical-steerable.json") + "'";
  const CliResult r = run_cli("modes " + path + " --controls 0,-1,0", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("track -90.00 deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# control authority"), std::string::npos) << r.out;
  EXPECT_EQ(run_cli("modes " + path + " --controls 0,1", dir).exit_code, 2);
  EXPECT_EQ(run_cli("modes " + path + " --controls 0,1.5,0", dir).exit_code, 2);
  EXPECT_EQ(run_cli("modes " + path + " --controls 0,x,0", dir).exit_code, 2);
}

}  // namespace
}  // namespace chutedyn::test
