// Guidance for a canopy steered by two slip channels, written as flight
// software is: it knows the canopy only through a GNSS receiver's fixes
// (position and velocity, noisy, at their own rate), the attitude and rates
// an IMU gives, and the actuators' reported positions; it predicts where
// the canopy lands with the library's predictor (a scratch simulator of its
// own, at a coarse step) and slips toward the target. No heap, no
// exceptions; every call bounded.
//
// The law (examples/guidance/README.md), once per prediction interval:
//   1. The state estimate: position and velocity from the latest fix (the
//      position carried forward at the fix's velocity to now), the body
//      velocity by the IMU's attitude, the IMU's rates.
//   2. The wind estimate: the fix's horizontal ground velocity less the
//      glide the slip commands give in still air (each channel's
//      authority, m/s at +1 along its body axis, turned to Earth axes by
//      the heading), low-pass filtered (time constant wind_time_constant_s)
//      over the fixes.
//   3. Predict the landing with the commands held (predict_landing, the
//      scratch simulator's wind the estimate).
//   4. The miss (target - predicted point) over the time to go is the
//      ground velocity still wanted; in body axes over each channel's
//      authority, times the gain, it is added to the commands (clamped to
//      [-1, 1]). Below min_time_to_go_s the commands hold.
#ifndef CHUTEDYN_EXAMPLES_GUIDANCE_SLIP_GUIDANCE_HPP
#define CHUTEDYN_EXAMPLES_GUIDANCE_SLIP_GUIDANCE_HPP

#include <cmath>
#include <cstdint>

#include "chutedyn/chutedyn.hpp"

namespace chutedyn::guidance {

template <typename S>
struct SlipGuidanceConfig {
  S target_x1_m = 0, target_y1_m = 0;          // Earth axes
  S ground_z1_m = 0;                           // z1 of the ground (down)
  int channel_x = 0, channel_y = 1;            // the slips along body x and body y
  S authority_x_m_s = 0, authority_y_m_s = 0;  // horizontal speed at +1, > 0
  S gain = S(0.8);                             // of the miss corrected per prediction, (0, 2]
  S wind_time_constant_s = S(4);               // > 0
  S min_time_to_go_s = S(2);                   // >= 0
  std::uint32_t max_prediction_steps = 3000;   // of the scratch simulator
};

template <typename S>
struct GnssFix {
  S t_s = 0;
  Vector3<S> position_m = Vector3<S>::Zero();    // of C, Earth axes
  Vector3<S> velocity_m_s = Vector3<S>::Zero();  // Earth axes
};

template <typename S>
struct ImuSample {
  S theta_rad = 0, phi_rad = 0, psi_rad = 0;
  S p_rad_s = 0, q_rad_s = 0, r_rad_s = 0;
};

// Scratch: a Simulator with control channels and a SteadyWind<S> wind
// (the guidance sets it to its estimate), initialised by the caller at the
// prediction step; this class only flies it.
template <typename S, class Scratch>
class SlipGuidance {
 public:
  static constexpr int kMaxChannels = Scratch::kControlCapacity;

  [[nodiscard]] Status init(const SlipGuidanceConfig<S>& config, Scratch& scratch) {
    const int n = scratch.control_count();
    const bool ok = scratch.initialised() && config.channel_x >= 0 && config.channel_x < n &&
                    config.channel_y >= 0 && config.channel_y < n &&
                    config.channel_x != config.channel_y && config.authority_x_m_s > S(0) &&
                    config.authority_y_m_s > S(0) && std::isfinite(config.authority_x_m_s) &&
                    std::isfinite(config.authority_y_m_s) && config.gain > S(0) &&
                    config.gain <= S(2) && config.wind_time_constant_s > S(0) &&
                    std::isfinite(config.wind_time_constant_s) && config.min_time_to_go_s >= S(0) &&
                    std::isfinite(config.target_x1_m) && std::isfinite(config.target_y1_m) &&
                    std::isfinite(config.ground_z1_m) && config.max_prediction_steps > 0u;
    if (!ok) return Status::control_channel_invalid;
    config_ = config;
    scratch_ = &scratch;
    for (int i = 0; i < kMaxChannels; ++i)
      commands_[i] = S(0);
    wind_ = Vector3<S>::Zero();
    have_fix_ = false;
    have_wind_ = false;
    predictions_ = 0;
    last_ = LandingPrediction<S>{};
    return Status::ok;
  }

