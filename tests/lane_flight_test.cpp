// Drops flown in lanes for campaigns (analysis/lane_wind.hpp,
// analysis/lane_flight.hpp, examples/cli/lane_campaign.hpp): each lane's
// wind, state and diagnostics are the bits of its drop flown alone by the
// simulator a campaign would fly it with, and a campaign gives the same
// runs with lanes as without.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "chutedyn/analysis.hpp"
#include "dispersion.hpp"
#include "lane_campaign.hpp"
#include "run_case.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

constexpr int kLaneWidth = 8;
using Lane8 = Lanes<double, kLaneWidth>;

host::Case shear_case() {
  host::Case c;
  std::string error;
  EXPECT_TRUE(host::load_case(case_path("aeroconical-shear.json"), c, error)) << error;
  return c;
}

// The shear case's wind, with a steady wind and a half-sine gust added:
// every kind of source LaneWindMix flies. per_lane: lane l's profile speeds
// scaled and its gusts started later, so that nothing is shared.
// long_profile: 40 points (searched lane by lane) in place of the case's 5
// (walked in lanes).
void make_winds(const host::Case& c, bool per_lane, WindMix<double> (&winds)[kLaneWidth],
                bool long_profile = false) {
  for (int l = 0; l < kLaneWidth; ++l) {
    host::Case x = c;
    for (host::WindSourceSpec& w : x.wind.sources) {
      if (w.type != host::WindType::profile || !long_profile) continue;
      w.points.clear();
      for (int k = 0; k < 40; ++k)
        w.points.push_back({15.5 * k, 3.0 * std::sin(0.3 * k), 12.0 * std::cos(0.1 * k), 0.05 * k});
    }
    host::WindSourceSpec steady;
    steady.type = host::WindType::steady;
    steady.velocity = {0.5, -1.0, 0.25};
    host::WindSourceSpec half;
    half.type = host::WindType::half_sine_gust;
    half.amplitude = 2.0;
    half.duration = 3.0;
    half.start = 5.0;
    half.direction = {0.0, 1.0, 0.0};
    x.wind.sources.push_back(steady);
    x.wind.sources.push_back(half);
    if (per_lane) {
      for (host::WindSourceSpec& w : x.wind.sources) {
        for (auto& p : w.points)
          for (int i = 1; i < 4; ++i)
            p[static_cast<std::size_t>(i)] *= 1.0 + 0.03 * l;
        w.start += 0.25 * l;
      }
    }
    ASSERT_EQ(host::make_wind<double>(x, winds[l]), Status::ok);
  }
}

// Points and times per lane: through the profile (its points exactly,
// below and above it) and the gusts (before, rising, after).
void lane_points(int k, Lane8& t, Vector3<Lane8>& a, Vector3<Lane8>& b, bool same_time) {
  const double knots[] = {0, 50, 150, 320, 600};
  for (int l = 0; l < kLaneWidth; ++l) {
    const int m = k * kLaneWidth + l;
    const double altitude = m % 7 == 0    ? knots[m % 5]
                            : m % 17 == 0 ? 15.5 * (m % 40)  // the long profile's points
                            : m % 11 == 0 ? -20.0 - m
                            : m % 13 == 0 ? 700.0 + m
                                          : std::fmod(37.3 * m, 620.0) - 10.0;
    // Profile altitude h = origin (340 m) - z1.
    const double z = 340.0 - altitude;
    t.set(l, same_time ? 0.05 * k : 0.05 * k + 0.7 * l);
    a(0).set(l, 3.0 * m);
    a(1).set(l, -1.5 * m);
    a(2).set(l, z);
    b(0).set(l, 3.0 * m + 1.0);
    b(1).set(l, -1.5 * m);
    b(2).set(l, z + 4.5 * (m % 3 == 0 ? 1.0 : 0.9));
  }
}

