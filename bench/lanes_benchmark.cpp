// Drops in lanes (analysis/lanes.hpp) against the same drops one by one,
// 8 drops as 8 scalar steppers and as one stepper on Lanes<double, 8>, in
// the same interleaved rounds (a baseline in the same process):
//   - ABM4 PECE stepping a two-state system (a pendulum with quadratic
//     damping, per drop its own stiffness): the stepper's own cost;
//   - the paper's model (aeroconical-still-air.json, per drop its own
//     masses and table columns) in still air: 10 s of 8 drops.
// The lanes' results are checked to be the scalar drops' bits before
// anything is reported.
//
//   build/bench/chutedyn_bench "[lanes]"
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "bench_support.hpp"
#include "chutedyn/analysis/lane_drops.hpp"
#include "chutedyn/analysis/lanes.hpp"
#include "chutedyn/integrate/abm4.hpp"

namespace {

using namespace chutedyn;

template <class S>
struct LanesBenchPendulum {
  S k, c;
  std::uint32_t operator()(S /*t*/, const Eigen::Matrix<S, 2, 1>& y,
                           Eigen::Matrix<S, 2, 1>& dydt) const {
    using std::abs;
    dydt(0) = y(1);
    dydt(1) = -(k * y(0)) - c * y(1) * abs(y(1));
    return 0;
  }
};

constexpr int kLanesBenchWidth = 8;
constexpr int kLanesBenchSteps = 20000;
using LanesBench = Lanes<double, kLanesBenchWidth>;

double lanes_bench_stiffness(int i) {
  return 9.81 + 0.5 * i;
}

// The drops one by one; their final positions.
std::array<double, kLanesBenchWidth> lanes_bench_scalar() {
  std::array<double, kLanesBenchWidth> out{};
  for (int i = 0; i < kLanesBenchWidth; ++i) {
    const LanesBenchPendulum<double> sys{lanes_bench_stiffness(i), 0.1};
    Abm4Stepper<double, 2> stepper;
    StepPoint<double, 2> point, next;
    point.y << 0.2, 1.0;
    (void)stepper.start(sys, 0.0, point.y);
    for (int n = 0; n < kLanesBenchSteps; ++n) {
      (void)stepper.step(sys, 0.001 * n, 0.001, point, next);
      point = next;
    }
    out[static_cast<std::size_t>(i)] = point.y(0);
  }
  return out;
}

// The same drops in the lanes of one value.
std::array<double, kLanesBenchWidth> lanes_bench_lanes() {
  LanesBenchPendulum<LanesBench> sys{LanesBench(0.0), LanesBench(0.1)};
  for (int i = 0; i < kLanesBenchWidth; ++i)
    sys.k.set(i, lanes_bench_stiffness(i));
  Abm4Stepper<LanesBench, 2> stepper;
  StepPoint<LanesBench, 2> point, next;
  point.y << LanesBench(0.2), LanesBench(1.0);
  (void)stepper.start(sys, LanesBench(0.0), point.y);
  for (int n = 0; n < kLanesBenchSteps; ++n) {
    (void)stepper.step(sys, LanesBench(0.001 * n), LanesBench(0.001), point, next);
    point = next;
  }
  std::array<double, kLanesBenchWidth> out{};
  for (int i = 0; i < kLanesBenchWidth; ++i)
    out[static_cast<std::size_t>(i)] = point.y(0)[i];
  return out;
}

// The paper's model for 8 drops of a case, each its own masses and table.
struct LanesBenchDrops {
  Parameters<double> params[kLanesBenchWidth];
  AeroTableData<double> tables[kLanesBenchWidth];
  Model<double, PaperModel> models[kLanesBenchWidth];
  AeroTableData<LanesBench> lane_table;
  Model<LanesBench, PaperModel> lane_model;
  StateVector<double> initial;

