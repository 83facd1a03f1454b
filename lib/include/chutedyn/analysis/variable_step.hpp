// The paper's variable-step mode (ADSBH), for offline runs: after every ABM4
// step the Milne estimate is compared with a tolerance; above it the step is
// rejected and halved, far below it the step is doubled.
//
// Steps are always max_step / 2^k, and time is kept as an integer count of
// the smallest allowed step, so every multiple of max_step (the output
// interval) is reached exactly and time never drifts. Halving re-spaces the
// Adams history by cubic interpolation; doubling takes every other point of
// a seven-point history, so neither needs a restart. A step rejected during
// the RK4 start-up restarts the start-up at half the step.
#ifndef CHUTEDYN_ANALYSIS_VARIABLE_STEP_HPP
#define CHUTEDYN_ANALYSIS_VARIABLE_STEP_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/control/channels.hpp"
#include "chutedyn/core/state.hpp"
#include "chutedyn/core/state_limits.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/integrate/abm4.hpp"
#include "chutedyn/integrate/stepper.hpp"
#include "chutedyn/sim/simulator.hpp"

namespace chutedyn {

template <typename Scalar>
struct VariableStepOptions {
  Scalar max_step_s = Scalar(0.1);       // largest step; targets are multiples of it
  Scalar initial_step_s = Scalar(0.01);  // rounded down to max_step / 2^k
  int max_halvings = 20;                 // smallest step is max_step / 2^max_halvings
  // A step is accepted when, for every component,
  // estimate <= absolute_tolerance + relative_tolerance * |y|.
  Scalar absolute_tolerance = Scalar(1e-6);
  Scalar relative_tolerance = Scalar(0);
  // Doubled when the largest estimate/allowed ratio is below this (4th order:
  // doubling the step multiplies the local error by about 32).
  Scalar doubling_ratio = Scalar(1) / Scalar(64);
};

struct VariableStepStatistics {
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  std::uint64_t halvings = 0;
  std::uint64_t doublings = 0;
};

namespace detail {
template <typename Derived, typename Scalar>
inline Scalar tolerance_ratio(const Eigen::MatrixBase<Derived>& estimate,
                              const Eigen::MatrixBase<Derived>& y,
                              const VariableStepOptions<Scalar>& o) {
  Scalar worst = 0;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const Scalar allowed = o.absolute_tolerance + o.relative_tolerance * std::abs(y(i));
    const Scalar ratio = estimate(i) / allowed;
    worst = ratio > worst ? ratio : worst;
  }
  return worst;
}
}  // namespace detail

// Re-spaces an ABM4 history from h to h/2 by cubic interpolation of the
// last four derivatives (fourth-order, like the method). Needs 4 entries.
template <typename Scalar, int N, int H>
bool halve_history(Abm4Stepper<Scalar, N, H>& stepper) {
  auto& h = stepper.history();
  if (h.size() < 4) return false;
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  const Vector f0 = h.f(0), f1 = h.f(1), f2 = h.f(2), f3 = h.f(3);
  h.f(1) = (Scalar(5) * f0 + Scalar(15) * f1 - Scalar(5) * f2 + f3) / Scalar(16);  // t - h/2
  h.f(2) = f1;                                                                     // t - h
  h.f(3) = (-f0 + Scalar(9) * f1 + Scalar(9) * f2 - f3) / Scalar(16);              // t - 3h/2
  h.truncate(4);
  stepper.forget_estimate();
  return true;
}

// Re-spaces an ABM4 history from h to 2h by taking every other point.
// Needs 7 entries.
template <typename Scalar, int N, int H>
bool double_history(Abm4Stepper<Scalar, N, H>& stepper) {
  static_assert(H >= 7, "doubling takes every other of seven derivatives");
  auto& h = stepper.history();
  if (h.size() < 7) return false;
  h.f(1) = h.f(2);
  h.f(2) = h.f(4);
  h.f(3) = h.f(6);
  h.truncate(4);
  stepper.forget_estimate();
  return true;
}

