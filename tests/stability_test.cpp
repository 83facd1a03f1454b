// Linear stability (stability.hpp) against physics: the vertical trim's
// descent rate against weight = drag, the glide trim's path angle against
// lift / drag from the table, the axisymmetric canopy's paired modes, and
// the stable canopy's predicted period and damping against the decay the
// simulator flies from a small disturbance.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "chutedyn/analysis/stability.hpp"
#include "cli_support.hpp"
#include "modes.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename S>
struct Analysed {
  StabilityModel<S> model;
  Trim<S> trim;
  ModeSet<S> modes;
  Status status = Status::not_initialised;
};

template <typename S>
Analysed<S> analyse(const std::string& file, double guess_deg) {
  const auto& ref = lasting_reference<S>(file);  // the model outlives this function
  Analysed<S> a;
  a.status = a.model.init(ref.params, ref.table);
  if (a.status != Status::ok) return a;
  a.status = find_trim(a.model, deg_to_rad(S(guess_deg)), a.trim);
  if (a.status != Status::ok) return a;
  StateMatrix<S> jac;
  a.status = linearise(a.model, a.trim.state, jac);
  if (a.status != Status::ok) return a;
  a.status =
      modes_of(jac, a.trim.state.template head<3>().norm(), ref.params.payload.distance_m, a.modes);
  return a;
}

// The least damped oscillatory mode.
template <typename S>
const Mode<S>* first_oscillation(const ModeSet<S>& set) {
  for (int i = 0; i < set.count; ++i)
    if (set.modes[i].oscillatory()) return &set.modes[i];
  return nullptr;
}

// Vertical descent: weight = drag of canopy (CT at zero incidence) and
// payload, so w = sqrt(2 m g / (rho (CT0 S0 + CDp Sp))).
template <typename T>
class StabilityTest : public ::testing::Test {};
TYPED_TEST_SUITE(StabilityTest, Scalars, );

TYPED_TEST(StabilityTest, VerticalTrimIsWhereWeightEqualsDrag) {
  using S = TypeParam;
  const auto a = analyse<S>("aeroconical-still-air.json", 0.0);
  ASSERT_EQ(a.status, Status::ok);
  const auto& p = a.model.parameters();
  const double s0 = M_PI * d(p.canopy.nominal_diameter_m) * d(p.canopy.nominal_diameter_m) / 4;
  const double mass = d(p.canopy.mass_kg) + d(p.payload.mass_kg);
  const double drag = d(p.environment.air_density_kg_m3) *
                      (d(a.model.aero().ct(0)) * s0 +
                       d(p.payload.drag_coefficient) * d(p.payload.reference_area_m2));
  const double expected = std::sqrt(2 * mass * d(p.environment.gravity_m_s2) / drag);
  const double tol = is_float<S> ? 2e-6 : 1e-12;  // a few ulps of the scalar
  EXPECT_NEAR(d(a.trim.descent_rate_m_s) / expected, 1.0, tol);
  EXPECT_NEAR(d(a.trim.state(state::theta)), 0.0, 1e-6);
  EXPECT_NEAR(d(a.trim.horizontal_speed_m_s), 0.0, 1e-5);
}

// The stable canopy from a 10 deg guess comes back to the vertical: no other
// trim exists for a moment curve that restores at every incidence.
TYPED_TEST(StabilityTest, StableCanopyTrimsVerticallyFromAnyGuess) {
  using S = TypeParam;
  for (double guess : {-40.0, -10.0, 10.0, 40.0}) {
    const auto a = analyse<S>("aeroconical-still-air.json", guess);
    ASSERT_EQ(a.status, Status::ok) << guess;
    EXPECT_NEAR(d(a.trim.alpha_c_rad), 0.0, 1e-4) << guess;
  }
}

