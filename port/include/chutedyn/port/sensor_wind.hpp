// SensorWind: a wind source for the simulator that reads a wind sensor
// through the C hook (wind_sensor.h) once per step, checks every sample, and
// falls back deliberately when the sensor fails.
//
// Per step (begin_step), in this order:
//   1. read(): OK, or NO_DATA / ERROR (sensor_flag::no_sample).
//   2. A sample whose timestamp equals the last one is a repeat (nothing
//      new); an older one is sensor_flag::time_regressed and ignored.
//   3. A new sample is checked: the sensor's own valid flag (sensor_invalid),
//      NaN or infinite components (sensor_not_finite), speed above
//      max_speed_m_s (sensor_too_large), change since the last good sample
//      faster than max_rate_m_s2 (sensor_rate_exceeded, using the samples'
//      timestamps). A sample that passes becomes the last good one.
//   4. No new timestamp for longer than stale_timeout_s: sensor_stale.
//   5. The wind used: the last good sample, while it is younger than
//      hold_time_s (flagged sensor_holding_last_good whenever the sensor is
//      stale or its newest sample was rejected); after that, or before the
//      first good sample, the fallback source (sensor_using_fallback), any
//      chutedyn wind source (still air, a forecast profile, ...). Fresh good
//      data takes over again at once.
// The step therefore never receives a non-finite wind from the sensor, and
// every fault and every fallback is visible in the step's flags and in the
// counters of health().
//
// Sampling (SampleHold):
//   zero_order_hold: the value chosen at the start of the step is held
//     through all of its evaluations. A change larger than restart_jump_m_s
//     (default 0: any change) restarts the integration history
//     (step_flag::wind_discontinuity), so the Adams polynomials never
//     straddle a jump; the step after a change is then an RK4 start-up step.
//   linear_interpolation (default): the wind moves linearly from its value at
//     the start of the step to the new target over the interval between the
//     sensor's last two samples (at least one step), so it is continuous, the
//     history stays valid, and nothing restarts. The cost is a delay of one
//     sample interval.
// Time: the adapter counts time in steps (n h), so the staleness and hold
// timeouts do not depend on the sensor's clock; the now_us passed to read()
// is the simulation time in microseconds.
#ifndef CHUTEDYN_PORT_SENSOR_WIND_HPP
#define CHUTEDYN_PORT_SENSOR_WIND_HPP

#include <cmath>
#include <cstdint>

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/port/flags.hpp"
#include "chutedyn/port/wind_sensor.h"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/steady.hpp"
#include "chutedyn/wind/step_state.hpp"

namespace chutedyn::port {

enum class SampleHold : std::uint8_t { zero_order_hold, linear_interpolation };

template <typename Scalar>
struct SensorWindConfig {
  SampleHold mode = SampleHold::linear_interpolation;
  Scalar max_speed_m_s = 75;             // above: sensor_too_large
  Scalar max_rate_m_s2 = 100;            // |dv/dt| between good samples above: sensor_rate_exceeded
  Scalar stale_timeout_s = Scalar(0.5);  // no new sample for longer: sensor_stale
  Scalar hold_time_s = 2;                // last good value used this long after it arrived
  Scalar restart_jump_m_s = 0;           // zero_order_hold: restart the history on a larger change
};

// Counters since init() or reset(); flags of the last step.
struct SensorWindHealth {
  std::uint32_t last_flags = 0;
  std::uint32_t samples_accepted = 0;
  std::uint32_t no_sample = 0, invalid = 0, not_finite = 0, too_large = 0, rate_exceeded = 0,
                time_regressed = 0;
  std::uint32_t stale_steps = 0, holding_steps = 0, fallback_steps = 0;
  std::uint32_t history_restarts = 0;
};

template <typename Scalar, class Fallback = StillAir<Scalar>>
class SensorWind {
 public:
  SensorWind() = default;
  SensorWind(const chutedyn_wind_sensor& sensor, const SensorWindConfig<Scalar>& config,
             const Fallback& fallback = Fallback())
      : sensor_(sensor), config_(config), fallback_(fallback) {}

  Status validate() const {
    const SensorWindConfig<Scalar>& c = config_;
    if (sensor_.read == nullptr) return Status::sensor_missing_read;
    const bool ok = std::isfinite(c.max_speed_m_s) && c.max_speed_m_s > Scalar(0) &&
                    std::isfinite(c.max_rate_m_s2) && c.max_rate_m_s2 > Scalar(0) &&
                    std::isfinite(c.stale_timeout_s) && c.stale_timeout_s > Scalar(0) &&
                    std::isfinite(c.hold_time_s) && c.hold_time_s >= Scalar(0) &&
                    std::isfinite(c.restart_jump_m_s) && c.restart_jump_m_s >= Scalar(0);
    return ok ? wind_validate(fallback_) : Status::sensor_config_invalid;
  }