// Generic driver over any System (integrate/stepper.hpp) of dimension N.
template <typename Scalar, int N>
class VariableStepIntegrator {
 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  // Seven derivatives, so that doubling the step can take every other point.
  using Stepper = Abm4Stepper<Scalar, N, 7>;
  using Point = typename Stepper::Point;

  Status init(const VariableStepOptions<Scalar>& options, Scalar t0_s, const Vector& y0) {
    initialised_ = false;
    const auto& o = options;
    const bool tol_ok = std::isfinite(o.absolute_tolerance) &&
                        std::isfinite(o.relative_tolerance) && o.absolute_tolerance >= Scalar(0) &&
                        o.relative_tolerance >= Scalar(0) &&
                        (o.absolute_tolerance > Scalar(0) || o.relative_tolerance > Scalar(0)) &&
                        std::isfinite(o.doubling_ratio) && o.doubling_ratio > Scalar(0) &&
                        o.doubling_ratio < Scalar(1);
    if (!tol_ok) return Status::tolerance_invalid;
    if (!(std::isfinite(o.max_step_s) && o.max_step_s > Scalar(0) && o.max_halvings >= 0 &&
          o.max_halvings <= 40 && std::isfinite(o.initial_step_s) && o.initial_step_s > Scalar(0)))
      return Status::step_size_invalid;
    if (!std::isfinite(y0.sum())) return Status::initial_state_not_finite;
    const Status start = check_start_time(t0_s, o.initial_step_s);
    if (start != Status::ok) return start;
    options_ = o;
    max_level_ = o.max_halvings;
    min_step_ = std::ldexp(o.max_step_s, -max_level_);
    level_ = max_level_;
    while (level_ > 0 && std::ldexp(min_step_, level_) > o.initial_step_s)
      --level_;
    t0_ = t0_s;
    ticks_ = 0;
    point_ = Point{};
    point_.y = y0;
    error_.setZero();
    stepper_.restart();
    stats_ = VariableStepStatistics{};
    initialised_ = true;
    return Status::ok;
  }

  // Steps until time t_target, which must be t0 + k * max_step, k >= current.
  template <class System>
  Status advance_to(System& sys, Scalar t_target_s) {
    if (!initialised_) return Status::not_initialised;
    const Scalar k_real = (t_target_s - t0_) / options_.max_step_s;
    const Scalar k_round = std::round(k_real);
    if (!(std::isfinite(k_real) && std::abs(k_real - k_round) <= Scalar(1e-4) &&
          k_round >= Scalar(0)))
      return Status::time_not_on_grid;
    const std::uint64_t target = static_cast<std::uint64_t>(k_round) << max_level_;
    if (target < ticks_) return Status::time_not_on_grid;
    while (ticks_ < target) {
      const Status s = attempt(sys);
      if (s != Status::ok) return s;
    }
    return Status::ok;
  }

  Scalar time_s() const { return t0_ + static_cast<Scalar>(ticks_) * min_step_; }
  // The next step starts the history again (after a discontinuity).
  void restart_history() { stepper_.restart(); }
  Scalar current_step_s() const { return std::ldexp(min_step_, level_); }
  const Vector& state() const { return point_.y; }
  const Vector& error_estimate() const { return error_; }
  const VariableStepStatistics& statistics() const { return stats_; }
  // Flags of the last accepted step.
  std::uint32_t last_flags() const { return last_flags_; }

 private:
  template <class System>
  Status attempt(System& sys) {
    const std::uint64_t step_ticks = std::uint64_t{1} << level_;
    const Scalar h = std::ldexp(min_step_, level_);
    const Scalar t = time_s();
    Point point = point_;
    Vector err = Vector::Zero();
    Stepper trial = stepper_;
    const std::uint32_t flags = step_in_place(trial, sys, t, h, point, err);
    const Status s = status_from_flags(flags);
    if (s != Status::ok) return s;
    const Scalar ratio = detail::tolerance_ratio(err, point.y, options_);
    if (!(ratio <= Scalar(1))) {
      ++stats_.rejected;
      if (level_ == 0) return Status::step_size_underflow;
      --level_;
      ++stats_.halvings;
      if (!halve_history(stepper_)) stepper_.restart();  // during start-up
      return Status::ok;
    }
    stepper_ = trial;
    point_ = point;
    error_ = err;
    ticks_ += step_ticks;
    last_flags_ = flags;
    ++stats_.accepted;
    const bool aligned = (ticks_ % (2 * step_ticks)) == 0;
    if (ratio < options_.doubling_ratio && level_ < max_level_ && aligned &&
        double_history(stepper_)) {
      ++level_;
      ++stats_.doublings;
    }
    return Status::ok;
  }

