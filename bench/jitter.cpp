// Step-time jitter: 10^6 consecutive steps timed one by one (steady_clock,
// the thread pinned to one core), min / median / p99 / p99.9 / max, for a
// typical drop and for the worst case we can construct:
//   typical: the flat circular reference drop, restarted every 40 s;
//   worst:   the stable canopy in a perfectly symmetric descent with a tiny
//            lateral start (1e-6 rad), so the lateral states decay
//            geometrically toward subnormal numbers over 10^4 s, with a
//            half-sine gust onset every 1000 s and the incidence swept to
//            the table's ends by the gust.
//
//   build/bench/chutedyn_bench "[jitter]"
//
// Each figure includes the clock's own cost (two steady_clock reads, about
// 20-40 ns here), which is reported too. On a shared machine the max is the
// operating system's (preemption, interrupts); the percentiles are the
// library's.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_support.hpp"

namespace {

using namespace chutedyn;
using Clock = std::chrono::steady_clock;

using bench::pin_to_cpu;
using bench::Stats;
using bench::summarise;

void print(const char* label, const Stats& s) {
  std::printf(
      "  %-34s min %6.0f  median %6.0f  p99 %6.0f  p99.9 %6.0f  max %8.0f ns"
      "  (p99.9/median %.2f, max/median %.1f)\n",
      label, s.min, s.median, s.p99, s.p999, s.max, s.p999 / s.median, s.max / s.median);
}

template <typename S, class Wind>
std::vector<double> time_steps(Simulator<S, Wind>& sim, long steps, long restart_every) {
  std::vector<double> ns(static_cast<std::size_t>(steps));
  for (long i = 0; i < steps; ++i) {
    if (restart_every > 0 && i % restart_every == 0) REQUIRE(sim.reset() == Status::ok);
    const auto t0 = Clock::now();
    const StepResult<S> r = sim.step();
    const auto t1 = Clock::now();
    ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    if (!r.ok()) FAIL("step " << i << " failed: " << status_name(r.status));
  }
  return ns;
}

// A gust of 8 m/s across the axis for 4 s at the start of every 1000 s.
template <typename S>
struct RepeatedGust {
  HalfSineGust<S> gust = HalfSineGust<S>::make(S(8), S(4), S(0), Vector3<S>(0, 1, 0));
  Vector3<S> operator()(S t, const Vector3<S>& x) const {
    const S period = S(1000);
    return gust(t - period * std::floor(t / period), x);
  }
};

template <typename S>
void jitter(const char* name) {
  constexpr long kSteps = 1000000;
  std::printf("\n%s, %ld steps each%s:\n", name, kSteps,
              pin_to_cpu(0) ? ", pinned to CPU 0" : " (pinning failed)");
  {
    std::vector<double> clock_ns(100000);
    for (double& c : clock_ns) {
      const auto t0 = Clock::now();
      const auto t1 = Clock::now();
      c = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
    print("clock alone", summarise(clock_ns));
  }
  {
    const host::Case c = bench::load_case_file("flat-circular-still-air.json");
    AeroTableData<S> table;
    REQUIRE(host::make_table<S>(c, table) == Status::ok);
    Simulator<S> sim;
    REQUIRE(sim.init(host::make_parameters<S>(c), table, host::make_initial_state<S>(c), S(0.01)) ==
            Status::ok);
    std::vector<double> ns = time_steps(sim, kSteps, 4000);
    print("typical: reference drop", summarise(ns));
  }
  {
    const host::Case c = bench::load_case_file("aeroconical-still-air.json");
    AeroTableData<S> table;
    REQUIRE(host::make_table<S>(c, table) == Status::ok);
    InitialState<S> x0;
    x0.w_m_s = S(7.2);
    x0.theta_rad = S(1e-6);
    x0.phi_rad = S(1e-6);
    Simulator<S, RepeatedGust<S>> sim;
    REQUIRE(sim.init(host::make_parameters<S>(c), table, x0, S(0.01)) == Status::ok);
    std::vector<double> ns = time_steps(sim, kSteps, 0);
    const double final_theta = static_cast<double>(sim.state()(state::theta));
    print("worst: symmetric, decaying, gusts", summarise(ns));
    std::printf("  (after 10^4 s: theta %.3g rad, U %.3g m/s)\n", final_theta,
                static_cast<double>(sim.state()(state::u)));
  }
}

}  // namespace

TEST_CASE("step-time jitter", "[.][jitter]") {
  jitter<float>("float");
  jitter<double>("double");
}
