// A wind source fed by the caller: one air-velocity sample (Earth axes, m/s)
// per step, for a loop that reads its own sensor or a trainer that receives
// the wind from elsewhere.
//
//   sim.wind().set_sample(sample);   // before each step
//   StepResult r = sim.step();
//
// Two ways to use the sample through the step:
//   hold  the sample is the wind over the whole step [t, t + h]; a sample
//         different from the last step's restarts the integration history
//         (a jump must not enter the Adams polynomials), which makes that
//         step an RK4 start-up step.
//   ramp  the wind goes linearly from the previous step's sample (at t) to
//         this one (at t + h): continuous, no restart, one step of delay.
// A non-finite sample fails the step with Status::wind_not_finite and
// changes nothing (the simulator keeps its state, this source its samples).
// begin_step is idempotent in t: a step that failed and is tried again
// from the same time uses the same start sample.
#ifndef CHUTEDYN_INPUT_WIND_HPP
#define CHUTEDYN_INPUT_WIND_HPP

#include <cmath>
#include <cstdint>

#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/wind/source.hpp"

namespace chutedyn {

enum class WindInputMode : std::uint8_t { hold = 0, ramp = 1 };

template <typename Scalar>
class InputWind {
 public:
  explicit InputWind(WindInputMode mode = WindInputMode::ramp) : mode_(mode) {}

  WindInputMode mode() const { return mode_; }
  // The sample the next step uses.
  void set_sample(const Vector3<Scalar>& wind_earth_m_s) { pending_ = wind_earth_m_s; }
  const Vector3<Scalar>& pending_sample() const { return pending_; }

  Status validate() const {
    if (mode_ != WindInputMode::hold && mode_ != WindInputMode::ramp)
      return Status::wind_mode_invalid;
    return std::isfinite(pending_.sum()) ? Status::ok : Status::wind_not_finite;
  }

  // Before the first step the wind is the pending sample, constant.
  void reset() {
    previous_ = from_ = to_ = pending_;
    t_start_s_ = 0;
    inv_step_ = 0;
    have_step_ = false;
  }

  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& /*c*/) {
    if (!std::isfinite(pending_.sum())) return step_flag::wind_not_finite;
    // previous_ is the sample of the last completed step: a new step (a new
    // start time) takes the end sample of the one before; the same step
    // tried again keeps it.
    if (!have_step_) {
      previous_ = pending_;
    } else if (t_s != t_start_s_) {
      previous_ = to_;
    }
    std::uint32_t flags = 0;
    if (mode_ == WindInputMode::hold) {
      if (pending_ != previous_) flags |= step_flag::wind_discontinuity;
      from_ = pending_;
    } else {
      from_ = previous_;
    }
    to_ = pending_;
    t_start_s_ = t_s;
    inv_step_ = Scalar(1) / step_s;
    have_step_ = true;
    return flags;
  }

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& /*position*/) const {
    if (mode_ == WindInputMode::hold) return to_;
    const Scalar f = (t_s - t_start_s_) * inv_step_;
    return from_ + f * (to_ - from_);
  }

  template <class Archive>
  void configuration(Archive& a) const {
    a(mode_);
  }

  template <class Archive>
  void serialize_state(Archive& a) {
    a(pending_);
    a(previous_);
    a(from_);
    a(to_);
    a(t_start_s_);
    a(inv_step_);
    a(have_step_);
  }

 private:
  WindInputMode mode_;
  Vector3<Scalar> pending_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> previous_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> from_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> to_ = Vector3<Scalar>::Zero();
  Scalar t_start_s_ = 0;
  Scalar inv_step_ = 0;
  bool have_step_ = false;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_INPUT_WIND_HPP
