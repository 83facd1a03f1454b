// Fixed-step simulator: the model, a wind source and the ABM4 stepper, for
// calling step() at a fixed rate inside the caller's loop.
#ifndef CHUTEDYN_SIMULATOR_HPP
#define CHUTEDYN_SIMULATOR_HPP

#include <cmath>
#include <cstdint>

#include "chutedyn/abm4.hpp"
#include "chutedyn/aero_table.hpp"
#include "chutedyn/attitude.hpp"
#include "chutedyn/dynamics.hpp"
#include "chutedyn/numerics.hpp"
#include "chutedyn/parameters.hpp"
#include "chutedyn/status.hpp"
#include "chutedyn/types.hpp"
#include "chutedyn/wind.hpp"

namespace chutedyn {

template <typename Scalar>
struct StepResult {
  Status status = Status::not_initialised;
  std::uint32_t flags = 0;        // step_flag bits of the step (all evaluations)
  Scalar max_error_estimate = 0;  // largest component of error_estimate()

  bool ok() const { return status == Status::ok; }
  // The wind source reported a sensor fault in this step (wind_flag bits).
  bool wind_sensor_fault() const { return (flags & wind_flag::sensor_fault_mask) != 0u; }
  // The wind was not the sensor's current reading (held or fallback).
  bool wind_degraded() const { return (flags & wind_flag::sensor_degraded_mask) != 0u; }
};

// The paper's outputs at the current state (MODEL.md section 7).
template <typename Scalar>
struct Outputs {
  Scalar time_s = 0;
  Scalar attitude_rad = 0;    // eq. (4)
  Diagnostics<Scalar> air{};  // incidences, airspeeds, forces at the current state
};

namespace detail {
// Binds model and wind into the System form the steppers take; keeps the
// diagnostics of the latest evaluation.
//
// It also completes the singularity check. The model flags |cos theta| below
// the limit, but a step can jump over 90 deg between evaluations without
// ever landing that close. Integrated continuously, cos theta can only change
// sign by passing through zero, so any evaluation whose cos theta has the
// other sign than at the last (re)start has crossed the singularity.
template <typename Scalar, class Wind>
struct ModelSystem {
  const Model<Scalar>* model;
  const Wind* wind;
  Diagnostics<Scalar>* diag;
  Scalar cos_theta_sign;  // +1 or -1: sign of cos theta at the (re)start
  std::uint32_t operator()(Scalar t, const StateVector<Scalar>& y, StateVector<Scalar>& dydt) {
    std::uint32_t flags = model->derivatives(t, y, *wind, dydt, *diag);
    flags |= (diag->cos_theta * cos_theta_sign > Scalar(0)) ? 0u : step_flag::euler_singularity;
    return flags;
  }
};

template <typename Scalar>
Scalar cos_theta_sign(const StateVector<Scalar>& y) {
  return std::cos(y(state::theta)) < Scalar(0) ? Scalar(-1) : Scalar(1);
}

// A NaN or infinity anywhere makes the sum non-finite (the states are far
// below overflow, so finite values cannot sum to infinity).
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& v) {
  return std::isfinite(v.sum());
}
}  // namespace detail

template <typename Scalar, class Wind = StillAir<Scalar>>
class Simulator {
 public:
  using State = StateVector<Scalar>;

  // Validates everything, computes the model and evaluates the derivatives
  // at the initial state (which gives the outputs at t0). step_s > 0 is the
  // fixed step. On failure the simulator is left uninitialised.
  Status init(const Parameters<Scalar>& params, const AeroTableData<Scalar>& table,
              const InitialState<Scalar>& initial, Scalar step_s, const Wind& wind = Wind(),
              Scalar t0_s = Scalar(0)) {
    initialised_ = false;
    Status s = model_.init(params, table);
    if (s != Status::ok) return s;
    s = wind_validate(wind);
    if (s != Status::ok) return s;
    if (!(std::isfinite(step_s) && step_s > Scalar(0))) return Status::step_size_invalid;
    if (!std::isfinite(t0_s)) return Status::initial_state_not_finite;
    wind_ = wind;
    h_ = step_s;
    t0_ = t0_s;
    initial_ = initial.to_vector();
    initialised_ = true;
    s = reset();
    if (s != Status::ok) initialised_ = false;
    return s;
  }