// Axisymmetry: at the vertical trim the pitch and roll motions are the same,
// so every mode but the heave subsidence comes twice; all decay.
TYPED_TEST(StabilityTest, AxisymmetricCanopyHasPairedModesAtTheVertical) {
  using S = TypeParam;
  const auto a = analyse<S>("aeroconical-still-air.json", 0.0);
  ASSERT_EQ(a.status, Status::ok);
  ASSERT_EQ(a.modes.count, 5);
  EXPECT_EQ(a.modes.neutral, 1);  // the yaw rate: nothing acts on it
  const double tol = is_float<S> ? 1e-4 : 1e-9;
  for (int pair = 0; pair < 2; ++pair) {
    const Mode<S>& m0 = a.modes.modes[2 * pair];
    const Mode<S>& m1 = a.modes.modes[2 * pair + 1];
    EXPECT_NEAR(d(m0.real_per_s), d(m1.real_per_s), tol);
    EXPECT_NEAR(d(m0.imag_rad_s), d(m1.imag_rad_s), tol);
  }
  for (int i = 0; i < a.modes.count; ++i)
    EXPECT_TRUE(a.modes.modes[i].stable()) << i;
  EXPECT_EQ(a.modes.modes[4].dominant_state, state::w);  // heave: the last, fastest decay
  EXPECT_FALSE(a.modes.modes[4].oscillatory());
}

// The prediction against the simulator: 2 deg of pitch from the trim, flown
// with the ABM4 scheme at 1 ms for 30 s; the period from the upward zero
// crossings of theta, the decay rate from a least-squares line through the
// logarithms of the peaks. The step's own error is far below 1e-3 of either,
// and at 2 deg the nonlinearity of the table is a few parts in 1e3
// (measured: 0.3 % on the period, 1.2 % on the rate); the issue asks 10 %.
TYPED_TEST(StabilityTest, StableCanopyDecaysWithThePredictedPeriodAndDamping) {
  using S = TypeParam;
  const auto a = analyse<S>("aeroconical-still-air.json", 0.0);
  ASSERT_EQ(a.status, Status::ok);
  const Mode<S>* pitch = first_oscillation(a.modes);
  ASSERT_NE(pitch, nullptr);
  const auto ref = load_reference<S>("aeroconical-still-air.json");
  InitialState<S> x0;
  x0.u_m_s = a.trim.state(state::u);
  x0.w_m_s = a.trim.state(state::w);
  x0.theta_rad = deg_to_rad(S(2));
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, x0, S(0.001)), Status::ok);
  std::vector<double> t, th;
  for (int i = 0; i < 30000; ++i) {
    ASSERT_TRUE(sim.step().ok());
    t.push_back(d(sim.time_s()));
    th.push_back(d(sim.state()(state::theta)));
  }
  std::vector<double> up, peak_t, peak_log;
  for (size_t i = 1; i + 1 < th.size(); ++i) {
    if (th[i - 1] < 0 && th[i] >= 0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * -th[i - 1] / (th[i] - th[i - 1]));
    if (th[i] > th[i - 1] && th[i] >= th[i + 1] && th[i] > 0 && t[i] > 2) {
      peak_t.push_back(t[i]);
      peak_log.push_back(std::log(th[i]));
    }
  }
  ASSERT_GE(up.size(), 4u);
  ASSERT_GE(peak_t.size(), 4u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  double mt = 0, ml = 0;
  for (size_t i = 0; i < peak_t.size(); ++i) {
    mt += peak_t[i];
    ml += peak_log[i];
  }
  mt /= static_cast<double>(peak_t.size());
  ml /= static_cast<double>(peak_t.size());
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < peak_t.size(); ++i) {
    sxy += (peak_t[i] - mt) * (peak_log[i] - ml);
    sxx += (peak_t[i] - mt) * (peak_t[i] - mt);
  }
  const double rate = sxy / sxx;
  EXPECT_NEAR(period / d(pitch->period_s()), 1.0, 0.10);
  EXPECT_NEAR(rate / d(pitch->real_per_s), 1.0, 0.10);
  // Tighter than the 10 %, as measured (a regression guard).
  EXPECT_NEAR(period / d(pitch->period_s()), 1.0, 0.01);
  EXPECT_NEAR(rate / d(pitch->real_per_s), 1.0, 0.03);
}