void expect_the_winds_of_each_drop(bool per_lane, bool same_time, bool long_profile = false) {
  const host::Case c = shear_case();
  WindMix<double> winds[kLaneWidth];
  make_winds(c, per_lane, winds, long_profile);
  const WindMix<double>* views[kLaneWidth];
  for (int l = 0; l < kLaneWidth; ++l)
    views[l] = &winds[l];
  const auto lane_wind = std::make_unique<LaneWindMix<double, kLaneWidth>>();
  ASSERT_EQ(lane_wind->init(views), Status::ok);
  EXPECT_EQ(lane_wind->shares_uniform_sources(), !per_lane);
  int outside = 0;
  for (int k = 0; k < 800; ++k) {
    Lane8 t(0.0);
    Vector3<Lane8> a = Vector3<Lane8>::Zero(), b = Vector3<Lane8>::Zero();
    lane_points(k, t, a, b, same_time);
    Vector3<Lane8> wa, wb;
    std::uint32_t flags = 0, one_flags = 0;
    lane_wind->at_two(t, a, b, wa, wb, flags);
    const Vector3<Lane8> w1 = (*lane_wind)(t, a, one_flags);
    std::uint32_t expected = 0, expected_one = 0;
    for (int l = 0; l < kLaneWidth; ++l) {
      const Vector3<double> pa = lane_of(a, l), pb = lane_of(b, l);
      Vector3<double> ea, eb;
      std::uint32_t f = 0, f1 = 0;
      wind_at_two(winds[l], t[l], pa, pb, ea, eb, f);
      const Vector3<double> e1 = wind_at(winds[l], t[l], pa, f1);
      expected |= f;
      expected_one |= f1;
      outside += f != 0u ? 1 : 0;
      for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(same_bits(wa(i)[l], ea(i))) << "point " << k << " lane " << l << " " << i;
        ASSERT_TRUE(same_bits(wb(i)[l], eb(i))) << "point " << k << " lane " << l << " " << i;
        ASSERT_TRUE(same_bits(w1(i)[l], e1(i))) << "point " << k << " lane " << l << " " << i;
      }
    }
    EXPECT_EQ(flags, expected) << k;
    EXPECT_EQ(one_flags, expected_one) << k;
  }
  EXPECT_GT(outside, 50);  // the range-left flag was reached, and not everywhere
  EXPECT_LT(outside, 800 * kLaneWidth / 2);
}

TEST(LaneWind, EachLaneIsItsDropsWindWhenTheDropsShareTheirGusts) {
  expect_the_winds_of_each_drop(false, true);
}

TEST(LaneWind, EachLaneIsItsDropsWindWhenEveryDropHasItsOwn) {
  expect_the_winds_of_each_drop(true, true);
}

TEST(LaneWind, EachLaneIsItsDropsWindAtItsOwnTime) {
  expect_the_winds_of_each_drop(false, false);
}

TEST(LaneWind, EachLaneIsItsDropsWindInALongProfile) {
  expect_the_winds_of_each_drop(true, true, true);
  expect_the_winds_of_each_drop(false, true, true);
}

TEST(LaneWind, RefusesTurbulenceUnlikeDropsAndInvalidWindsByName) {
  const host::Case c = shear_case();
  WindMix<double> winds[kLaneWidth];
  make_winds(c, false, winds);
  const WindMix<double>* views[kLaneWidth];
  for (int l = 0; l < kLaneWidth; ++l)
    views[l] = &winds[l];
  const auto lane_wind = std::make_unique<LaneWindMix<double, kLaneWidth>>();
  EXPECT_EQ(lane_wind->validate(), Status::lanes_configuration_differs);  // not initialised
  // A profile with one point more in one lane.
  WindMix<double> longer = winds[3];
  WindProfile<double> p = longer.slot<1>()[0];
  ASSERT_EQ(p.add_point(900.0, Vector3<double>(3.0, 14.0, 0.0)), Status::ok);
  longer.slot<1>()[0] = p;
  views[3] = &longer;
  EXPECT_EQ(lane_wind->init(views), Status::lanes_configuration_differs);
  // A gust more in one lane.
  WindMix<double> gustier = winds[3];
  ASSERT_EQ(gustier.add_one_minus_cosine_gust(
                OneMinusCosineGust<double>::make(1.0, 1.0, 1.0, Vector3<double>(0.0, 0.0, 1.0))),
            Status::ok);
  views[3] = &gustier;
  EXPECT_EQ(lane_wind->init(views), Status::lanes_configuration_differs);
  // Turbulence (a state per step) is not flown in lanes.
  WindMix<double> turbulent = winds[3];
  ASSERT_EQ(turbulent.set_dryden(DrydenTurbulence<double>{}), Status::ok);
  views[3] = &turbulent;
  EXPECT_EQ(lane_wind->init(views), Status::lanes_configuration_differs);
  // A drop whose own wind is invalid: that wind's status.
  WindMix<double> invalid = winds[3];
  ASSERT_EQ(invalid.add_one_minus_cosine_gust(
                OneMinusCosineGust<double>::make(1.0, -1.0, 1.0, Vector3<double>(0.0, 0.0, 1.0))),
            Status::ok);
  views[3] = &invalid;
  EXPECT_EQ(lane_wind->init(views), Status::wind_parameter_invalid);
  views[3] = nullptr;
  EXPECT_EQ(lane_wind->init(views), Status::lanes_configuration_differs);
  views[3] = &winds[3];
  EXPECT_EQ(lane_wind->init(views), Status::ok);
  EXPECT_EQ(lane_wind->validate(), Status::ok);
}

