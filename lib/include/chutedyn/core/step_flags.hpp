// The bits a step reports besides its status (StepResult::flags).
//
// Each right-hand-side evaluation returns bits, OR-ed over the step. The
// error bits make the step fail (the state before it is kept); the others
// say something about a step that succeeded. The word is shared out:
//   bits  0..7   errors of the core
//   bits  8..15  information from the core and its wind models (wind/flags.hpp)
//   bits 16..31  reserved for port adapters (the wind sensor's, the
//                actuators'); the port defines what they mean (port/flags.hpp)
#ifndef CHUTEDYN_CORE_STEP_FLAGS_HPP
#define CHUTEDYN_CORE_STEP_FLAGS_HPP

#include <cstdint>

#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"

namespace chutedyn {

namespace step_flag {
// Errors.
inline constexpr std::uint32_t euler_singularity = 1u << 0;  // |cos theta| below its limit
inline constexpr std::uint32_t wind_not_finite = 1u << 1;    // a wind source gave NaN or infinity
inline constexpr std::uint32_t state_not_finite = 1u << 2;  // a derivative or state NaN or infinity
inline constexpr std::uint32_t altitude_outside_atmosphere = 1u << 3;  // us1976 beyond its range
inline constexpr std::uint32_t error_mask =
    euler_singularity | wind_not_finite | state_not_finite | altitude_outside_atmosphere;

// Information.
inline constexpr std::uint32_t table_range_left = 1u << 8;     // canopy alpha beyond the last angle
inline constexpr std::uint32_t startup = 1u << 9;              // an RK4 start-up step
inline constexpr std::uint32_t history_restarted = 1u << 10;   // history cleared before the step
inline constexpr std::uint32_t wind_discontinuity = 1u << 11;  // a wind source asked for a restart
// Bits 12..14: the library's wind models (wind/flags.hpp).
inline constexpr std::uint32_t wind_model_mask = 0x7000u;
// A command given for this step was outside [-1, 1] and was clamped
// (MODEL.md section 8; control/actuators.hpp).
inline constexpr std::uint32_t control_command_clamped = 1u << 15;

// Bits 16..31: port adapters. The core passes them through and never acts
// on them (they never fail a step).
inline constexpr std::uint32_t port_first_bit = 16;
inline constexpr std::uint32_t port_mask = 0xFFFF0000u;
}  // namespace step_flag

// The status that names the cause of a failed step's error bits. The wind
// comes first: a bad wind is the cause of whatever follows from it.
constexpr Status status_from_flags(std::uint32_t flags) {
  if ((flags & step_flag::wind_not_finite) != 0u) return Status::wind_not_finite;
  if ((flags & step_flag::altitude_outside_atmosphere) != 0u)
    return Status::altitude_outside_atmosphere;
  if ((flags & step_flag::euler_singularity) != 0u) return Status::euler_singularity;
  if ((flags & step_flag::state_not_finite) != 0u) return Status::state_not_finite;
  return Status::ok;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_CORE_STEP_FLAGS_HPP
