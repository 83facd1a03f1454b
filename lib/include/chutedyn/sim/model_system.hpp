// The model and a wind source bound into the system form the steppers take
// (integrate/stepper.hpp); it keeps the diagnostics of the latest
// evaluation.
//
// It also completes the Euler form's singularity check. The model flags
// |cos theta| below the limit, but a step can jump over 90 deg between
// evaluations without ever landing that close. Integrated continuously,
// cos theta can only change sign by passing through zero, so any
// evaluation whose cos theta has the other sign than at the last
// (re)start has crossed the singularity. The quaternion form (N = 13) has
// no singularity to watch.
#ifndef CHUTEDYN_SIM_MODEL_SYSTEM_HPP
#define CHUTEDYN_SIM_MODEL_SYSTEM_HPP

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "chutedyn/control/actuators.hpp"
#include "chutedyn/core/state.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/model/diagnostics.hpp"

namespace chutedyn::detail {

template <typename Scalar, class Model, class Wind, int N = kStateSize, class Controls = NoControls>
struct ModelSystem {
  const Model* model;
  const Wind* wind;
  Diagnostics<Scalar>* diag;
  Scalar cos_theta_sign;  // +1 or -1: sign of cos theta at the (re)start
  // Whether the three-argument call has the model test its derivatives for
  // non-finite values (false for a stepper that tests the states it makes,
  // and asks for the test of the derivative it keeps by the four-argument
  // call).
  bool check_finite = true;
  // The control channels' positions (control/actuators.hpp).
  Controls controls{};
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  std::uint32_t operator()(Scalar t, const Vector& y, Vector& dydt) {
    return (*this)(t, y, dydt, check_finite);
  }
  std::uint32_t operator()(Scalar t, const Vector& y, Vector& dydt, bool check_finite_now) {
    std::uint32_t flags = model->derivatives(t, y, *wind, dydt, *diag, check_finite_now, controls);
    if constexpr (N == kStateSize)
      flags |= detail::flag_if(!(diag->cos_theta * cos_theta_sign > Scalar(0)),
                               step_flag::euler_singularity);
    return flags;
  }
};

template <typename Scalar>
Scalar cos_theta_sign(const StateVector<Scalar>& y) {
  return std::cos(y(state::theta)) < Scalar(0) ? Scalar(-1) : Scalar(1);
}

}  // namespace chutedyn::detail

#endif  // CHUTEDYN_SIM_MODEL_SYSTEM_HPP