  LanesBenchDrops() {
    const host::Case spec = bench::load_case_file("aeroconical-still-air.json");
    AeroTableData<double> base;
    REQUIRE(host::make_table<double>(spec, base) == Status::ok);
    initial = host::make_initial_state<double>(spec).to_vector();
    const AeroTableData<double>* views[kLanesBenchWidth];
    for (int l = 0; l < kLanesBenchWidth; ++l) {
      const double f = 1.0 + 0.02 * l;
      params[l] = host::make_parameters<double>(spec);
      params[l].payload.mass_kg *= f;
      for (std::size_t i = 0; i < base.count; ++i)
        REQUIRE(tables[l].add_point(base.alpha_rad[i], base.cl[i] * f, base.cd[i],
                                    base.cm_apex[i]) == Status::ok);
      REQUIRE(models[l].init(params[l], tables[l]) == Status::ok);
      views[l] = &tables[l];
    }
    Parameters<LanesBench> lane_params;
    REQUIRE(pack_lanes(params, lane_params) == Status::ok);
    REQUIRE(pack_lanes(views, lane_table) == Status::ok);
    REQUIRE(lane_model.init(lane_params, lane_table) == Status::ok);
  }
};

template <class S>
struct LanesBenchSystem {
  const Model<S, PaperModel>* model;
  std::uint32_t operator()(S t, const StateVector<S>& y, StateVector<S>& dydt) const {
    Diagnostics<S> diag;
    return model->derivatives(t, y, StillAir<S>(), dydt, diag);
  }
};

constexpr int kLanesBenchModelSteps = 1000;

std::array<double, kLanesBenchWidth> lanes_bench_model_scalar(const LanesBenchDrops& d) {
  std::array<double, kLanesBenchWidth> out{};
  for (int l = 0; l < kLanesBenchWidth; ++l) {
    const LanesBenchSystem<double> sys{&d.models[l]};
    Abm4Stepper<double, kStateSize> stepper;
    StepPoint<double, kStateSize> point, next;
    point.y = d.initial;
    (void)stepper.start(sys, 0.0, point.y);
    for (int n = 0; n < kLanesBenchModelSteps; ++n) {
      (void)stepper.step(sys, 0.01 * n, 0.01, point, next);
      point = next;
    }
    out[static_cast<std::size_t>(l)] = point.y(state::z1) + point.y(state::theta);
  }
  return out;
}

std::array<double, kLanesBenchWidth> lanes_bench_model_lanes(const LanesBenchDrops& d) {
  const LanesBenchSystem<LanesBench> sys{&d.lane_model};
  Abm4Stepper<LanesBench, kStateSize> stepper;
  StepPoint<LanesBench, kStateSize> point, next;
  for (int l = 0; l < kLanesBenchWidth; ++l)
    set_lane(point.y, l, d.initial);
  (void)stepper.start(sys, LanesBench(0.0), point.y);
  for (int n = 0; n < kLanesBenchModelSteps; ++n) {
    (void)stepper.step(sys, LanesBench(0.01 * n), LanesBench(0.01), point, next);
    point = next;
  }
  std::array<double, kLanesBenchWidth> out{};
  for (int l = 0; l < kLanesBenchWidth; ++l)
    out[static_cast<std::size_t>(l)] = point.y(state::z1)[l] + point.y(state::theta)[l];
  return out;
}

// Medians over interleaved rounds of one drop's step, one by one and in
// lanes, after checking that both give the same bits.
template <class Scalar, class Lanes>
void lanes_bench_compare(const char* what, int steps, Scalar one_by_one, Lanes in_lanes) {
  const auto scalar = one_by_one();
  const auto lanes = in_lanes();
  REQUIRE(std::memcmp(scalar.data(), lanes.data(), sizeof(scalar)) == 0);
  constexpr int kRounds = 15;
  std::vector<double> scalar_ns, lanes_ns;
  volatile double sink = 0;  // the results are used
  const double per = 1.0 / (steps * kLanesBenchWidth);
  for (int r = 0; r < kRounds; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    sink = sink + one_by_one()[0];
    const auto t1 = std::chrono::steady_clock::now();
    sink = sink + in_lanes()[0];
    const auto t2 = std::chrono::steady_clock::now();
    scalar_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() * per);
    lanes_ns.push_back(std::chrono::duration<double, std::nano>(t2 - t1).count() * per);
  }
  std::sort(scalar_ns.begin(), scalar_ns.end());
  std::sort(lanes_ns.begin(), lanes_ns.end());
  const double s = scalar_ns[kRounds / 2], l = lanes_ns[kRounds / 2];
  std::printf(
      "%s: a drop's step, median of %d rounds: one by one %.2f ns, in %d lanes %.2f ns "
      "(x%.2f)\n",
      what, kRounds, s, kLanesBenchWidth, l, s / l);
  CHECK(l > 0);
}

}  // namespace

TEST_CASE("8 drops in lanes against 8 drops one by one", "[lanes]") {
  lanes_bench_compare("stepper (a two-state system)", kLanesBenchSteps, lanes_bench_scalar,
                      lanes_bench_lanes);
  const LanesBenchDrops drops;
  lanes_bench_compare(
      "the paper's model in still air", kLanesBenchModelSteps,
      [&] { return lanes_bench_model_scalar(drops); },
      [&] { return lanes_bench_model_lanes(drops); });
}
