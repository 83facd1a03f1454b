// A fixed amount of work for instruction counting: initialise the reference
// case and take N steps. bench/callgrind_counts.sh runs it under valgrind's
// callgrind for two values of N; the difference of the totals divided by the
// difference of N is the cost of one step, start-up and exit cancelling out.
//
//   chutedyn_step_count float|double STEPS typical|worst
// typical: the flat circular reference drop (its settled swing after the
// first 2000 steps); worst: the stable canopy's symmetric descent with a
// 1e-6 rad lateral start decaying toward subnormals (as bench/jitter.cpp).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "case_file.hpp"

namespace {

using namespace chutedyn;

template <typename S>
int run(long steps, bool worst) {
  host::Case c;
  std::string error;
  const std::string file = worst ? "aeroconical-still-air.json" : "flat-circular-still-air.json";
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
  Simulator<S> sim;
  if (sim.init(host::make_parameters<S>(c), table, x0, S(0.01)) != Status::ok) return 2;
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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: chutedyn_step_count float|double STEPS typical|worst\n");
    return 2;
  }
  const long steps = std::atol(argv[2]);
  const bool worst = std::strcmp(argv[3], "worst") == 0;
  return std::strcmp(argv[1], "float") == 0 ? run<float>(steps, worst) : run<double>(steps, worst);
}