  void reset() {
    if (sensor_.reset != nullptr) sensor_.reset(sensor_.context);
    wind_reset(fallback_);
    track_.reset(Track{});
  }

  // Reads the sensor and chooses the step's wind, on a copy of the
  // adapter's state that end_step(true) keeps.
  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& context) {
    Track& w = track_.begin();
    std::uint32_t flags = 0;
    const Vector3<Scalar> position =
        context.state != nullptr
            ? Vector3<Scalar>((*context.state)(state::x1), (*context.state)(state::y1),
                              (*context.state)(state::z1))
            : Vector3<Scalar>::Zero();
    // The fallback's own per-step work (a turbulence model advances) runs
    // every step, used or not, so it is ready and the cost is constant.
    flags |= wind_begin_step(fallback_, t_s, step_s, context);
    std::uint32_t ignored = 0;
    const Vector3<Scalar> now_value = current(t_s, position, ignored);
    const bool fresh = read_and_check(t_s, step_s, flags);

    // Choose the target.
    const bool stale = w.since_new_s > config_.stale_timeout_s;
    if (stale) {
      flags |= sensor_flag::stale;
      ++w.health.stale_steps;
    }
    const bool hold = w.have_good && w.since_good_s <= config_.hold_time_s;
    Scalar ramp_s = step_s;
    if (hold) {
      if (!fresh && (stale || w.last_new_rejected || (flags & sensor_flag::fault_mask) != 0u)) {
        flags |= sensor_flag::holding_last_good;
        ++w.health.holding_steps;
      }
      if (fresh && w.have_previous_good) {
        const Scalar interval_s =
            static_cast<Scalar>(w.good_timestamp_us - w.previous_good_timestamp_us) * Scalar(1e-6);
        ramp_s = interval_s > step_s ? interval_s : step_s;
      }
    } else {
      flags |= sensor_flag::using_fallback;
      ++w.health.fallback_steps;
    }
    const bool target_changes = fresh || (hold == w.to_is_fallback);
    if (target_changes) {
      w.from = now_value;
      w.to = w.good;
      w.to_is_fallback = !hold;
      w.ramp_start_s = t_s;
      w.ramp_inv_s = Scalar(1) / ramp_s;
    }
    if (config_.mode == SampleHold::zero_order_hold) {
      // Held at the target from the start of the step: a jump restarts.
      w.ramp_inv_s = 0;
      const Vector3<Scalar> next_value = current(t_s, position, ignored);
      if ((next_value - now_value).norm() > config_.restart_jump_m_s) {
        flags |= step_flag::wind_discontinuity;
        ++w.health.history_restarts;
      }
    }
    w.health.last_flags = flags;
    return flags;
  }

