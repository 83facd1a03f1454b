// What the port adapters' bits of a step's flags mean. The core reserves
// bits 16..31 of StepResult::flags for port adapters (core/step_flags.hpp)
// and passes them through; this header shares them out:
//   bits 16..24  the wind-sensor adapter (SensorWind, sensor_wind.hpp)
//   bits 25..31  the actuator port's adapter (actuator_port.h, in C: its
//                CHUTEDYN_ACTUATOR_FLAG_ macros have these values)
// None of them fails a step: each says what an adapter saw and did.
#ifndef CHUTEDYN_PORT_FLAGS_HPP
#define CHUTEDYN_PORT_FLAGS_HPP

#include <cstdint>

#include "chutedyn/core/step_flags.hpp"

namespace chutedyn::port {

namespace sensor_flag {
// Faults of the sample read at the start of the step.
inline constexpr std::uint32_t no_sample = 1u << 16;       // read() had nothing
inline constexpr std::uint32_t invalid = 1u << 17;         // the sensor flagged it invalid
inline constexpr std::uint32_t not_finite = 1u << 18;      // NaN or infinite component
inline constexpr std::uint32_t too_large = 1u << 19;       // magnitude above the limit
inline constexpr std::uint32_t rate_exceeded = 1u << 20;   // changed faster than allowed
inline constexpr std::uint32_t time_regressed = 1u << 21;  // timestamp went backwards
inline constexpr std::uint32_t stale = 1u << 22;           // no new sample for too long
// What the adapter did about it.
inline constexpr std::uint32_t holding_last_good = 1u << 23;  // within the hold time
inline constexpr std::uint32_t using_fallback = 1u << 24;     // hold time exceeded

inline constexpr std::uint32_t fault_mask =
    no_sample | invalid | not_finite | too_large | rate_exceeded | time_regressed | stale;
inline constexpr std::uint32_t degraded_mask = holding_last_good | using_fallback;
inline constexpr std::uint32_t mask = fault_mask | degraded_mask;
static_assert((mask & ~step_flag::port_mask) == 0u, "port bits are the core's port_mask");

// Name of one bit (for logs); "unknown" for anything else.
constexpr const char* name(std::uint32_t bit) {
  switch (bit) {
    case no_sample:
      return "sensor_no_sample";
    case invalid:
      return "sensor_invalid";
    case not_finite:
      return "sensor_not_finite";
    case too_large:
      return "sensor_too_large";
    case rate_exceeded:
      return "sensor_rate_exceeded";
    case time_regressed:
      return "sensor_time_regressed";
    case stale:
      return "sensor_stale";
    case holding_last_good:
      return "sensor_holding_last_good";
    case using_fallback:
      return "sensor_using_fallback";
    default:
      return "unknown";
  }
}
}  // namespace sensor_flag

namespace actuator_flag {
// What the actuator adapter saw in flight software's commands.
inline constexpr std::uint32_t no_command = 1u << 25;    // read() had nothing new
inline constexpr std::uint32_t not_finite = 1u << 26;    // NaN or infinity: held
inline constexpr std::uint32_t out_of_range = 1u << 27;  // outside [-1, 1]: clamped
inline constexpr std::uint32_t stale = 1u << 29;         // no new command for too long
// What it did about it.
inline constexpr std::uint32_t rate_limited = 1u << 28;    // held back by the rate limit
inline constexpr std::uint32_t fallback = 1u << 30;        // the fallback's commands
inline constexpr std::uint32_t fault_injected = 1u << 31;  // a test fault is set

inline constexpr std::uint32_t fault_mask = no_command | not_finite | out_of_range | stale;
inline constexpr std::uint32_t degraded_mask = rate_limited | fallback | fault_injected;
inline constexpr std::uint32_t mask = fault_mask | degraded_mask;
static_assert((mask & ~step_flag::port_mask) == 0u, "port bits are the core's port_mask");
static_assert((mask & sensor_flag::mask) == 0u, "the adapters' bits do not overlap");

// Name of one bit (for logs); "unknown" for anything else.
constexpr const char* name(std::uint32_t bit) {
  switch (bit) {
    case no_command:
      return "actuator_no_command";
    case not_finite:
      return "actuator_not_finite";
    case out_of_range:
      return "actuator_out_of_range";
    case rate_limited:
      return "actuator_rate_limited";
    case stale:
      return "actuator_stale";
    case fallback:
      return "actuator_fallback";
    case fault_injected:
      return "actuator_fault_injected";
    default:
      return "unknown";
  }
}
}  // namespace actuator_flag

// The step's commands came from faulty input (actuator_flag::fault_mask),
// or were not flight software's current ones as given (degraded_mask).
constexpr bool actuator_fault(std::uint32_t step_flags) {
  return (step_flags & actuator_flag::fault_mask) != 0u;
}
constexpr bool actuator_degraded(std::uint32_t step_flags) {
  return (step_flags & actuator_flag::degraded_mask) != 0u;
}

// The step's wind came from a faulty sensor reading, or was not the
// sensor's current reading (held or the fallback).
constexpr bool wind_sensor_fault(std::uint32_t step_flags) {
  return (step_flags & sensor_flag::fault_mask) != 0u;
}
constexpr bool wind_degraded(std::uint32_t step_flags) {
  return (step_flags & sensor_flag::degraded_mask) != 0u;
}

}  // namespace chutedyn::port

#endif  // CHUTEDYN_PORT_FLAGS_HPP