// --- The flight -------------------------------------------------------------

using Alone = Simulator<double, WindMix<double>, AttitudeForm::euler, Abm4, PaperModel>;
using Flight = LaneFlight<double, kLaneWidth, LaneWindMix<double, kLaneWidth>>;

// Eight dispersed drops of the shear case: masses, lengths, drag, the
// table's columns and the release attitude per lane.
struct ShearDrops {
  host::LaneDrop drops[kLaneWidth];
  Parameters<double> params[kLaneWidth];
  const AeroTableData<double>* tables[kLaneWidth];
  InitialState<double> initial[kLaneWidth];
  const WindMix<double>* winds[kLaneWidth];

  ShearDrops() {
    const host::Case c = shear_case();
    for (int l = 0; l < kLaneWidth; ++l) {
      host::Case x = c;
      const double f = 1.0 + 0.015 * l;
      x.params.payload.mass_kg *= f;
      x.params.canopy.mass_kg *= 2.0 - f;
      x.params.payload.distance_m *= f;
      x.params.payload.drag_coefficient *= 2.0 - f;
      for (host::TableRow& r : x.table) {
        r.cl *= f;
        r.cm_apex *= 2.0 - f;
      }
      x.initial[state::theta] += 0.02 * l;
      EXPECT_EQ(host::make_lane_drop(x, drops[l]), Status::ok);
    }
    views();
  }
  void views() {
    for (int l = 0; l < kLaneWidth; ++l) {
      params[l] = drops[l].params;
      tables[l] = &drops[l].table;
      initial[l] = drops[l].initial;
      winds[l] = &drops[l].wind;
    }
  }
};

void expect_same_state(const StateVector<double>& a, const StateVector<double>& b,
                       const std::string& where) {
  for (int i = 0; i < kStateSize; ++i)
    ASSERT_TRUE(same_bits(a(i), b(i))) << where << " component " << i;
}

