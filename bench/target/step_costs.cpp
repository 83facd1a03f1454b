// Instructions per operation and per step on the emulated Cortex-M (QEMU
// -icount shift=0: one instruction per nanosecond of virtual time, SysTick
// at 25 MHz: 40 instructions per tick, calibrated below). SysTick's
// resolution is 40 instructions, so every figure is the ticks of K
// repetitions divided by K:
//   - the C library's functions and the core's operations, K = 1000 calls
//     on varying arguments;
//   - every step of the whole 40 s reference drop, still air: before each
//     step of the drop, K = 16 copies of the simulator take that same step
//     inside one SysTick window (the copies are made outside it), so each
//     step's cost is known to 40 / 16 = 2.5 instructions.
// Prints "# name: value" lines that bench/target_resources.sh reads.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "case_structs.hpp"
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/cortex_m/systick.h"

namespace {

using S = chutedyn::Real;
using Sim = chutedyn::Simulator<S>;

constexpr S c(double x) {
  return static_cast<S>(x);
}

constexpr int kCopies = 16;
Sim g_sim;
Sim g_copies[kCopies];
chutedyn_systick g_clock;
volatile S g_sink;

constexpr std::uint32_t kSpinIterations = 100000;
__attribute__((noinline)) void spin(std::uint32_t n) {
  __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

__attribute__((noinline)) void step_copies() {
  for (Sim& s : g_copies)
    s.step();
}

// Instructions per call of f(i) over K calls, net of an empty loop's cost.
template <class F>
double per_call(F f, double per_tick) {
  constexpr int K = 1000;
  const std::uint64_t t0 = chutedyn_systick_now(&g_clock);
  for (int i = 0; i < K; ++i)
    f(i);
  const std::uint64_t t1 = chutedyn_systick_now(&g_clock);
  return static_cast<double>(t1 - t0) * per_tick / K;
}

}  // namespace

int main() {
  using namespace chutedyn;
  chutedyn_systick_start(&g_clock);
  const std::uint64_t c0 = chutedyn_systick_now(&g_clock);
  spin(kSpinIterations);
  const std::uint64_t c1 = chutedyn_systick_now(&g_clock);
  const double per_tick = 2.0 * kSpinIterations / static_cast<double>(c1 - c0);
  std::printf("# calibration: %.3f instructions per tick\n", per_tick);

  AeroTableData<S> table;
  if (drop_case::aero_table(table) != Status::ok) return 2;
  if (g_sim.init(drop_case::parameters<S>(), table, drop_case::initial_state<S>(),
                 c(drop_case::step_s)) != Status::ok)
    return 2;

  // Operations, on arguments that vary like the drop's.
  const auto arg = [](int i) { return c(0.001) * static_cast<S>(i) - c(0.4); };
  const double empty = per_call([&](int i) { g_sink = arg(i); }, per_tick);
  std::printf("# op sin: %.1f\n",
              per_call([&](int i) { g_sink = std::sin(arg(i)); }, per_tick) - empty);
  std::printf("# op cos: %.1f\n",
              per_call([&](int i) { g_sink = std::cos(arg(i)); }, per_tick) - empty);
  std::printf(
      "# op atan2: %.1f\n",
      per_call([&](int i) { g_sink = std::atan2(c(1) + arg(i), c(0.3)); }, per_tick) - empty);
  std::printf(
      "# op trig::incidence: %.1f\n",
      per_call([&](int i) { g_sink = trig::incidence(c(1) + arg(i), c(0.3)); }, per_tick) - empty);
  std::printf("# op sqrt: %.1f\n",
              per_call([&](int i) { g_sink = std::sqrt(c(2) + arg(i)); }, per_tick) - empty);
  {
    StateVector<S> dydt;
    Diagnostics<S> diag;
    const StateVector<S> y = g_sim.state();
    const StillAir<S> air;
    std::printf("# op right-hand side: %.1f\n", per_call(
                                                    [&](int i) {
                                                      StateVector<S> yi = y;
                                                      yi(state::theta) += arg(i) * c(0.1);
                                                      g_sim.model().derivatives(c(0), yi, air, dydt,
                                                                                diag);
                                                      g_sink = dydt(0);
                                                    },
                                                    per_tick) -
                                                    empty);
    std::printf("# op table lookup: %.1f\n",
                per_call([&](int i) { g_sink = g_sim.model().aero().lookup(c(0.5) + arg(i)).cn; },
                         per_tick) -
                    empty);
  }

  // Every step of the drop, K copies at a time.
  const long steps = static_cast<long>(drop_case::duration_s / drop_case::step_s + 0.5);
  double sum = 0, worst = 0, best = 1e30, worst_steady = 0, best_steady = 1e30;
  long worst_at = 0, best_at = 0;
  for (long n = 1; n <= steps; ++n) {
    for (Sim& s : g_copies)
      s = g_sim;
    const std::uint64_t t0 = chutedyn_systick_now(&g_clock);
    step_copies();
    const std::uint64_t t1 = chutedyn_systick_now(&g_clock);
    const bool startup = g_sim.in_startup();
    if (!g_sim.step().ok()) return 3;
    const double instr = static_cast<double>(t1 - t0) * per_tick / kCopies;
    sum += instr;
    if (instr > worst) {
      worst = instr;
      worst_at = n;
    }
    if (instr < best) {
      best = instr;
      best_at = n;
    }
    if (!startup) {
      worst_steady = instr > worst_steady ? instr : worst_steady;
      best_steady = instr < best_steady ? instr : best_steady;
    }
  }
  std::printf("# scalar %s, %ld steps\n", sizeof(S) == 4 ? "float" : "double", steps);
  std::printf("# step mean: %.1f\n", sum / static_cast<double>(steps));
  std::printf("# step min: %.1f (step %ld)\n", best, best_at);
  std::printf("# step max: %.1f (step %ld)\n", worst, worst_at);
  std::printf("# steady step min: %.1f\n", best_steady);
  std::printf("# steady step max: %.1f\n", worst_steady);
  std::printf("# steady max/min: %.4f\n", worst_steady / best_steady);
  return 0;
}
