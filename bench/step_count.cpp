// A fixed amount of work for instruction counting: initialise the reference
// case and take N steps. bench/callgrind_counts.sh runs it under valgrind's
// callgrind for two values of N; the difference of the totals divided by the
// difference of N is the cost of one step, start-up and exit cancelling out.
//
//   chutedyn_step_count float|double STEPS typical|worst|steered
// typical: the flat circular reference drop (its settled swing after the
// first 2000 steps); worst: the stable canopy's symmetric descent with a
// 1e-6 rad lateral start decaying toward subnormals (as bench/jitter.cpp);
// steered: the steerable case's canopy (examples/cases/
// aeroconical-steerable.json, three channels, two with a lag) with both
// slip channels deflected from the start, a simulator with room for 4
// (only in chutedyn_step_count_steered, built with
// CHUTEDYN_STEP_COUNT_STEERED: bench/CMakeLists.txt says why);
// predict (same binary): STEPS landing predictions of 60 s of descent from
// the steerable case's state at 20 s, scratch step 0.1 s, a slip planned
// (guidance/landing_predictor.hpp); run it for two counts by hand.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "case_file.hpp"

namespace {

using namespace chutedyn;

template <class Sim>
int fly(Sim& sim, long steps) {
  using S = typename Sim::State::Scalar;
  std::uint32_t flags = 0;
  for (long i = 0; i < steps; ++i) {
    const StepResult<S> r = sim.step();
    if (!r.ok()) return 3;
    flags |= r.flags;
  }
  std::printf("%ld steps, flags %#x, z1 %.6g\n", steps, static_cast<unsigned>(flags),
              static_cast<double>(sim.state()(state::z1)));
  return 0;
}

template <typename S>
int run(long steps, bool worst, bool steered, bool predict) {
  host::Case c;
  std::string error;
  const std::string file = steered ? "aeroconical-steerable.json"
                           : worst ? "aeroconical-still-air.json"
                                   : "flat-circular-still-air.json";
  if (!host::load_case(std::string(CHUTEDYN_SOURCE_DIR) + "/examples/cases/" + file, c, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  AeroTableData<S> table;
  if (host::make_table<S>(c, table) != Status::ok) return 2;
  InitialState<S> x0 = host::make_initial_state<S>(c);
  if (worst) {
    x0 = InitialState<S>{};
    x0.w_m_s = S(7.2);
    x0.theta_rad = S(1e-6);
    x0.phi_rad = S(1e-6);
  }
#if defined(CHUTEDYN_STEP_COUNT_STEERED)
  if (!steered) return 2;
  if (predict) {
    using Sim = Simulator<S, StillAir<S>, AttitudeForm::euler, Abm4, Steerable<PaperModel, 4>>;
    typename Sim::ControlSetupType setup;
    const auto all = host::make_controls<S>(c);
    setup.count = all.count;
    for (int i = 0; i < all.count; ++i)
      setup.channel[i] = all.channel[i];
    Sim flight, scratch;
    if (flight.init(host::make_parameters<S>(c), table, x0, S(0.01), setup) != Status::ok ||
        scratch.init(host::make_parameters<S>(c), table, x0, S(0.1), setup) != Status::ok)
      return 2;
    for (int n = 0; n < 2000; ++n)
      if (!flight.step().ok()) return 3;
    const S positions[3] = {flight.control_position(0), flight.control_position(1),
                            flight.control_position(2)};
    const S plan[3] = {S(1), S(0), S(0)};
    // The ground 60 s of descent below (6.7 m/s).
    const S ground = flight.state()(state::z1) + S(402);
    LandingPrediction<S> p;
    for (long i = 0; i < steps; ++i)
      if (predict_landing(scratch, flight.state(), ground, 10000u, p, positions, plan) !=
          Status::ok)
        return 3;
    std::printf("%ld predictions, %u steps, %.6g s to go\n", steps, p.steps,
                static_cast<double>(p.time_to_go_s));
    return 0;
  }
  {
    Simulator<S, StillAir<S>, AttitudeForm::euler, Abm4, Steerable<PaperModel, 4>> sim;
    typename decltype(sim)::ControlSetupType setup;
    const auto all = host::make_controls<S>(c);
    setup.count = all.count;
    for (int i = 0; i < all.count; ++i)
      setup.channel[i] = all.channel[i];
    if (sim.init(host::make_parameters<S>(c), table, x0, S(0.01), setup) != Status::ok) return 2;
    if (sim.command(0, S(1)) != Status::ok || sim.command(1, S(-0.5)) != Status::ok) return 2;
    return fly(sim, steps);
  }
#else
  (void)predict;
  if (steered) return 2;
  Simulator<S> sim;
  if (sim.init(host::make_parameters<S>(c), table, x0, S(0.01)) != Status::ok) return 2;
  return fly(sim, steps);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr,
                 "usage: chutedyn_step_count float|double STEPS typical|worst|steered|predict\n");
    return 2;
  }
  const long steps = std::atol(argv[2]);
  const bool worst = std::strcmp(argv[3], "worst") == 0;
  const bool predict = std::strcmp(argv[3], "predict") == 0;
  const bool steered = predict || std::strcmp(argv[3], "steered") == 0;
  return std::strcmp(argv[1], "float") == 0 ? run<float>(steps, worst, steered, predict)
                                            : run<double>(steps, worst, steered, predict);
}