TEST(LaneFlight, EachLaneIsItsDropFlownAloneAtEveryStep) {
  ShearDrops d;
  const double h = 0.01;
  const auto alone = std::make_unique<Alone[]>(kLaneWidth);
  for (int l = 0; l < kLaneWidth; ++l)
    ASSERT_EQ(alone[static_cast<std::size_t>(l)].init(d.params[l], *d.tables[l], d.initial[l], h,
                                                      d.drops[l].wind),
              Status::ok);
  const auto wind = std::make_unique<LaneWindMix<double, kLaneWidth>>();
  ASSERT_EQ(wind->init(d.winds), Status::ok);
  EXPECT_TRUE(wind->shares_uniform_sources());
  const auto flight = std::make_unique<Flight>();
  ASSERT_EQ(flight->init(d.params, d.tables, d.initial, h, *wind), Status::ok);
  std::uint32_t seen = 0;
  for (int n = 0; n <= 4000; ++n) {  // 40 s: through the gust and to the ground
    for (int l = 0; l < kLaneWidth; ++l) {
      const std::string where = "step " + std::to_string(n) + " lane " + std::to_string(l);
      expect_same_state(flight->state(l), alone[static_cast<std::size_t>(l)].state(), where);
      const Diagnostics<double> a = flight->diagnostics(l),
                                b = alone[static_cast<std::size_t>(l)].diagnostics();
      ASSERT_TRUE(same_bits(a.alpha_c_rad, b.alpha_c_rad)) << where;
      ASSERT_TRUE(same_bits(a.airspeed_c_m_s(), b.airspeed_c_m_s())) << where;
      ASSERT_TRUE(same_bits(a.force_body_n.z(), b.force_body_n.z())) << where;
      ASSERT_TRUE(same_bits(a.moment_body_n_m.y(), b.moment_body_n_m.y())) << where;
    }
    if (n == 4000) break;
    std::uint32_t flags = 0;
    for (int l = 0; l < kLaneWidth; ++l) {
      const StepResult<double> r = alone[static_cast<std::size_t>(l)].step();
      ASSERT_TRUE(r.ok()) << n;
      flags |= r.flags;
    }
    const StepResult<double> r = flight->step();
    ASSERT_TRUE(r.ok()) << n;
    ASSERT_EQ(r.flags, flags) << n;
    seen |= r.flags;
  }
  EXPECT_EQ(flight->step_count(), 4000u);
  EXPECT_DOUBLE_EQ(flight->time_s(), alone[0].time_s());
  // The drops fell through the profile and drifted with it, apart.
  EXPECT_GT(flight->state(0)(state::z1), 250.0);
  EXPECT_GT(std::abs(flight->state(0)(state::y1)), 100.0);
  EXPECT_NE(flight->state(0)(state::x1), flight->state(kLaneWidth - 1)(state::x1));
  (void)seen;
}

TEST(LaneFlight, AStepThatFailsInOneLaneFailsAsThatDropAloneAndChangesNothing) {
  ShearDrops d;
  // Lane 5 released close to theta = 90 deg and pitching up: the Euler
  // singularity within a few steps.
  d.drops[5].initial.theta_rad = deg_to_rad(89.0);
  d.drops[5].initial.q_rad_s = 1.0;
  d.views();
  const double h = 0.01;
  Alone alone;
  ASSERT_EQ(alone.init(d.params[5], *d.tables[5], d.initial[5], h, d.drops[5].wind), Status::ok);
  const auto wind = std::make_unique<LaneWindMix<double, kLaneWidth>>();
  ASSERT_EQ(wind->init(d.winds), Status::ok);
  const auto flight = std::make_unique<Flight>();
  ASSERT_EQ(flight->init(d.params, d.tables, d.initial, h, *wind), Status::ok);
  int n = 0;
  StepResult<double> own{};
  for (; n < 1000; ++n) {
    own = alone.step();
    if (!own.ok()) break;
    ASSERT_TRUE(flight->step().ok()) << n;
  }
  ASSERT_LT(n, 1000);
  EXPECT_EQ(own.status, Status::euler_singularity);
  StateVector<double> before[kLaneWidth];
  for (int l = 0; l < kLaneWidth; ++l)
    before[l] = flight->state(l);
  const StepResult<double> r = flight->step();
  EXPECT_EQ(r.status, own.status);
  EXPECT_EQ(flight->step_count(), static_cast<std::uint64_t>(n));
  for (int l = 0; l < kLaneWidth; ++l)
    expect_same_state(flight->state(l), before[l],
                      "after the failed step, lane " + std::to_string(l));
}

