// Wind sources: the air's velocity in Earth axes as a function of time and
// Earth position (the paper's WIND, MODEL.md section 6), and the contract
// every source follows.
//
// A wind source is any type W with
//   Vector3<S> operator()(S t_s, const Vector3<S>& position_earth_m) const;
// or, for a source that reports per-evaluation flags (a profile left its
// altitude range, say),
//   Vector3<S> operator()(S t_s, const Vector3<S>& position_earth_m,
//                         std::uint32_t& flags) const;
// and optionally
//   Status validate() const;                   checked by Simulator::init
//   void reset();                              called by init() and reset()
//   std::uint32_t begin_step(S t_s, S step_s, const WindStepContext<S>& c);
//                                              called once before each step
// begin_step lets a source advance a random process or sample a sensor once
// per step and hold (or interpolate) the value through the step's
// evaluations; the step_flag bits it returns are reported in the step's
// flags, and step_flag::wind_discontinuity restarts the integration history
// before the step (so a jump in the wind does not enter the Adams
// polynomials). Sources are held by value and called statically: no virtual
// dispatch in the step.
#ifndef CHUTEDYN_WIND_HPP
#define CHUTEDYN_WIND_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "chutedyn/status.hpp"
#include "chutedyn/types.hpp"

namespace chutedyn {

// What a source learns at the start of a step, for models that depend on the
// vehicle (turbulence scale lengths depend on altitude, time constants on
// airspeed).
template <typename Scalar>
struct WindStepContext {
  const StateVector<Scalar>* state = nullptr;  // state at the start of the step
  Scalar airspeed_m_s = 0;  // canopy airspeed at the start of the step (last evaluation)
};

// Bits 16..31 of the step flags belong to wind sources. None of them fails a
// step: the core never receives a non-finite wind from the sources below, and
// these bits say what the source did instead.
namespace wind_flag {
// Models (lib/)
inline constexpr std::uint32_t profile_range_left = 1u << 16;  // altitude outside the profile
inline constexpr std::uint32_t turbulence_altitude_limited = 1u << 17;  // outside 10..1000 ft
inline constexpr std::uint32_t turbulence_airspeed_floored = 1u << 18;  // airspeed below floor
// Sensor adapter (port/): faults of the sample read at the start of the step
inline constexpr std::uint32_t sensor_no_sample = 1u << 20;       // read() had nothing
inline constexpr std::uint32_t sensor_invalid = 1u << 21;         // sensor flagged it invalid
inline constexpr std::uint32_t sensor_not_finite = 1u << 22;      // NaN or infinite component
inline constexpr std::uint32_t sensor_too_large = 1u << 23;       // magnitude above the limit
inline constexpr std::uint32_t sensor_rate_exceeded = 1u << 24;   // changed faster than allowed
inline constexpr std::uint32_t sensor_time_regressed = 1u << 25;  // timestamp went backwards
inline constexpr std::uint32_t sensor_stale = 1u << 26;           // no new sample for too long
// ... and what the adapter did about it
inline constexpr std::uint32_t sensor_holding_last_good = 1u << 28;  // within the hold time
inline constexpr std::uint32_t sensor_using_fallback = 1u << 29;     // hold time exceeded

inline constexpr std::uint32_t sensor_fault_mask =
    sensor_no_sample | sensor_invalid | sensor_not_finite | sensor_too_large |
    sensor_rate_exceeded | sensor_time_regressed | sensor_stale;
inline constexpr std::uint32_t sensor_degraded_mask =
    sensor_holding_last_good | sensor_using_fallback;

// Name of one wind_flag bit (for logs); "unknown" for anything else.
constexpr const char* name(std::uint32_t bit) {
  switch (bit) {
    case profile_range_left:
      return "profile_range_left";
    case turbulence_altitude_limited:
      return "turbulence_altitude_limited";
    case turbulence_airspeed_floored:
      return "turbulence_airspeed_floored";
    case sensor_no_sample:
      return "sensor_no_sample";
    case sensor_invalid:
      return "sensor_invalid";
    case sensor_not_finite:
      return "sensor_not_finite";
    case sensor_too_large:
      return "sensor_too_large";
    case sensor_rate_exceeded:
      return "sensor_rate_exceeded";
    case sensor_time_regressed:
      return "sensor_time_regressed";
    case sensor_stale:
      return "sensor_stale";
    case sensor_holding_last_good:
      return "sensor_holding_last_good";
    case sensor_using_fallback:
      return "sensor_using_fallback";
    default:
      return "unknown";
  }
}
}  // namespace wind_flag

template <typename Scalar>
struct StillAir {
  Vector3<Scalar> operator()(Scalar /*t_s*/, const Vector3<Scalar>& /*position*/) const {
    return Vector3<Scalar>::Zero();
  }
};

template <typename Scalar>
struct SteadyWind {
  Vector3<Scalar> velocity_earth_m_s = Vector3<Scalar>::Zero();