  // A failed step keeps nothing of its begin_step: not the sample it read
  // (the sensor's own read is hardware and is not undone; a step tried
  // again reads again), not its counters, not its ramp.
  void end_step(bool step_succeeded) {
    wind_end_step(fallback_, step_succeeded);
    track_.end(step_succeeded);
  }

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& position,
                             std::uint32_t& flags) const {
    return current(t_s, position, flags);
  }
  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& position) const {
    std::uint32_t flags = 0;
    return current(t_s, position, flags);
  }

  // The adapter's state (hold, interpolation, health counters) and its
  // fallback's, for snapshots (snapshot.hpp). The sensor behind the hook is
  // hardware: its own state is not part of the snapshot.
  template <class Archive>
  void serialize_state(Archive& a) {
    Track& k = track_.kept();
    SensorWindHealth& h = k.health;
    a(h.last_flags);
    a(h.samples_accepted);
    a(h.no_sample);
    a(h.invalid);
    a(h.not_finite);
    a(h.too_large);
    a(h.rate_exceeded);
    a(h.time_regressed);
    a(h.stale_steps);
    a(h.holding_steps);
    a(h.fallback_steps);
    a(h.history_restarts);
    a(k.have_timestamp);
    a(k.have_good);
    a(k.have_previous_good);
    a(k.last_new_rejected);
    a(k.last_timestamp_us);
    a(k.good_timestamp_us);
    a(k.previous_good_timestamp_us);
    a(k.since_new_s);
    a(k.since_good_s);
    a(k.good);
    a(k.from);
    a(k.to);
    a(k.to_is_fallback);
    a(k.ramp_start_s);
    a(k.ramp_inv_s);
    wind_serialize_state(fallback_, a);
    if constexpr (Archive::loading) track_.loaded();  // a restore: the state in use too
  }

  // What configures the adapter, for the snapshot fingerprint: the limits,
  // the sampling and the fallback's own configuration. The sensor behind
  // the hook is hardware (its addresses differ from run to run): not in it.
  template <class Archive>
  void configuration(Archive& a) const {
    a(config_.mode);
    a(config_.max_speed_m_s);
    a(config_.max_rate_m_s2);
    a(config_.stale_timeout_s);
    a(config_.hold_time_s);
    a(config_.restart_jump_m_s);
    wind_configuration(fallback_, a);
  }

  // The counters of the steps that succeeded.
  const SensorWindHealth& health() const { return track_.kept().health; }
  const SensorWindConfig<Scalar>& config() const { return config_; }
  Fallback& fallback() { return fallback_; }

 private:
  // The wind at (t, position) under the current target and ramp.
  Vector3<Scalar> current(Scalar t_s, const Vector3<Scalar>& position, std::uint32_t& flags) const {
    const Track& w = track_.working();
    const Vector3<Scalar> target =
        w.to_is_fallback ? wind_at(fallback_, t_s, position, flags) : w.to;
    if (config_.mode == SampleHold::zero_order_hold) {
      return w.to_is_fallback ? target : w.to;
    }
    Scalar f = (t_s - w.ramp_start_s) * w.ramp_inv_s;
    f = (w.ramp_inv_s == Scalar(0) || f > Scalar(1)) ? Scalar(1) : (f < Scalar(0) ? Scalar(0) : f);
    return w.from + f * (target - w.from);
  }

  // Reads the sensor and checks a new sample; true if one was accepted.
  bool read_and_check(Scalar t_s, Scalar step_s, std::uint32_t& flags) {
    Track& w = track_.working();
    w.since_new_s += step_s;
    w.since_good_s += step_s;
    chutedyn_wind_sample s{};
    // Simulation time in microseconds (as precise as t itself).
    const Scalar now_us = t_s * Scalar(1e6);
    const std::uint64_t now =
        now_us > Scalar(0) ? static_cast<std::uint64_t>(now_us + Scalar(0.5)) : 0u;
    const chutedyn_wind_read_result r = sensor_.read(sensor_.context, now, &s);
    if (r != CHUTEDYN_WIND_READ_OK) {
      flags |= sensor_flag::no_sample;
      ++w.health.no_sample;
      return false;
    }
    if (w.have_timestamp && s.timestamp_us == w.last_timestamp_us) return false;  // a repeat
    if (w.have_timestamp && s.timestamp_us < w.last_timestamp_us) {
      flags |= sensor_flag::time_regressed;
      ++w.health.time_regressed;
      return false;
    }
    w.have_timestamp = true;
    w.last_timestamp_us = s.timestamp_us;
    w.since_new_s = 0;
    const Vector3<Scalar> v(static_cast<Scalar>(s.velocity_earth_m_s[0]),
                            static_cast<Scalar>(s.velocity_earth_m_s[1]),
                            static_cast<Scalar>(s.velocity_earth_m_s[2]));
    std::uint32_t fault = 0;
    if (s.valid == 0u) {
      fault = sensor_flag::invalid;
      ++w.health.invalid;
    } else if (!std::isfinite(v.sum())) {
      fault = sensor_flag::not_finite;
      ++w.health.not_finite;
    } else if (v.norm() > config_.max_speed_m_s) {
      fault = sensor_flag::too_large;
      ++w.health.too_large;
    } else if (w.have_good) {
      const Scalar dt_s = static_cast<Scalar>(s.timestamp_us - w.good_timestamp_us) * Scalar(1e-6);
      if ((v - w.good).norm() > config_.max_rate_m_s2 * dt_s) {
        fault = sensor_flag::rate_exceeded;
        ++w.health.rate_exceeded;
      }
    }
    flags |= fault;
    w.last_new_rejected = fault != 0u;
    if (fault != 0u) return false;
    w.have_previous_good = w.have_good;
    w.previous_good_timestamp_us = w.good_timestamp_us;
    w.good = v;
    w.good_timestamp_us = s.timestamp_us;
    w.have_good = true;
    w.since_good_s = 0;
    ++w.health.samples_accepted;
    return true;
  }

  // What the adapter has seen and chosen: its counters, the last good
  // sample, the ramp.
  struct Track {
    SensorWindHealth health{};
    bool have_timestamp = false, have_good = false, have_previous_good = false,
         last_new_rejected = false;
    std::uint64_t last_timestamp_us = 0, good_timestamp_us = 0, previous_good_timestamp_us = 0;
    Scalar since_new_s = 0, since_good_s = 0;
    Vector3<Scalar> good = Vector3<Scalar>::Zero();
    Vector3<Scalar> from = Vector3<Scalar>::Zero();
    Vector3<Scalar> to = Vector3<Scalar>::Zero();
    bool to_is_fallback = true;
    Scalar ramp_start_s = 0, ramp_inv_s = 0;
  };

  chutedyn_wind_sensor sensor_{nullptr, nullptr, nullptr};
  SensorWindConfig<Scalar> config_{};
  Fallback fallback_{};
  StepState<Track> track_;
};

}  // namespace chutedyn::port

#endif  // CHUTEDYN_PORT_SENSOR_WIND_HPP
