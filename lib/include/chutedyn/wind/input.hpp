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
// A non-finite sample fails the step with Status::wind_not_finite. Any
// failed step (a bad sample, or a step the model could not take) changes
// nothing: the simulator keeps its state and this source the samples of the
// last step that succeeded, so the next step, with a good sample, ramps from
// there (the transaction of wind/source.hpp).
#ifndef CHUTEDYN_INPUT_WIND_HPP
#define CHUTEDYN_INPUT_WIND_HPP

#include <cmath>
#include <cstdint>

#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/step_state.hpp"

namespace chutedyn {

enum class WindInputMode : std::uint8_t { hold = 0, ramp = 1 };

template <typename Scalar>
class InputWind {
 public:
  using wind_uniform_in_space = InputWind;  // a function of time alone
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
    Steps r;
    r.previous = r.from = r.to = pending_;
    steps_.reset(r);
  }

  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& /*c*/) {
    Steps& s = steps_.begin();
    if (!std::isfinite(pending_.sum())) return step_flag::wind_not_finite;
    // The step starts from the end sample of the last step that succeeded
    // (the first step from its own sample).
    s.previous = s.have_step ? s.to : pending_;
    std::uint32_t flags = 0;
    if (mode_ == WindInputMode::hold) {
      if (pending_ != s.previous) flags |= step_flag::wind_discontinuity;
      s.from = pending_;
    } else {
      s.from = s.previous;
    }
    s.to = pending_;
    s.t_start_s = t_s;
    s.inv_step = Scalar(1) / step_s;
    s.have_step = true;
    return flags;
  }

  void end_step(bool step_succeeded) { steps_.end(step_succeeded); }

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& /*position*/) const {
    const Steps& s = steps_.working();
    if (mode_ == WindInputMode::hold) return s.to;
    const Scalar f = (t_s - s.t_start_s) * s.inv_step;
    return s.from + f * (s.to - s.from);
  }

  template <class Archive>
  void configuration(Archive& a) const {
    a(mode_);
  }

  // The samples of the last step that succeeded (between steps they are
  // also the ones in use).
  template <class Archive>
  void serialize_state(Archive& a) {
    Steps& s = steps_.kept();
    a(pending_);
    a(s.previous);
    a(s.from);
    a(s.to);
    a(s.t_start_s);
    a(s.inv_step);
    a(s.have_step);
    if constexpr (Archive::loading) steps_.loaded();  // a restore: the state in use too
  }

 private:
  // The samples of a step: its start sample (the end sample of the step
  // before), the ramp's ends and its time.
  struct Steps {
    Vector3<Scalar> previous = Vector3<Scalar>::Zero();
    Vector3<Scalar> from = Vector3<Scalar>::Zero();
    Vector3<Scalar> to = Vector3<Scalar>::Zero();
    Scalar t_start_s = 0;
    Scalar inv_step = 0;
    bool have_step = false;
  };

  WindInputMode mode_;
  Vector3<Scalar> pending_ = Vector3<Scalar>::Zero();
  StepState<Steps> steps_;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_INPUT_WIND_HPP
