// Instructions of a landing prediction and of a steered step on the
// emulated Cortex-M (QEMU -icount shift=0, SysTick at 25 MHz: 40
// instructions per tick, calibrated as step_costs.cpp does), on the shipped
// steerable case (examples/cases/aeroconical-steerable.json, its channels
// from the case file):
//   - a prediction of 60 s of descent: the flight flies 20 s at 0.01 s
//     with its commands neutral, then predict_landing flies a scratch
//     simulator at 0.1 s from that state to the ground 402 m below (about
//     60 s at 6.7 m/s) with slip_x planned at +1 (bench/step_count.cpp's
//     "predict" case on the host); one call inside one SysTick window;
//   - a steered step: 4000 steps at 0.01 s with slip_x commanded to +1 and
//     slip_y to -0.5 from the start (the host's "steered" case), all in one
//     window, so the mean is known to 40 / 4000 instructions.
// Prints "# name: value" lines that bench/target_resources.sh reads.
#include <cstdint>
#include <cstdio>

#include "case_structs.hpp"
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/cortex_m/systick.h"

namespace {

using S = chutedyn::Real;
using Sim = chutedyn::Simulator<S, chutedyn::StillAir<S>, chutedyn::AttitudeForm::euler,
                                chutedyn::Abm4, chutedyn::Steerable<chutedyn::PaperModel, 4>>;

constexpr S c(double x) {
  return static_cast<S>(x);
}

Sim g_flight, g_scratch;
chutedyn::AeroTableData<S> g_table;
chutedyn_systick g_clock;
constexpr std::uint32_t kSpinIterations = 100000;

}  // namespace

int main() {
  using namespace chutedyn;
  chutedyn_systick_start(&g_clock);
  const double per_tick =
      2.0 * kSpinIterations /
      static_cast<double>(chutedyn_systick_calibration_ticks(&g_clock, kSpinIterations));
  std::printf("# calibration: %.3f instructions per tick\n", per_tick);
  if (drop_case::aero_table(g_table) != Status::ok) return 2;
  const ControlSetup<S, 4> setup = drop_case::controls<S, 4>();
  const Parameters<S> params = drop_case::parameters<S>();
  const InitialState<S> x0 = drop_case::initial_state<S>();
  if (g_flight.init(params, g_table, x0, c(0.01), setup) != Status::ok ||
      g_scratch.init(params, g_table, x0, c(0.1), setup) != Status::ok)
    return 2;
  for (int n = 0; n < 2000; ++n)
    if (!g_flight.step().ok()) return 3;
  const S positions[3] = {g_flight.control_position(0), g_flight.control_position(1),
                          g_flight.control_position(2)};
  const S plan[3] = {c(1), c(0), c(0)};
  const S ground = g_flight.state()(state::z1) + c(402);
  LandingPrediction<S> p;
  const std::uint64_t t0 = chutedyn_systick_now(&g_clock);
  const Status s = predict_landing(g_scratch, g_flight.state(), ground, 10000u, p, positions, plan);
  const std::uint64_t t1 = chutedyn_systick_now(&g_clock);
  if (s != Status::ok) return 4;
  std::printf("# predict 60 s: %.0f\n", static_cast<double>(t1 - t0) * per_tick);
  std::printf("# predict steps: %u, time to go %.4f s, x1 %.4f m, y1 %.4f m\n",
              static_cast<unsigned>(p.steps), static_cast<double>(p.time_to_go_s),
              static_cast<double>(p.x1_m), static_cast<double>(p.y1_m));

  if (g_flight.init(params, g_table, x0, c(0.01), setup) != Status::ok) return 2;
  if (g_flight.command(0, c(1)) != Status::ok || g_flight.command(1, c(-0.5)) != Status::ok)
    return 2;
  constexpr int kSteps = 4000;
  const std::uint64_t u0 = chutedyn_systick_now(&g_clock);
  for (int n = 0; n < kSteps; ++n)
    if (!g_flight.step().ok()) return 3;
  const std::uint64_t u1 = chutedyn_systick_now(&g_clock);
  std::printf("# steered step mean: %.1f\n", static_cast<double>(u1 - u0) * per_tick / kSteps);
  std::printf("# sizeof steerable simulator: %u bytes\n", static_cast<unsigned>(sizeof(Sim)));
  return 0;
}
