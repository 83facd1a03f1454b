// Cost of the core's operations, per scalar, from a realistic state: the
// flat circular drop after 20 s (a settled swing), restored every 1000 steps
// so the benchmark never drifts into another regime.
//
//   build/bench/chutedyn_bench "[benchmark]"
#define CATCH_CONFIG_MAIN
#define CATCH_CONFIG_ENABLE_BENCHMARKING
#include <catch2/catch.hpp>

#include <string>

#include "bench_support.hpp"

namespace {

using namespace chutedyn;

template <typename S>
struct Bench {
  Simulator<S> settled = bench::settled_reference<S>();
};

template <typename S>
void benchmarks(const char* name) {
  const Bench<S> b;
  Simulator<S> sim = b.settled;
  int n = 0;
  BENCHMARK(std::string("step (ABM4 PECE) ") + name) {
    if (++n % 1000 == 0) sim = b.settled;
    return sim.step().flags;
  };
  const Model<S>& model = b.settled.model();
  const StateVector<S> y = b.settled.state();
  StillAir<S> air;
  StateVector<S> dydt;
  Diagnostics<S> diag;
  BENCHMARK(std::string("right-hand side ") + name) {
    return model.derivatives(S(20), y, air, dydt, diag);
  };
  S alpha = 0;
  BENCHMARK(std::string("table lookup ") + name) {
    alpha += S(0.013);
    alpha = alpha > S(3) ? S(0) : alpha;
    return model.canopy().table().lookup(alpha).cn;
  };
  Simulator<S> restarted = b.settled;
  BENCHMARK(std::string("RK4 start-up step ") + name) {
    restarted = b.settled;
    REQUIRE(restarted.set_state(restarted.state()) == Status::ok);  // restarts the history
    return restarted.step().flags;
  };
}

}  // namespace

TEST_CASE("core operations", "[.][benchmark]") {
  benchmarks<float>("float");
  benchmarks<double>("double");
}