TEST(LaneFlight, RefusesWhatTheSimulatorRefusesWithItsStatus) {
  ShearDrops d;
  const auto wind = std::make_unique<LaneWindMix<double, kLaneWidth>>();
  ASSERT_EQ(wind->init(d.winds), Status::ok);
  const auto flight = std::make_unique<Flight>();
  // Each refusal: the status the drop alone gets from the simulator.
  d.initial[2].w_m_s = std::nan("");
  EXPECT_EQ(flight->init(d.params, d.tables, d.initial, 0.01, *wind),
            Status::initial_state_not_finite);
  EXPECT_FALSE(flight->initialised());
  EXPECT_FALSE(flight->step().ok());
  d.views();
  EXPECT_EQ(
      flight->init(d.params, d.tables, d.initial, -0.01, *wind),
      Alone().init(d.params[0], *d.tables[0], InitialState<double>{}, -0.01, d.drops[0].wind));
  d.params[6].payload.mass_kg = -1.0;
  Model<double, PaperModel> m;
  const Status own = m.init(d.params[6], *d.tables[6]);
  ASSERT_NE(own, Status::ok);
  EXPECT_EQ(flight->init(d.params, d.tables, d.initial, 0.01, *wind), own);
  d.views();
  d.params[6].environment.atmosphere = AtmosphereModel::us1976;  // shared by every lane
  EXPECT_EQ(flight->init(d.params, d.tables, d.initial, 0.01, *wind),
            Status::lanes_configuration_differs);
  d.views();
  const LaneWindMix<double, kLaneWidth> uninitialised;
  EXPECT_EQ(flight->init(d.params, d.tables, d.initial, 0.01, uninitialised),
            Status::lanes_configuration_differs);
  EXPECT_EQ(flight->init(d.params, d.tables, d.initial, 0.01, *wind), Status::ok);
}

// --- Campaigns --------------------------------------------------------------

// The same campaign of the case with each flyer this CPU runs ("auto" and
// every name) and without lanes: every run's inputs and results, bit for
// bit, and the same CSV.
void expect_the_same_campaign(const std::string& file, int runs, double duration_s) {
  host::Case c;
  std::string error;
  ASSERT_TRUE(host::load_case(case_path(file), c, error)) << error;
  ASSERT_TRUE(host::lanes_can_fly(c)) << file;
  host::MonteCarloOptions o;
  o.runs = runs;
  o.duration_s = duration_s;
  o.threads = 2;
  o.lanes = "off";
  host::MonteCarloResult without;
  ASSERT_TRUE(host::monte_carlo(c, o, without, error)) << error;
  EXPECT_EQ(without.runs_in_lanes, 0);
  EXPECT_TRUE(without.runs[0].metrics.landed) << file;
  std::vector<std::string> flyers = {"auto"};
  for (const host::LaneVariant& v : host::lane_variants())
    flyers.push_back(v.name);
  for (const std::string& flyer : flyers) {
    o.lanes = flyer;
    host::MonteCarloResult with;
    ASSERT_TRUE(host::monte_carlo(c, o, with, error)) << error;
    ASSERT_EQ(with.runs.size(), without.runs.size());
    for (std::size_t i = 0; i < with.runs.size(); ++i) {
      const host::MonteCarloRun& a = with.runs[i];
      const host::MonteCarloRun& b = without.runs[i];
      ASSERT_TRUE(a.ok && b.ok) << file << " run " << i << ": " << a.error << b.error;
      ASSERT_EQ(a.inputs, b.inputs) << i;
      const double ma[] = {a.metrics.descent_rate_m_s, a.metrics.amplitude_deg, a.metrics.period_s,
                           a.metrics.landing_x_m,      a.metrics.landing_y_m,   a.metrics.drift_m};
      const double mb[] = {b.metrics.descent_rate_m_s, b.metrics.amplitude_deg, b.metrics.period_s,
                           b.metrics.landing_x_m,      b.metrics.landing_y_m,   b.metrics.drift_m};
      for (int k = 0; k < 6; ++k)
        EXPECT_TRUE(same_bits(ma[k], mb[k])) << file << " " << flyer << " run " << i << " " << k;
      EXPECT_EQ(a.metrics.landed, b.metrics.landed) << i;
    }
    EXPECT_EQ(host::format_monte_carlo_csv(with), host::format_monte_carlo_csv(without)) << flyer;
    const host::LaneVariant v = flyer == "auto" ? host::lane_variant() : host::lane_variant(flyer);
    EXPECT_EQ(with.runs_in_lanes, v.width > 0 ? o.runs : 0) << flyer;
    if (v.width > 0) {
      EXPECT_STREQ(with.lanes, v.name);
    }
  }
  if (host::lane_variant().width == 0) GTEST_SKIP() << "this CPU has no lanes this build flies";
}

TEST(LaneCampaign, TheCampaignGivesTheSameRunsWithLanesAsWithout) {
  // Two flights of 8 and one of 5 (three lanes padded); a shared profile.
  expect_the_same_campaign("aeroconical-shear.json", 21, 60);
}