// The flat circular canopy: its moment curve pushes it away from the
// vertical (an unstable real root), and it trims gliding at the incidence
// where its moment vanishes, with the path angle that makes lift over drag
// balance (tan(gamma) = L / D, canopy and payload drag together).
TEST(StabilityAnalysis, FlatCircularCanopyDivergesFromTheVerticalAndGlidesAtItsTrim) {
  using S = double;
  const auto vertical = analyse<S>("flat-circular-still-air.json", 0.0);
  ASSERT_EQ(vertical.status, Status::ok);
  ASSERT_GE(vertical.modes.count, 1);
  EXPECT_GT(vertical.modes.modes[0].real_per_s, 0.0);
  EXPECT_FALSE(vertical.modes.modes[0].oscillatory());

  const auto glide = analyse<S>("flat-circular-still-air.json", 30.0);
  ASSERT_EQ(glide.status, Status::ok);
  const double alpha = glide.trim.alpha_c_rad;
  EXPECT_GT(alpha, deg_to_rad(15.0));
  EXPECT_LT(alpha, deg_to_rad(35.0));
  const AeroSample<S> c = glide.model.aero().lookup(alpha);
  // The canopy's moment about C is what balances the payload's drag and the
  // weight's lever arm there: small against the canopy's own scale.
  EXPECT_NEAR(c.cm, 0.0, 1e-3);  // measured 3.6e-4
  const auto& p = glide.model.parameters();
  const double s0 = M_PI * p.canopy.nominal_diameter_m * p.canopy.nominal_diameter_m / 4;
  const double lift = s0 * (c.cn * std::cos(alpha) - c.ct * std::sin(alpha));
  const double drag = s0 * (c.ct * std::cos(alpha) + c.cn * std::sin(alpha)) +
                      p.payload.drag_coefficient * p.payload.reference_area_m2;
  EXPECT_NEAR(std::tan(std::abs(glide.trim.glide_angle_rad)), std::abs(lift / drag), 1e-9);
  // Along the flight path: weight = total drag at the trim's speed.
  const double speed = glide.trim.state.head<3>().norm();
  const double mass = p.canopy.mass_kg + p.payload.mass_kg;
  EXPECT_NEAR(0.5 * p.environment.air_density_kg_m3 * speed * speed * std::hypot(lift, drag),
              mass * p.environment.gravity_m_s2, 1e-9 * mass * p.environment.gravity_m_s2);
  // No equilibrium holds it: the glide trim's pitch oscillation grows too.
  const Mode<S>* swing = first_oscillation(glide.modes);
  ASSERT_NE(swing, nullptr);
  EXPECT_GT(swing->real_per_s, 0.0);
  // The simulated limit cycle (the reference case, +-30 deg) swings between
  // the vertical's oscillation and the glide trim's: its period lies between.
  const Mode<S>* vertical_swing = first_oscillation(vertical.modes);
  ASSERT_NE(vertical_swing, nullptr);
  const auto ref = load_reference<S>("flat-circular-still-air.json");
  Simulator<S> sim;
  ASSERT_EQ(sim.init(ref.params, ref.table, ref.initial, 0.01), Status::ok);
  std::vector<double> up;
  double last = ref.initial.theta_rad;
  for (int i = 0; i < 4000; ++i) {
    ASSERT_TRUE(sim.step().ok());
    const double th = sim.state()(state::theta);
    if (sim.time_s() > 20 && last < 0 && th >= 0) up.push_back(sim.time_s());
    last = th;
  }
  ASSERT_GE(up.size(), 3u);
  const double cycle = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_GT(cycle, vertical_swing->period_s());
  EXPECT_LT(cycle, swing->period_s());
}

TEST(StabilityAnalysis, ModeQuantitiesFollowFromTheEigenvalue) {
  Mode<double> m;
  m.real_per_s = -0.3;
  m.imag_rad_s = 0.4;
  EXPECT_NEAR(m.period_s(), 2 * M_PI / 0.4, 1e-12);
  EXPECT_NEAR(m.damping_ratio(), 0.6, 1e-12);
  EXPECT_NEAR(m.amplitude_time_s(), std::log(2.0) / 0.3, 1e-12);
  m.imag_rad_s = 0;
  EXPECT_EQ(m.period_s(), 0.0);
  EXPECT_EQ(m.damping_ratio(), 1.0);
  m.real_per_s = 0;
  EXPECT_EQ(m.amplitude_time_s(), 0.0);
}

