// The core as the firmware uses it, in an object of its own, for the
// resource report (bench/target_resources.sh): its flash and RAM
// (arm-none-eabi-size) and the static stack of one step from GCC's
// -fstack-usage / -fcallgraph-info=su output. The step is behind a
// non-inlined C function so the call graph has one root.
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/sensor_wind.hpp"

using CoreSimulator =
    chutedyn::Simulator<chutedyn::Real, chutedyn::port::SensorWind<chutedyn::Real>>;
template class chutedyn::Simulator<chutedyn::Real, chutedyn::port::SensorWind<chutedyn::Real>>;

extern "C" __attribute__((noinline)) unsigned chutedyn_core_step(void* simulator) {
  return static_cast<CoreSimulator*>(simulator)->step().flags;
}
