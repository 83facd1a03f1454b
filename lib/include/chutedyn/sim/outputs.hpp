// The paper's outputs at the current state (MODEL.md section 7).
#ifndef CHUTEDYN_SIM_OUTPUTS_HPP
#define CHUTEDYN_SIM_OUTPUTS_HPP

#include "chutedyn/core/state.hpp"
#include "chutedyn/math/rotation.hpp"
#include "chutedyn/model/diagnostics.hpp"

namespace chutedyn {

template <typename Scalar>
struct Outputs {
  Scalar time_s = 0;
  Scalar attitude_rad = 0;    // eq. (4)
  Diagnostics<Scalar> air{};  // incidences, airspeeds, forces at the current state
};

// The outputs at time_s of the state y, whose evaluation gave diag: what
// every driver of the model (the simulators, a campaign's lanes) reports.
template <typename Scalar>
Outputs<Scalar> outputs_at(Scalar time_s, const StateVector<Scalar>& y,
                           const Diagnostics<Scalar>& diag) {
  Outputs<Scalar> o;
  o.time_s = time_s;
  o.attitude_rad = attitude_rad(y(state::theta), y(state::phi));
  o.air = diag;
  return o;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_OUTPUTS_HPP
