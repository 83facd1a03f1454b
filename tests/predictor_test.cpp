// The landing-point predictor (guidance/landing_predictor.hpp): an
// analytic limit (a settled axial descent arrives when distance / speed
// says), the predicted point against the full-rate flight it predicts,
// with a planned command and an estimated wind, and every refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace chutedyn::test {
namespace {

template <typename Scalar>
class PredictorTest : public ::testing::Test {};
TYPED_TEST_SUITE(PredictorTest, Scalars, );

template <typename S>
using PredictedFlight =
    Simulator<S, SteadyWind<S>, AttitudeForm::euler, Abm4, Steerable<PaperModel, 4>>;

template <typename S>
typename PredictedFlight<S>::ControlSetupType steerable_setup() {
  host::Case c;
  std::string error;
  EXPECT_TRUE(host::load_case(case_path("aeroconical-steerable.json"), c, error)) << error;
  const auto all = host::make_controls<S>(c);
  typename PredictedFlight<S>::ControlSetupType setup;
  setup.count = all.count;
  for (int i = 0; i < all.count; ++i)
    setup.channel[i] = all.channel[i];
  return setup;
}

TYPED_TEST(PredictorTest, ASettledAxialDescentArrivesAtDistanceOverSpeed) {
  using S = TypeParam;
  auto ref = load_reference<S>("aeroconical-still-air.json");
  ref.initial.theta_rad = 0;
  Simulator<S> flight, scratch;
  ASSERT_EQ(flight.init(ref.params, ref.table, ref.initial, S(0.01)), Status::ok);
  ASSERT_EQ(scratch.init(ref.params, ref.table, ref.initial, S(0.05)), Status::ok);
  for (int n = 0; n < 6000; ++n)  // 60 s: at the terminal velocity to rounding
    ASSERT_TRUE(flight.step().ok());
  const StateVector<S> y = flight.state();
  const S ground = y(state::z1) + S(500);
  LandingPrediction<S> p;
  ASSERT_EQ(predict_landing(scratch, y, ground, 100000u, p), Status::ok);
  const double expected = 500.0 / d(y(state::w));
  // Uniform motion: only rounding (float: 500 m positions, ulp 3e-5 m).
  EXPECT_NEAR(d(p.time_to_go_s), expected, is_float<S> ? 2e-3 : 1e-9);
  EXPECT_EQ(p.x1_m, y(state::x1));
  EXPECT_EQ(p.y1_m, y(state::y1));
  EXPECT_EQ(p.steps, static_cast<std::uint32_t>(std::ceil(expected / 0.05)));
}

// Where the flight really lands, at its own step, and where the predictor
// says from 20 s on with a coarser step: the same wind, the command
// planned at the prediction.
template <typename S>
void expect_prediction_near_the_flight(double scratch_step, double tolerance_m) {
  const auto& ref = lasting_reference<S>("aeroconical-steerable.json");
  const SteadyWind<S> wind{Vector3<S>(S(-2), S(3), S(0))};
  PredictedFlight<S> flight, scratch;
  ASSERT_EQ(flight.init(ref.params, ref.table, ref.initial, S(0.01), steerable_setup<S>(), wind),
            Status::ok);
  ASSERT_EQ(scratch.init(ref.params, ref.table, ref.initial, static_cast<S>(scratch_step),
                         steerable_setup<S>(), wind),
            Status::ok);
  const S ground = S(400);
  for (int n = 0; n < 2000; ++n)
    ASSERT_TRUE(flight.step().ok());
  // The plan from 20 s: slip along x at full deflection, along y at half.
  const S positions[3] = {flight.control_position(0), flight.control_position(1),
                          flight.control_position(2)};
  const S plan[3] = {S(1), S(-0.5), S(0)};
  LandingPrediction<S> p;
  ASSERT_EQ(predict_landing(scratch, flight.state(), ground, 10000u, p, positions, plan),
            Status::ok);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(flight.command(i, plan[i]), Status::ok);
  StateVector<S> before = flight.state();
  int n = 0;
  while (flight.state()(state::z1) < ground) {
    before = flight.state();
    ASSERT_TRUE(flight.step().ok());
    ++n;
  }
  const StateVector<S>& after = flight.state();
  const double f = d((ground - before(state::z1)) / (after(state::z1) - before(state::z1)));
  const double x = d(before(state::x1)) + f * d(after(state::x1) - before(state::x1));
  const double y = d(before(state::y1)) + f * d(after(state::y1) - before(state::y1));
  const double t = (n - 1 + f) * 0.01;
  EXPECT_GT(std::hypot(x, y), 50.0);  // the plan and the wind moved it
  EXPECT_NEAR(d(p.x1_m), x, tolerance_m) << scratch_step;
  EXPECT_NEAR(d(p.y1_m), y, tolerance_m) << scratch_step;
  EXPECT_NEAR(d(p.time_to_go_s), t, 0.01) << scratch_step;
  ::testing::Test::RecordProperty("landing_error_m_at_" + std::to_string(scratch_step),
                                  std::to_string(std::hypot(d(p.x1_m) - x, d(p.y1_m) - y)));
}

TYPED_TEST(PredictorTest, ThePredictedPointIsWhereTheFlightLands) {
  using S = TypeParam;
  // Measured, 37 s and about 90 m of drift to the ground: at a 0.05 s step
  // 1.5e-4 m (float and double alike), at 0.1 s 9.4e-4 m; about ten times
  // that is allowed.
  expect_prediction_near_the_flight<S>(0.05, 2e-3);
  expect_prediction_near_the_flight<S>(0.1, 1e-2);
}

TYPED_TEST(PredictorTest, EveryRefusalIsNamed) {
  using S = TypeParam;
  const auto& ref = lasting_reference<S>("aeroconical-steerable.json");
  PredictedFlight<S> scratch;
  LandingPrediction<S> p;
  p.x1_m = S(123);
  EXPECT_EQ(predict_landing(scratch, ref.initial.to_vector(), S(400), 100u, p),
            Status::not_initialised);
  ASSERT_EQ(scratch.init(ref.params, ref.table, ref.initial, S(0.05), steerable_setup<S>()),
            Status::ok);
  const StateVector<S> y = ref.initial.to_vector();
  EXPECT_EQ(predict_landing(scratch, y, std::numeric_limits<S>::quiet_NaN(), 100u, p),
            Status::prediction_ground_invalid);
  EXPECT_EQ(predict_landing(scratch, y, S(400), 0u, p), Status::prediction_ground_invalid);
  StateVector<S> bad = y;
  bad(state::u) = std::numeric_limits<S>::infinity();
  EXPECT_EQ(predict_landing(scratch, bad, S(400), 100u, p), Status::initial_state_not_finite);
  const S positions[3] = {S(0), S(2), S(0)}, commands[3] = {S(0), S(0), S(0)};
  EXPECT_EQ(predict_landing(scratch, y, S(400), 100u, p, positions, commands),
            Status::control_position_invalid);
  EXPECT_EQ(p.x1_m, S(123));  // unchanged by every refusal
  // Not there within the limit: the last point reached.
  EXPECT_EQ(predict_landing(scratch, y, S(400), 100u, p), Status::prediction_step_limit);
  EXPECT_EQ(p.steps, 100u);
  EXPECT_NEAR(d(p.time_to_go_s), 5.0, 1e-6);
  // Already at the ground: lands where it is, now.
  ASSERT_EQ(predict_landing(scratch, y, y(state::z1), 100u, p), Status::ok);
  EXPECT_EQ(p.time_to_go_s, S(0));
  EXPECT_EQ(p.steps, 0u);
}

}  // namespace
}  // namespace chutedyn::test
