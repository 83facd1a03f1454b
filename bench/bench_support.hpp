// What the host benchmarks share: pinning a thread to a core, percentiles
// of per-step times, and the reference case (flat circular canopy, still
// air) loaded and, for steady-state figures, settled.
#ifndef CHUTEDYN_BENCH_SUPPORT_HPP
#define CHUTEDYN_BENCH_SUPPORT_HPP

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "case_file.hpp"

namespace chutedyn::bench {

inline bool pin_to_cpu(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

struct Stats {
  double min, median, p99, p999, max;
};

inline Stats summarise(std::vector<double> ns) {
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))];
  };
  return {ns.front(), at(0.5), at(0.99), at(0.999), ns.back()};
}

// A case of examples/cases by file name.
inline host::Case load_case_file(const char* file) {
  host::Case c;
  std::string error;
  REQUIRE(host::load_case(std::string(CHUTEDYN_SOURCE_DIR) + "/examples/cases/" + file, c, error));
  return c;
}

// The reference case's table, for the program's life: the simulators
// below keep a view of it.
template <typename S>
const AeroTableData<S>& reference_table() {
  static const AeroTableData<S> table = [] {
    AeroTableData<S> t;
    REQUIRE(host::make_table<S>(load_case_file("flat-circular-still-air.json"), t) == Status::ok);
    return t;
  }();
  return table;
}

// The reference drop after 20 s (2000 steps of 0.01 s): its settled swing.
template <typename S>
Simulator<S> settled_reference() {
  const host::Case spec = load_case_file("flat-circular-still-air.json");
  const AeroTableData<S>& table = reference_table<S>();
  Simulator<S> sim;
  REQUIRE(sim.init(host::make_parameters<S>(spec), table, host::make_initial_state<S>(spec),
                   S(0.01)) == Status::ok);
  for (int i = 0; i < 2000; ++i)
    REQUIRE(sim.step().ok());
  return sim;
}

// A variant (attitude form, equations of motion) started from that settled
// state and stepped 100 times, so its history is full and its state is the
// same swing.
template <typename S, AttitudeForm Form, class Options = PaperModel>
Simulator<S, StillAir<S>, Form, Abm4, Options> settled_variant(const Simulator<S>& settled,
                                                               EquationsOfMotion eom) {
  const host::Case spec = load_case_file("flat-circular-still-air.json");
  const AeroTableData<S>& table = reference_table<S>();
  Parameters<S> p = host::make_parameters<S>(spec);
  p.equations_of_motion = eom;
  Simulator<S, StillAir<S>, Form, Abm4, Options> sim;
  REQUIRE(sim.init(p, table, host::make_initial_state<S>(spec), S(0.01), StillAir<S>(),
                   settled.time_s()) == Status::ok);
  REQUIRE(sim.set_state(settled.state()) == Status::ok);
  for (int i = 0; i < 100; ++i)
    REQUIRE(sim.step().ok());
  return sim;
}

}  // namespace chutedyn::bench

#endif  // CHUTEDYN_BENCH_SUPPORT_HPP