TEST(StabilityAnalysis, FailuresAreNamed) {
  StabilityModel<double> uninitialised;
  Trim<double> trim;
  trim.iterations = 77;
  EXPECT_EQ(find_trim(uninitialised, 0.0, trim), Status::not_initialised);
  StateMatrix<double> jac;
  EXPECT_EQ(linearise(uninitialised, StateVector<double>::Zero().eval(), jac),
            Status::not_initialised);

  const auto ref = load_reference<double>("aeroconical-still-air.json");
  StabilityModel<double> model;
  ASSERT_EQ(model.init(ref.params, ref.table), Status::ok);
  EXPECT_EQ(find_trim(model, deg_to_rad(90.0), trim), Status::trim_not_converged);
  EXPECT_EQ(find_trim(model, std::nan(""), trim), Status::trim_not_converged);
  EXPECT_EQ(trim.iterations, 77);  // unchanged on failure
  StateVector<double> y = StateVector<double>::Zero();
  y(state::w) = 7;
  y(state::theta) = deg_to_rad(90.0);
  EXPECT_EQ(linearise(model, y, jac), Status::euler_singularity);
  y(state::theta) = std::nan("");
  EXPECT_EQ(linearise(model, y, jac), Status::initial_state_not_finite);
  ModeSet<double> modes;
  jac.setZero();
  jac(0, 0) = std::nan("");
  EXPECT_EQ(modes_of(jac, 7.0, 4.5, modes), Status::eigenvalues_not_converged);
  jac.setZero();
  EXPECT_EQ(modes_of(jac, 0.0, 4.5, modes), Status::eigenvalues_not_converged);
  EXPECT_EQ(modes_of(jac, 7.0, 4.5, modes), Status::ok);
  EXPECT_EQ(modes.count, 0);
  EXPECT_EQ(modes.neutral, kDynamicStateCount);
  EXPECT_EQ(modes_of(jac, 7.0, 0.0, modes), Status::eigenvalues_not_converged);
  // The glide search: no model, and each guess not finite or at 90 deg.
  EXPECT_EQ(find_glide(uninitialised, 0.1, 0.0, trim), Status::not_initialised);
  const double not_a_number = std::nan(""), right = kPi<double> / 2;
  for (const auto& [theta, phi] : {std::pair<double, double>{not_a_number, 0.0},
                                   {0.0, not_a_number},
                                   {right, 0.0},
                                   {0.0, -right}})
    EXPECT_EQ(find_glide(model, theta, phi, trim), Status::trim_not_converged)
        << theta << " " << phi;
  EXPECT_EQ(trim.iterations, 77);
}

// The tool's search finds both trims of the flat circular canopy (the
// vertical and the glide, not its mirror image twice) and the one of the
// stable canopy, whatever guess they are reached from.
TEST(StabilityAnalysis, ToolFindsEachTrimOnce) {
  host::Case c;
  std::string error;
  ASSERT_TRUE(host::load_case(case_path("flat-circular-still-air.json"), c, error)) << error;
  std::vector<host::TrimModes> trims;
  ASSERT_TRUE(host::find_trims(c, trims, error)) << error;
  ASSERT_EQ(trims.size(), 2u);
  EXPECT_NEAR(trims[0].trim.alpha_c_rad, 0.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(trims[1].trim.alpha_c_rad), 25.08, 0.01);
  EXPECT_GT(trims[1].trim.state(state::theta), 0.0);
  ASSERT_TRUE(host::load_case(case_path("aeroconical-still-air.json"), c, error)) << error;
  ASSERT_TRUE(host::find_trims(c, trims, error)) << error;
  EXPECT_EQ(trims.size(), 1u);
}

TEST(StabilityAnalysis, ModesCommandReportsTheTrimsAndTheirModes) {
  const std::string dir = scratch_dir("modes");
  const CliResult r = run_cli("modes '" + case_path("flat-circular-still-air.json") + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trim 1: vertical descent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("descent rate 7.1429 m/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("divergence"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("trim 2: gliding descent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("incidence 25.077 deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("growing oscillation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unstable: a disturbance grows"), std::string::npos) << r.out;
  const CliResult stable = run_cli("modes '" + case_path("aeroconical-still-air.json") + "'", dir);
  ASSERT_EQ(stable.exit_code, 0) << stable.err;
  EXPECT_NE(stable.out.find("stable: every mode decays"), std::string::npos) << stable.out;
  EXPECT_EQ(stable.out.find("trim 2"), std::string::npos) << stable.out;
  EXPECT_EQ(run_cli("modes", dir).exit_code, 2);
  EXPECT_EQ(
      run_cli("modes '" + case_path("aeroconical-still-air.json") + "' --extra", dir).exit_code, 2);
  EXPECT_EQ(run_cli("modes /nonexistent.json", dir).exit_code, 2);
}

}  // namespace
}  // namespace chutedyn::test