  VariableStepOptions<Scalar> options_{};
  Stepper stepper_{};
  Point point_{};
  Vector error_ = Vector::Zero();
  VariableStepStatistics stats_{};
  Scalar t0_ = 0;
  Scalar min_step_ = 0;
  std::uint64_t ticks_ = 0;
  int level_ = 0;
  int max_level_ = 0;
  std::uint32_t last_flags_ = 0;
  bool initialised_ = false;
};

// The drop model in variable-step mode. With Steerable model options it
// has control channels (MODEL.md section 8): a command takes effect at the
// current time (a step boundary: advance_to's targets are), and between
// commands every evaluation reads the positions in closed form from the
// last command's time.
template <typename Scalar, class Wind = StillAir<Scalar>, class ModelOptions = PaperModel>
class VariableStepSimulator {
  static constexpr int kControls = control_capacity_v<ModelOptions>;
  static constexpr int kRoom = kControls > 0 ? kControls : 1;
  // Rejected steps are repeated, so the wind must be a pure function of time
  // and position: a source that samples a sensor per step belongs in the
  // fixed-step Simulator.
  static_assert(!detail::has_begin_step<Wind, Scalar>::value,
                "VariableStepSimulator needs a wind source without begin_step()");

 public:
  using State = StateVector<Scalar>;
  using ControlSetupType = ControlSetup<Scalar, kRoom>;

  // AeroData: the single-angle AeroTableData or the two-angle AeroGrid,
  // both views: the table (or the grid's arrays) must outlive the
  // simulator unchanged.
  template <class AeroData>
  Status init(const Parameters<Scalar>& params, const AeroData& table,
              const InitialState<Scalar>& initial, const VariableStepOptions<Scalar>& options,
              const Wind& wind = Wind(), Scalar t0_s = Scalar(0)) {
    return init(params, table, initial, options, ControlSetupType{}, wind, t0_s);
  }
  // With control channels (at most the model's room; none without it).
  template <class AeroData>
  Status init(const Parameters<Scalar>& params, const AeroData& table,
              const InitialState<Scalar>& initial, const VariableStepOptions<Scalar>& options,
              const ControlSetupType& controls, const Wind& wind = Wind(),
              Scalar t0_s = Scalar(0)) {
    initialised_ = false;
    Status s = model_.init(params, table);
    if (s != Status::ok) return s;
    if (kControls == 0 && controls.count != 0) return Status::control_channel_count_invalid;
    s = actuators_.init(controls, params.canopy.nominal_diameter_m,
                        params.canopy.apex_to_centroid_m, options.max_step_s);
    if (s != Status::ok) return s;
    actuator_state_ = actuators_.initial_state();
    command_time_s_ = t0_s;
    command_clamped_ = false;
    s = wind_validate(wind);
    if (s != Status::ok) return s;
    wind_ = wind;
    s = check_state(initial.to_vector());
    if (s != Status::ok) return s;
    s = integrator_.init(options, t0_s, initial.to_vector());
    if (s != Status::ok) return s;
    cos_sign_ = detail::cos_theta_sign(integrator_.state());
    // The outputs at t0, and the checks a first evaluation makes.
    State dydt;
    auto sys = system();
    s = status_from_flags(sys(t0_s, integrator_.state(), dydt));
    if (s != Status::ok) return s;
    initialised_ = true;
    return Status::ok;
  }
  // A temporary table would not outlive the simulator.
  Status init(const Parameters<Scalar>& params, const AeroTableData<Scalar>&& table,
              const InitialState<Scalar>& initial, const VariableStepOptions<Scalar>& options,
              const Wind& wind = Wind(), Scalar t0_s = Scalar(0)) = delete;

