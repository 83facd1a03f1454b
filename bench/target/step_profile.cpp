// Where a step's instructions go on the emulated Cortex-M: flies the
// reference drop in still air for 20 s (settled in its swing), then takes
// kProfiledSteps steps between two marker calls. bench/target_profile.sh
// runs it under QEMU with one instruction per translation block, keeps the
// program counters between the markers and attributes them to functions
// and source lines (addr2line), per step.
#include <cstdio>

#include "case_structs.hpp"
#include "chutedyn/chutedyn.hpp"

namespace {

using S = chutedyn::Real;

chutedyn::Simulator<S> g_sim;
chutedyn::AeroTableData<S> g_table;

}  // namespace

// The markers: their addresses bound the profiled window in the trace.
extern "C" __attribute__((noinline, used)) void chutedyn_profile_begin() {
  __asm__ volatile("" ::: "memory");
}
extern "C" __attribute__((noinline, used)) void chutedyn_profile_end() {
  __asm__ volatile("" ::: "memory");
}

constexpr int kProfiledSteps = 50;

int main() {
  using namespace chutedyn;
  if (drop_case::aero_table(g_table) != Status::ok) return 2;
  if (g_sim.init(drop_case::parameters<S>(), g_table, drop_case::initial_state<S>(),
                 static_cast<S>(drop_case::step_s)) != Status::ok)
    return 2;
  const long settle = static_cast<long>(20.0 / drop_case::step_s + 0.5);
  for (long n = 0; n < settle; ++n)
    if (!g_sim.step().ok()) return 3;
  chutedyn_profile_begin();
  for (int n = 0; n < kProfiledSteps; ++n)
    if (!g_sim.step().ok()) return 3;
  chutedyn_profile_end();
  std::printf("# profiled steps: %d\n", kProfiledSteps);
  return 0;
}
