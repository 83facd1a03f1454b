// Instructions per operation and per step on the emulated Cortex-M (QEMU
// -icount shift=0: one instruction per nanosecond of virtual time, SysTick
// at 25 MHz: 40 instructions per tick, calibrated below). SysTick's
// resolution is 40 instructions, so every figure is the ticks of K
// repetitions divided by K:
//   - the C library's functions and the core's operations, K = 1000 calls
//     on varying arguments;
//   - every step of the whole 40 s reference drop, still air, and of the
//     same drop started in 3-D: before each step of the drop, K = 16 copies
//     of the simulator take that same step inside one SysTick window (the
//     copies are made outside it), so each step's cost is known to
//     40 / 16 = 2.5 instructions.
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
// The two-angle grid compiled in instead of the table (model/options.hpp).
using GridSim = chutedyn::Simulator<
    S, chutedyn::StillAir<S>, chutedyn::AttitudeForm::euler, chutedyn::Abm4,
    chutedyn::ModelOf<chutedyn::GridCanopy, chutedyn::PaperEquations, chutedyn::ConstantDensity>>;

constexpr S c(double x) {
  return static_cast<S>(x);
}

// CHUTEDYN_STEP_COSTS_COPIES: fewer copies where the RAM holds fewer
// simulators (the Cortex-M0's 16 KiB: one copy, at a step's cost of tens
// of thousands of instructions the tick's resolution does not matter).
#ifndef CHUTEDYN_STEP_COSTS_COPIES
#define CHUTEDYN_STEP_COSTS_COPIES 16
#endif
constexpr int kCopies = CHUTEDYN_STEP_COSTS_COPIES;
// CHUTEDYN_STEP_COSTS_GRID = 0 leaves the two-angle grid's figures out (its
// data and queries take 22 KiB of RAM).
#ifndef CHUTEDYN_STEP_COSTS_GRID
#define CHUTEDYN_STEP_COSTS_GRID 1
#endif
Sim g_sim;
Sim g_copies[kCopies];
#if CHUTEDYN_STEP_COSTS_GRID
GridSim g_grid_sim;
GridSim g_grid_copies[kCopies];
#endif
chutedyn_systick g_clock;
volatile S g_sink;

double g_per_tick = 0;  // instructions per SysTick tick, calibrated in main

constexpr std::uint32_t kSpinIterations = 100000;  // the tick's calibration

// The copies take the steps the checked simulator (g_sim) takes; their
// results are its own, so they are not looked at inside the measured window.
template <class Simulator>
__attribute__((noinline)) void step_copies(Simulator (&copies)[kCopies]) {
  for (Simulator& s : copies)
    (void)s.step();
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

struct DropCost {
  bool ok = false;
  long steps = 0;
  double mean = 0, best = 1e30, worst = 0, best_steady = 1e30, worst_steady = 0;
  long best_at = 0, worst_at = 0;
};

// Flies the 40 s drop from x0 in still air; before each step, the K copies
// take that same step inside one SysTick window.
// Aero: the single-angle table or the two-angle grid.
template <class Simulator, class Aero>
DropCost fly(Simulator& sim, Simulator (&copies)[kCopies], const chutedyn::InitialState<S>& x0,
             const Aero& aero) {
  using namespace chutedyn;
  DropCost r;
  if (sim.init(drop_case::parameters<S>(), aero, x0, c(drop_case::step_s)) != Status::ok) return r;
  r.steps = static_cast<long>(drop_case::duration_s / drop_case::step_s + 0.5);
  double sum = 0;
  for (long n = 1; n <= r.steps; ++n) {
    for (Simulator& s : copies)
      s = sim;
    const std::uint64_t t0 = chutedyn_systick_now(&g_clock);
    step_copies(copies);
    const std::uint64_t t1 = chutedyn_systick_now(&g_clock);
    const bool startup = sim.in_startup();
    if (!sim.step().ok()) return r;
    const double instr = static_cast<double>(t1 - t0) * g_per_tick / kCopies;
    sum += instr;
    if (instr > r.worst) {
      r.worst = instr;
      r.worst_at = n;
    }
    if (instr < r.best) {
      r.best = instr;
      r.best_at = n;
    }
    if (!startup) {
      r.worst_steady = instr > r.worst_steady ? instr : r.worst_steady;
      r.best_steady = instr < r.best_steady ? instr : r.best_steady;
    }
  }
  r.mean = sum / static_cast<double>(r.steps);
  r.ok = true;
  return r;
}

chutedyn::AeroTableData<S> g_table;
#if CHUTEDYN_STEP_COSTS_GRID
// The two-angle grid of the reference table, 13 azimuths (every 15 deg).
constexpr std::size_t kAzimuths = 13;
S g_azimuth[kAzimuths];
chutedyn::AeroGridPoint<S> g_points[chutedyn::kTableCapacity * kAzimuths];
#endif

}  // namespace