  // The command of a channel from the current time on (as the fixed-step
  // simulator's: outside [-1, 1] clamped, and last_command_clamped() says
  // so; NaN or infinity refused, the previous command kept). A new command
  // on a channel without lag is a jump: the history restarts.
  Status command(int channel, Scalar value) {
    if (!initialised_) return Status::not_initialised;
    if (channel < 0 || channel >= actuators_.count()) return Status::control_channel_invalid;
    if (!std::isfinite(value)) return Status::control_command_not_finite;
    const Scalar c = clamp_command(value, command_clamped_);
    // The state at the command's time, then the command.
    const Scalar dt = time_s() - command_time_s_;
    ActuatorState<Scalar, kRoom> now = actuator_state_;
    for (int i = 0; i < actuators_.count(); ++i) {
      const Scalar a = actuators_.position_after(actuator_state_, i, dt);
      now.lag[i] = actuators_.lagged(i) ? a - now.command[i] : Scalar(0);
    }
    Scalar commands[kRoom];
    for (int i = 0; i < kRoom; ++i)
      commands[i] = now.command[i];
    commands[channel] = c;
    if (actuators_.apply_commands(now, commands)) integrator_.restart_history();
    actuator_state_ = now;
    command_time_s_ = time_s();
    return Status::ok;
  }
  bool last_command_clamped() const { return command_clamped_; }
  int control_count() const { return actuators_.count(); }
  // At the current time (0 for a channel that does not exist).
  Scalar control_position(int channel) const {
    if (channel < 0 || channel >= actuators_.count()) return Scalar(0);
    return actuators_.position_after(actuator_state_, channel, time_s() - command_time_s_);
  }

  // Steps to t_target_s (a multiple of max_step from t0). On failure the
  // state and time are those of the last accepted step.
  Status advance_to(Scalar t_target_s) {
    if (!initialised_) return Status::not_initialised;
    auto sys = system();
    const Status s = integrator_.advance_to(sys, t_target_s);
    // The last evaluation may belong to a rejected attempt: re-evaluate at
    // the kept state so the diagnostics match it (offline mode; one extra
    // evaluation per call).
    State dydt;
    sys(integrator_.time_s(), integrator_.state(), dydt);
    return s;
  }

  const State& state() const { return integrator_.state(); }
  Scalar time_s() const { return integrator_.time_s(); }
  Scalar current_step_s() const { return integrator_.current_step_s(); }
  const State& error_estimate() const { return integrator_.error_estimate(); }
  const VariableStepStatistics& statistics() const { return integrator_.statistics(); }
  const Diagnostics<Scalar>& diagnostics() const { return diag_; }
  Outputs<Scalar> outputs() const { return outputs_at(time_s(), state(), diag_); }
  const Model<Scalar, ModelOptions>& model() const { return model_; }

 private:
  using ControlViewType =
      std::conditional_t<(kControls > 0), ControlView<Scalar, kRoom>, NoControls>;
  detail::ModelSystem<Scalar, Model<Scalar, ModelOptions>, Wind, kStateSize, ControlViewType>
  system() {
    if constexpr (kControls > 0) {
      return {&model_,   &wind_, &diag_,
              cos_sign_, true,   ControlViewType{&actuators_, &actuator_state_, command_time_s_}};
    } else {
      return {&model_, &wind_, &diag_, cos_sign_, true, ControlViewType{}};
    }
  }

  Model<Scalar, ModelOptions> model_{};
  Wind wind_{};
  VariableStepIntegrator<Scalar, kStateSize> integrator_{};
  Diagnostics<Scalar> diag_{};
  Scalar cos_sign_ = 1;
  // Control channels: the actuators' state at the last command's time.
  Actuators<Scalar, kRoom> actuators_{};
  ActuatorState<Scalar, kRoom> actuator_state_{};
  Scalar command_time_s_ = 0;
  bool command_clamped_ = false;
  bool initialised_ = false;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_ANALYSIS_VARIABLE_STEP_HPP
