// Step-flag bits of the library's wind models (bits 12..14 of the step's
// flags, core/step_flags.hpp). None of them fails a step: each says what a
// model did instead of returning something it should not.
#ifndef CHUTEDYN_WIND_FLAGS_HPP
#define CHUTEDYN_WIND_FLAGS_HPP

#include <cstdint>

#include "chutedyn/core/step_flags.hpp"

namespace chutedyn {

namespace wind_flag {
inline constexpr std::uint32_t profile_range_left = 1u << 12;  // altitude outside the profile
inline constexpr std::uint32_t turbulence_altitude_limited = 1u << 13;  // outside 10..1000 ft
inline constexpr std::uint32_t turbulence_airspeed_floored = 1u << 14;  // airspeed below floor
static_assert(((profile_range_left | turbulence_altitude_limited | turbulence_airspeed_floored) &
               ~step_flag::wind_model_mask) == 0u,
              "the wind models' bits are the core's wind_model_mask");

// Name of one wind_flag bit (for logs); "unknown" for anything else.
constexpr const char* name(std::uint32_t bit) {
  switch (bit) {
    case profile_range_left:
      return "profile_range_left";
    case turbulence_altitude_limited:
      return "turbulence_altitude_limited";
    case turbulence_airspeed_floored:
      return "turbulence_airspeed_floored";
    default:
      return "unknown";
  }
}
}  // namespace wind_flag

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_FLAGS_HPP
