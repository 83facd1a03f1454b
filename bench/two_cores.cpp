// Two cores: the step's cost and jitter when two independent simulators run
// at once (one thread each, pinned to CPU 0 and CPU 1) against one alone,
// and a batch of 10,000 short drops with varied initial conditions on one
// and on two threads (throughput and its scaling; the two runs' results
// must be the same bits, whatever thread flew a drop).
//
//   build/bench/chutedyn_bench "[cores]"
//   CHUTEDYN_BENCH_QUICK=1 ... a tenth of the work (the smoke test)
//
// The simulators share nothing (no globals in the core), so the only
// interaction is the machine's: shared caches, memory bandwidth, and on a
// shared build machine the other jobs.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.hpp"

namespace {

using namespace chutedyn;
using Clock = std::chrono::steady_clock;

using bench::pin_to_cpu;
using bench::Stats;
using bench::summarise;

bool quick() {
  return std::getenv("CHUTEDYN_BENCH_QUICK") != nullptr;
}

template <typename S>
struct ReferenceDrop {
  Parameters<S> params;
  AeroTableData<S> table;
  InitialState<S> initial;
};

template <typename S>
ReferenceDrop<S> reference() {
  const host::Case c = bench::load_case_file("flat-circular-still-air.json");
  ReferenceDrop<S> s;
  s.params = host::make_parameters<S>(c);
  REQUIRE(host::make_table<S>(c, s.table) == Status::ok);
  s.initial = host::make_initial_state<S>(c);
  return s;
}

// Times every step of `steps` steps of the reference drop, restarted every
// 40 s, on `cpu`. Writes the per-step times (ns) into out.
template <typename S>
void timed_run(const ReferenceDrop<S>& s, int cpu, long steps, std::vector<double>& out,
               bool& pinned) {
  pinned = pin_to_cpu(cpu);
  Simulator<S> sim;
  if (sim.init(s.params, s.table, s.initial, S(0.01)) != Status::ok) return;
  out.assign(static_cast<std::size_t>(steps), 0.0);
  for (long i = 0; i < steps; ++i) {
    if (i % 4000 == 0 && sim.reset() != Status::ok) return;
    const auto t0 = Clock::now();
    if (!sim.step().ok()) return;
    const auto t1 = Clock::now();
    out[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
}

// Drop k of the batch: 2 s (200 steps) from varied initial conditions.
template <typename S>
S fly_drop(const ReferenceDrop<S>& s, int k) {
  InitialState<S> x = s.initial;
  x.w_m_s = S(20) + S(k % 21);                         // 20..40 m/s
  x.theta_rad = deg_to_rad(S(-45) + S((k * 7) % 91));  // -45..45 deg
  x.phi_rad = deg_to_rad(S((k * 13) % 21) - S(10));    // -10..10 deg
  x.q_rad_s = deg_to_rad(S((k * 17) % 41) - S(20));    // -20..20 deg/s
  Simulator<S> sim;
  if (sim.init(s.params, s.table, x, S(0.01)) != Status::ok) return S(-1e9);
  for (int i = 0; i < 200; ++i)
    if (!sim.step().ok()) return S(-2e9);
  return sim.state()(state::z1);
}

template <typename S>
void batch(const ReferenceDrop<S>& s, int first, int last, int cpu, std::vector<S>& z,
           bool& pinned) {
  pinned = pin_to_cpu(cpu);
  for (int k = first; k < last; ++k)
    z[static_cast<std::size_t>(k)] = fly_drop(s, k);
}

template <typename S>
void run_scalar(const char* name) {
  const ReferenceDrop<S> s = reference<S>();
  const long steps = quick() ? 20000 : 200000;
  std::printf("%s, %ld steps per simulator, reference drop restarted every 40 s:\n", name, steps);
  std::vector<double> alone, a, b;
  bool p0 = false, p1 = false, p2 = false;
  std::thread t([&] { timed_run(s, 0, steps, alone, p0); });
  t.join();
  std::thread ta([&] { timed_run(s, 0, steps, a, p1); });
  std::thread tb([&] { timed_run(s, 1, steps, b, p2); });
  ta.join();
  tb.join();
  REQUIRE(alone.size() == static_cast<std::size_t>(steps));
  const Stats sa = summarise(alone), s0 = summarise(a), s1 = summarise(b);
  const auto row = [](const char* label, const Stats& st, const Stats& base) {
    std::printf(
        "  %-26s median %6.0f  p99 %6.0f  p99.9 %6.0f  max %8.0f ns  (median vs alone %.2f, "
        "p99.9/median %.2f)\n",
        label, st.median, st.p99, st.p999, st.max, st.median / base.median, st.p999 / st.median);
  };
  row("one simulator, CPU 0", sa, sa);
  row("two at once: CPU 0", s0, sa);
  row("two at once: CPU 1", s1, sa);
  std::printf("  pinned: %s\n", (p0 && p1 && p2) ? "yes" : "no (affinity refused)");

  const int drops = quick() ? 1000 : 10000;
  std::vector<S> z1(static_cast<std::size_t>(drops)), z2(static_cast<std::size_t>(drops));
  bool q0 = false, q1 = false, q2 = false;
  const auto t0 = Clock::now();
  std::thread one([&] { batch(s, 0, drops, 0, z1, q0); });
  one.join();
  const auto t1 = Clock::now();
  std::thread h0([&] { batch(s, 0, drops / 2, 0, z2, q1); });
  std::thread h1([&] { batch(s, drops / 2, drops, 1, z2, q2); });
  h0.join();
  h1.join();
  const auto t2 = Clock::now();
  const double one_s = std::chrono::duration<double>(t1 - t0).count();
  const double two_s = std::chrono::duration<double>(t2 - t1).count();
  const bool same = std::memcmp(z1.data(), z2.data(), sizeof(S) * z1.size()) == 0;
  std::printf(
      "  batch of %d drops (2 s each, varied w, theta, phi, q): 1 thread %.3f s (%.0f drops/s), "
      "2 threads %.3f s (%.0f drops/s): scaling %.2f; results identical: %s\n",
      drops, one_s, drops / one_s, two_s, drops / two_s, one_s / two_s, same ? "yes" : "NO");
  CHECK(same);
  for (S z : z1)
    CHECK(z > S(0));  // every drop descended
}

TEST_CASE("two cores", "[.][cores]") {
  if (std::thread::hardware_concurrency() < 2) {
    WARN("fewer than 2 hardware threads: the two-core figures are not meaningful here");
  }
  run_scalar<float>("float");
  run_scalar<double>("double");
}

}  // namespace
