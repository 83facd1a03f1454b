// The paper's outputs at the current state (MODEL.md section 7).
#ifndef CHUTEDYN_SIM_OUTPUTS_HPP
#define CHUTEDYN_SIM_OUTPUTS_HPP

#include "chutedyn/model/diagnostics.hpp"

namespace chutedyn {

template <typename Scalar>
struct Outputs {
  Scalar time_s = 0;
  Scalar attitude_rad = 0;    // eq. (4)
  Diagnostics<Scalar> air{};  // incidences, airspeeds, forces at the current state
};

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_OUTPUTS_HPP