  Vector3<Scalar> operator()(Scalar /*t_s*/, const Vector3<Scalar>& /*position*/) const {
    return velocity_earth_m_s;
  }
  Status validate() const {
    return std::isfinite(velocity_earth_m_s.sum()) ? Status::ok : Status::wind_parameter_invalid;
  }
};

namespace detail {
template <class W, class Scalar, class = void>
struct has_begin_step : std::false_type {};
template <class W, class Scalar>
struct has_begin_step<W, Scalar,
                      std::void_t<decltype(std::declval<W&>().begin_step(
                          Scalar(), Scalar(), std::declval<const WindStepContext<Scalar>&>()))>>
    : std::true_type {};

template <class W, class = void>
struct has_validate : std::false_type {};
template <class W>
struct has_validate<W, std::void_t<decltype(std::declval<const W&>().validate())>>
    : std::true_type {};

template <class W, class = void>
struct has_reset : std::false_type {};
template <class W>
struct has_reset<W, std::void_t<decltype(std::declval<W&>().reset())>> : std::true_type {};

template <class W, class Scalar, class = void>
struct has_flagged_call : std::false_type {};
template <class W, class Scalar>
struct has_flagged_call<
    W, Scalar,
    std::void_t<decltype(std::declval<const W&>()(Scalar(), std::declval<const Vector3<Scalar>&>(),
                                                  std::declval<std::uint32_t&>()))>>
    : std::true_type {};
}  // namespace detail

// The air velocity from any source; its flags, if it has any, are OR-ed in.
template <class Wind, typename Scalar>
Vector3<Scalar> wind_at(const Wind& wind, Scalar t_s, const Vector3<Scalar>& position,
                        std::uint32_t& flags) {
  if constexpr (detail::has_flagged_call<Wind, Scalar>::value) {
    return wind(t_s, position, flags);
  } else {
    (void)flags;
    return wind(t_s, position);
  }
}

// Calls the optional hooks when the source has them.
template <class Wind, typename Scalar>
std::uint32_t wind_begin_step(Wind& wind, Scalar t_s, Scalar step_s,
                              const WindStepContext<Scalar>& context) {
  if constexpr (detail::has_begin_step<Wind, Scalar>::value) {
    return static_cast<std::uint32_t>(wind.begin_step(t_s, step_s, context));
  } else {
    (void)wind;
    (void)t_s;
    (void)step_s;
    (void)context;
    return 0u;
  }
}

template <class Wind>
Status wind_validate(const Wind& wind) {
  if constexpr (detail::has_validate<Wind>::value) {
    return wind.validate();
  } else {
    (void)wind;
    return Status::ok;
  }
}

template <class Wind>
void wind_reset(Wind& wind) {
  if constexpr (detail::has_reset<Wind>::value) {
    wind.reset();
  } else {
    (void)wind;
  }
}

}  // namespace chutedyn

#endif  // CHUTEDYN_WIND_HPP