TEST(LaneCampaign, ASoundingsDispersedSpeedsAndDirectionsFlyInLanes) {
  // Each drop's own profile (the sounding's dispersions), in lanes.
  expect_the_same_campaign("aeroconical-sounding.json", 16, 0);
}

TEST(LaneCampaign, CasesBeyondThePapersModelOrWithTurbulenceFlyAlone) {
  host::Case c = shear_case();
  EXPECT_TRUE(host::lanes_can_fly(c));
  host::Case turbulent = c;
  host::WindSourceSpec dryden;
  dryden.type = host::WindType::dryden;
  turbulent.wind.sources.push_back(dryden);
  EXPECT_FALSE(host::lanes_can_fly(turbulent));
  host::Case quaternion = c;
  quaternion.attitude = "quaternion";
  EXPECT_FALSE(host::lanes_can_fly(quaternion));
  host::Case damped = c;
  damped.params.canopy.pitch_damping = 0.1;
  EXPECT_FALSE(host::lanes_can_fly(damped));
}

// Each flyer this CPU runs: its checks of the caller's layout and step
// count, a drop's row against the drop alone, a failed drop's status.
void expect_the_flyer_checks_and_flies(const host::LaneVariant& v) {
  ShearDrops d;
  std::vector<const host::LaneDrop*> views;
  for (int l = 0; l < v.width; ++l)
    views.push_back(&d.drops[l % kLaneWidth]);
  std::vector<host::LaneRow> rows(static_cast<std::size_t>(v.width) * 11);
  EXPECT_EQ(v.fly(views.data(), 0.01, 100, 10, rows.data(), sizeof(host::LaneDrop) + 8,
                  sizeof(host::LaneRow)),
            Status::lanes_configuration_differs);
  EXPECT_EQ(
      v.fly(views.data(), 0.01, 100, 0, rows.data(), sizeof(host::LaneDrop), sizeof(host::LaneRow)),
      Status::lanes_configuration_differs);
  ASSERT_EQ(v.fly(views.data(), 0.01, 100, 10, rows.data(), sizeof(host::LaneDrop),
                  sizeof(host::LaneRow)),
            Status::ok);
  // Row 10 of lane 1 is its drop's state after 100 steps alone.
  Alone alone;
  ASSERT_EQ(alone.init(d.params[1], *d.tables[1], d.initial[1], 0.01, d.drops[1].wind), Status::ok);
  for (int n = 0; n < 100; ++n)
    ASSERT_TRUE(alone.step().ok());
  expect_same_state(rows[1 * 11 + 10].y, alone.state(), std::string(v.name) + " lane 1, row 10");
  host::LaneDrop singular = d.drops[3];
  singular.initial.theta_rad = deg_to_rad(89.0);
  singular.initial.q_rad_s = 1.0;
  views[3] = &singular;
  EXPECT_EQ(v.fly(views.data(), 0.01, 100, 10, rows.data(), sizeof(host::LaneDrop),
                  sizeof(host::LaneRow)),
            Status::euler_singularity);
}

TEST(LaneCampaign, EachFlyerRefusesDropsOfAnotherLayoutAndReportsAFailedDrop) {
  const std::vector<host::LaneVariant> variants = host::lane_variants();
  if (variants.empty()) GTEST_SKIP() << "this CPU has no lanes this build flies";
  for (const host::LaneVariant& v : variants)
    expect_the_flyer_checks_and_flies(v);
}

TEST(LaneCampaign, AFlyerThisCpuOrBuildLacksIsRefusedByName) {
  const host::Case c = shear_case();
  host::MonteCarloOptions o;
  o.runs = 2;
  host::MonteCarloResult r;
  std::string error;
  o.lanes = "sse9";
  EXPECT_FALSE(host::monte_carlo(c, o, r, error));
  EXPECT_NE(error.find("--lanes: 'sse9'"), std::string::npos) << error;
  EXPECT_EQ(host::lane_variant("sse9").width, 0);
  EXPECT_EQ(host::lane_variant("none").width, 0);
}

}  // namespace
}  // namespace chutedyn::test
