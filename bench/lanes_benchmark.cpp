// Drops in lanes (analysis/lanes.hpp) against the same drops one by one:
// ABM4 PECE stepping a two-state system (a pendulum with quadratic damping,
// per drop its own stiffness) for 8 drops, as 8 scalar steppers and as one
// stepper on Lanes<double, 8>, in the same interleaved rounds (a baseline
// in the same process). The lanes' results are checked to be the scalar
// drops' bits before anything is reported.
//
//   build/bench/chutedyn_bench "[lanes]"
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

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

}  // namespace

TEST_CASE("8 drops in lanes against 8 drops one by one", "[lanes]") {
  const auto scalar = lanes_bench_scalar();
  const auto lanes = lanes_bench_lanes();
  REQUIRE(std::memcmp(scalar.data(), lanes.data(), sizeof(scalar)) == 0);
  constexpr int kRounds = 15;
  std::vector<double> scalar_ns, lanes_ns;
  volatile double sink = 0;  // the results are used
  for (int r = 0; r < kRounds; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    sink = sink + lanes_bench_scalar()[0];
    const auto t1 = std::chrono::steady_clock::now();
    sink = sink + lanes_bench_lanes()[0];
    const auto t2 = std::chrono::steady_clock::now();
    const double per = 1.0 / (kLanesBenchSteps * kLanesBenchWidth);
    scalar_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() * per);
    lanes_ns.push_back(std::chrono::duration<double, std::nano>(t2 - t1).count() * per);
  }
  std::sort(scalar_ns.begin(), scalar_ns.end());
  std::sort(lanes_ns.begin(), lanes_ns.end());
  const double s = scalar_ns[kRounds / 2], l = lanes_ns[kRounds / 2];
  std::printf(
      "a drop's step, median of %d rounds: one by one %.2f ns, in %d lanes %.2f ns "
      "(x%.2f)\n",
      kRounds, s, kLanesBenchWidth, l, s / l);
  CHECK(l > 0);
}
