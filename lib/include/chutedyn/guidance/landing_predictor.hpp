// Landing-point prediction for guidance: from a state of the flight, fly a
// scratch simulator to the ground and say where and when the canopy
// arrives. Allocation-free and bounded: at most max_steps steps of the
// scratch simulator.
//
// The scratch simulator is the caller's: a Simulator of any options, whose
// wind is the guidance's estimate (SteadyWind, WindProfile, a sum of them),
// usually at a coarser step than the flight's; initialised once, it is
// reused for every prediction. Each prediction starts it at the flight's
// state through set_state (a snapshot restores only into a simulator of
// the same step) and, with control channels, at the flight's actuator
// positions with the command to fly (the current one, or a plan) through
// set_actuator.
//
// The ground: C reaches z1 = ground_z1_m (z1 down; the campaigns'
// origin_altitude). The landing point is interpolated linearly between
// the two steps around the crossing.
#ifndef CHUTEDYN_GUIDANCE_LANDING_PREDICTOR_HPP
#define CHUTEDYN_GUIDANCE_LANDING_PREDICTOR_HPP

#include <cmath>
#include <cstdint>

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/math/types.hpp"

namespace chutedyn {

template <typename Scalar>
struct LandingPrediction {
  Scalar x1_m = 0;  // Earth position of C at the ground, m
  Scalar y1_m = 0;
  Scalar time_to_go_s = 0;  // from the state given to the ground
  std::uint32_t steps = 0;  // scratch steps taken
};

// Flies `scratch` from state y, at the scratch's start time (reset, then
// set_state), with its channels at positions[i] commanded to commands[i]
// (both arrays of scratch.control_count() entries, or null: a simulator
// without channels, or the scratch's initial positions and commands),
// until C reaches ground_z1_m or max_steps steps have been taken.
// Status::ok with out filled; prediction_step_limit (out holds the last
// point reached), a failed step's status, or reset's, set_state's and
// set_actuator's refusals (out unchanged). A state already at or below the
// ground lands where it is, at time 0.
template <class Sim, typename Scalar>
Status predict_landing(Sim& scratch, const StateVector<Scalar>& y, Scalar ground_z1_m,
                       std::uint32_t max_steps, LandingPrediction<Scalar>& out,
                       const Scalar* positions = nullptr, const Scalar* commands = nullptr) {
  if (!std::isfinite(ground_z1_m) || max_steps == 0u) return Status::prediction_ground_invalid;
  // From the scratch's start time each time: the time enters the rounding
  // (the actuators' closed form is evaluated at t - t_command), so a
  // prediction depends on its inputs alone, not on the predictions before.
  Status s = scratch.reset();
  if (s != Status::ok) return s;
  s = scratch.set_state(y);
  if (s != Status::ok) return s;
  if (positions != nullptr && commands != nullptr) {
    for (int i = 0; i < scratch.control_count(); ++i) {
      s = scratch.set_actuator(i, positions[i], commands[i]);
      if (s != Status::ok) return s;
    }
  }
  LandingPrediction<Scalar> p;
  StateVector<Scalar> before = scratch.state();
  if (before(state::z1) >= ground_z1_m) {
    p.x1_m = before(state::x1);
    p.y1_m = before(state::y1);
    out = p;
    return Status::ok;
  }
  const Scalar h = scratch.step_s();
  for (std::uint32_t n = 1; n <= max_steps; ++n) {
    const auto r = scratch.step();
    if (!r.ok()) return r.status;
    const StateVector<Scalar>& now = scratch.state();
    p.steps = n;
    if (now(state::z1) >= ground_z1_m) {
      // Linear between the two states around the crossing.
      const Scalar f = (ground_z1_m - before(state::z1)) / (now(state::z1) - before(state::z1));
      p.x1_m = before(state::x1) + f * (now(state::x1) - before(state::x1));
      p.y1_m = before(state::y1) + f * (now(state::y1) - before(state::y1));
      p.time_to_go_s = (static_cast<Scalar>(n - 1u) + f) * h;
      out = p;
      return Status::ok;
    }
    before = now;
  }
  p.x1_m = before(state::x1);
  p.y1_m = before(state::y1);
  p.time_to_go_s = static_cast<Scalar>(max_steps) * h;
  out = p;
  return Status::prediction_step_limit;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_GUIDANCE_LANDING_PREDICTOR_HPP