  // Back to the initial state and time, and the wind source to its start
  // (its reset(), if it has one); restarts the history.
  Status reset() {
    if (!initialised_) return Status::not_initialised;
    wind_reset(wind_);
    const Status s = restart_at(t0_, initial_);
    if (s == Status::ok) steps_ = 0;
    return s;
  }

  // Replaces the state from outside (keeps the time); restarts the history
  // (MODEL.md section 5). Rejected, with nothing changed, if y is not finite
  // or at the Euler singularity, or the wind there is not finite.
  Status set_state(const State& y) {
    if (!initialised_) return Status::not_initialised;
    return restart_at(time_s(), y);
  }

  // One fixed step. On failure the state, time and history stay as they
  // were before the call.
  StepResult<Scalar> step() {
    StepResult<Scalar> result;
    if (!initialised_) return result;
    const Scalar t = time_s();
    std::uint32_t flags = 0;
    if constexpr (detail::has_begin_step<Wind, Scalar>::value) {
      const WindStepContext<Scalar> context{&y_, diag_.airspeed_c_m_s()};
      flags = wind_begin_step(wind_, t, h_, context);
    }
    if ((flags & step_flag::wind_discontinuity) != 0u) stepper_.restart();
    Diagnostics<Scalar> diag;  // filled by every evaluation; kept if the step succeeds
    detail::ModelSystem<Scalar, Wind> sys{&model_, &wind_, &diag, cos_sign_};
    flags |= stepper_.do_step(sys, t, h_, y_, compensation_, error_);
    result.flags = flags;
    result.status = status_from_flags(flags);
    if (result.status != Status::ok) return result;
    diag_ = diag;  // diagnostics of the final evaluation, at the state reached
    ++steps_;
    result.max_error_estimate = error_.maxCoeff();
    return result;
  }

  bool initialised() const { return initialised_; }
  const State& state() const { return y_; }
  Scalar time_s() const { return t0_ + static_cast<Scalar>(steps_) * h_; }
  Scalar step_s() const { return h_; }
  std::uint64_t step_count() const { return steps_; }
  // Per-component local error estimate of the last successful step.
  const State& error_estimate() const { return error_; }
  bool in_startup() const { return stepper_.in_startup(); }
  const Diagnostics<Scalar>& diagnostics() const { return diag_; }
  Outputs<Scalar> outputs() const {
    Outputs<Scalar> o;
    o.time_s = time_s();
    o.attitude_rad = attitude_rad(y_(state::theta), y_(state::phi));
    o.air = diag_;
    return o;
  }
  const Model<Scalar>& model() const { return model_; }
  Wind& wind() { return wind_; }
  const Wind& wind() const { return wind_; }

 private:
  Status restart_at(Scalar t, const State& y) {
    if (!detail::all_finite(y)) return Status::initial_state_not_finite;
    Diagnostics<Scalar> diag;
    const Scalar sign = detail::cos_theta_sign(y);
    detail::ModelSystem<Scalar, Wind> sys{&model_, &wind_, &diag, sign};
    Abm4Stepper<Scalar, kStateSize> fresh;
    const std::uint32_t flags = fresh.start(sys, t, y);
    const Status s = status_from_flags(flags);
    if (s != Status::ok) return s;
    stepper_ = fresh;
    y_ = y;
    compensation_.setZero();
    error_.setZero();
    diag_ = diag;
    cos_sign_ = sign;
    return Status::ok;
  }

  Model<Scalar> model_{};
  Wind wind_{};
  Abm4Stepper<Scalar, kStateSize> stepper_{};
  State y_ = State::Zero();
  State compensation_ = State::Zero();
  State error_ = State::Zero();
  State initial_ = State::Zero();
  Diagnostics<Scalar> diag_{};
  Scalar h_ = 0;
  Scalar t0_ = 0;
  Scalar cos_sign_ = 1;
  std::uint64_t steps_ = 0;
  bool initialised_ = false;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_SIMULATOR_HPP