  // A new fix; positions: the actuators' reported positions at the fix.
  void on_fix(const GnssFix<S>& fix, const ImuSample<S>& imu, const S* positions) {
    const Vector3<S> glide = glide_earth(imu.psi_rad, positions);
    const S wx = fix.velocity_m_s(0) - glide(0);
    const S wy = fix.velocity_m_s(1) - glide(1);
    if (!have_wind_) {
      wind_ << wx, wy, S(0);
      have_wind_ = true;
    } else {
      const S dt = fix.t_s - fix_.t_s;
      const S k = dt > S(0) ? dt / (config_.wind_time_constant_s + dt) : S(0);
      wind_(0) += k * (wx - wind_(0));
      wind_(1) += k * (wy - wind_(1));
    }
    fix_ = fix;
    have_fix_ = true;
  }

  // One prediction and correction at time t; positions: the actuators'
  // reported positions now. Status::ok (commands() updated), or the
  // predictor's status (the commands hold). Nothing before the first fix.
  [[nodiscard]] Status update(S t_s, const ImuSample<S>& imu, const S* positions) {
    if (!have_fix_) return Status::not_initialised;
    const S dt = t_s - fix_.t_s;
    StateVector<S> y;
    const EulerTrig<S> e = EulerTrig<S>::from_angles(imu.theta_rad, imu.phi_rad, imu.psi_rad);
    const Vector3<S> v_body = body_to_earth(e).transpose() * fix_.velocity_m_s;
    y << v_body(0), v_body(1), v_body(2), imu.p_rad_s, imu.q_rad_s, imu.r_rad_s, imu.theta_rad,
        imu.phi_rad, imu.psi_rad, fix_.position_m(0) + dt * fix_.velocity_m_s(0),
        fix_.position_m(1) + dt * fix_.velocity_m_s(1),
        fix_.position_m(2) + dt * fix_.velocity_m_s(2);
    scratch_->wind().velocity_earth_m_s = wind_;
    const Status s = predict_landing(*scratch_, y, config_.ground_z1_m,
                                     config_.max_prediction_steps, last_, positions, commands_);
    if (s != Status::ok) return s;
    ++predictions_;
    if (last_.time_to_go_s < config_.min_time_to_go_s) return Status::ok;
    // The ground velocity still wanted, in body axes by the heading.
    const S dvx = (config_.target_x1_m - last_.x1_m) / last_.time_to_go_s;
    const S dvy = (config_.target_y1_m - last_.y1_m) / last_.time_to_go_s;
    S sp = 0, cp = 1;
    trig::sincos(imu.psi_rad, sp, cp);
    const S along_x = cp * dvx + sp * dvy;
    const S along_y = -sp * dvx + cp * dvy;
    bool clamped = false;
    commands_[config_.channel_x] = clamp_command(
        commands_[config_.channel_x] + config_.gain * along_x / config_.authority_x_m_s, clamped);
    commands_[config_.channel_y] = clamp_command(
        commands_[config_.channel_y] + config_.gain * along_y / config_.authority_y_m_s, clamped);
    return Status::ok;
  }

  // The commands to hand the actuator port (one per scratch channel).
  const S* commands() const { return commands_; }
  const Vector3<S>& wind_estimate() const { return wind_; }
  const LandingPrediction<S>& last_prediction() const { return last_; }
  std::uint32_t predictions() const { return predictions_; }

 private:
  // The still-air glide of the slip positions, Earth axes (horizontal).
  Vector3<S> glide_earth(S psi_rad, const S* positions) const {
    const S gx = positions[config_.channel_x] * config_.authority_x_m_s;
    const S gy = positions[config_.channel_y] * config_.authority_y_m_s;
    S sp = 0, cp = 1;
    trig::sincos(psi_rad, sp, cp);
    return Vector3<S>(cp * gx - sp * gy, sp * gx + cp * gy, S(0));
  }

  SlipGuidanceConfig<S> config_{};
  Scratch* scratch_ = nullptr;
  S commands_[kMaxChannels > 0 ? kMaxChannels : 1]{};
  Vector3<S> wind_ = Vector3<S>::Zero();
  GnssFix<S> fix_{};
  bool have_fix_ = false, have_wind_ = false;
  std::uint32_t predictions_ = 0;
  LandingPrediction<S> last_{};
};

}  // namespace chutedyn::guidance

#endif  // CHUTEDYN_EXAMPLES_GUIDANCE_SLIP_GUIDANCE_HPP