int main() {
  using namespace chutedyn;
  chutedyn_systick_start(&g_clock);
  const double per_tick =
      2.0 * kSpinIterations /
      static_cast<double>(chutedyn_systick_calibration_ticks(&g_clock, kSpinIterations));
  std::printf("# calibration: %.3f instructions per tick\n", per_tick);
  g_per_tick = per_tick;

  AeroTableData<S>& table = g_table;
  if (drop_case::aero_table(table) != Status::ok) return 2;
#if CHUTEDYN_STEP_COSTS_GRID
  for (std::size_t j = 0; j < kAzimuths; ++j)
    g_azimuth[j] = kPi<S> * static_cast<S>(j) / static_cast<S>(kAzimuths - 1);
  if (axisymmetric_grid_points(table, g_azimuth, kAzimuths, g_points) != Status::ok) return 2;
  const AeroGrid<S> grid{table.alpha_rad, table.count, g_azimuth, kAzimuths, g_points};
#endif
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
  std::printf("# op trig::sincos: %.1f\n", per_call(
                                               [&](int i) {
                                                 S sx, cx;
                                                 trig::sincos(arg(i), sx, cx);
                                                 g_sink = sx + cx;
                                               },
                                               per_tick) -
                                               empty - 1);  // less the add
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
    std::printf(
        "# op table lookup: %.1f\n",
        per_call([&](int i) { g_sink = g_sim.model().canopy().table().lookup(c(0.5) + arg(i)).cn; },
                 per_tick) -
            empty);
  }
#if CHUTEDYN_STEP_COSTS_GRID
  {
    // The grid's lookup on four kinds of query (each 1000 varying ones):
    // its cost must not depend on which (aero_grid.hpp).
    AeroGridLookup<S> lookup;
    if (lookup.build(grid, c(0.17)) != Status::ok) return 2;
    // The queries are computed beforehand: the loop only loads them.
    static S qa[1000], qx[1000], qy[1000];
    const auto at = [&](S alpha0, S azimuth0, S sign) {
      for (int i = 0; i < 1000; ++i) {
        const S az = azimuth0 + arg(i);
        qa[i] = alpha0 + c(0.5) * arg(i);
        qx[i] = std::cos(az);
        qy[i] = sign * std::sin(az);
      }
      return per_call(
                 [&](int i) {
                   const AeroGridSample<S> r = lookup.lookup(qa[i], qx[i], qy[i]);
                   g_sink = r.force.sum() + r.moment.sum();  // all six used
                 },
                 per_tick) -
             per_call([&](int i) { g_sink = qa[i] + qx[i] + qy[i]; }, per_tick);
    };
    const double q[4] = {at(c(0.45), c(0.45), c(1)), at(c(0.9), c(1.8), c(1)),
                         at(c(2.6), c(0.9), c(1)), at(c(0.7), c(2.6), c(-1))};
    double lo = q[0], hi = q[0];
    for (double v : q) {
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
    std::printf("# op grid lookup min: %.1f\n", lo);
    std::printf("# op grid lookup max: %.1f\n", hi);
  }

#endif
  // Every step of the reference drop, then of the same drop in 3-D.
  const DropCost planar = fly(g_sim, g_copies, drop_case::initial_state<S>(), table);
  if (!planar.ok) return 3;
  std::printf("# scalar %s, %ld steps\n", sizeof(S) == 4 ? "float" : "double", planar.steps);
  std::printf("# sizeof default simulator: %u bytes\n", static_cast<unsigned>(sizeof(Sim)));
  std::printf("# step mean: %.1f\n", planar.mean);
  std::printf("# step min: %.1f (step %ld)\n", planar.best, planar.best_at);
  std::printf("# step max: %.1f (step %ld)\n", planar.worst, planar.worst_at);
  std::printf("# steady step min: %.1f\n", planar.best_steady);
  std::printf("# steady step max: %.1f\n", planar.worst_steady);
  std::printf("# steady max/min: %.4f\n", planar.worst_steady / planar.best_steady);
  // The reference drop swings in one plane (phi = psi = 0 throughout): a
  // core whose cost depended on the data (a skipped sin of a zero angle, a
  // special case of the table) would look constant there. Started with
  // roll, heading and yaw rate, every state moves.
  chutedyn::InitialState<S> x3 = drop_case::initial_state<S>();
  x3.phi_rad = c(0.2);
  x3.psi_rad = c(0.5);
  x3.p_rad_s = c(0.1);
  x3.r_rad_s = c(0.3);
  const DropCost spatial = fly(g_sim, g_copies, x3, table);
  if (!spatial.ok) return 3;
  std::printf("# 3-D step mean: %.1f\n", spatial.mean);
  std::printf("# 3-D steady step min: %.1f\n", spatial.best_steady);
  std::printf("# 3-D steady step max: %.1f\n", spatial.worst_steady);
  std::printf("# 3-D steady max/min: %.4f\n", spatial.worst_steady / spatial.best_steady);
  const double lo =
      planar.best_steady < spatial.best_steady ? planar.best_steady : spatial.best_steady;
  const double hi =
      planar.worst_steady > spatial.worst_steady ? planar.worst_steady : spatial.worst_steady;
  std::printf("# both drops steady max/min: %.4f\n", hi / lo);
#if CHUTEDYN_STEP_COSTS_GRID
  // The 3-D drop with the two-angle grid in place of the table.
  const DropCost gridded = fly(g_grid_sim, g_grid_copies, x3, grid);
  if (!gridded.ok) return 3;
  std::printf("# grid 3-D step mean: %.1f\n", gridded.mean);
  std::printf("# grid 3-D steady step min: %.1f\n", gridded.best_steady);
  std::printf("# grid 3-D steady step max: %.1f\n", gridded.worst_steady);
#endif
  return 0;
}
