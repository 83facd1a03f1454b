// Control channels (MODEL.md section 8): what a steerable canopy's inputs
// do, as the caller configures them once at init. Each channel i has an
// actuator position a_i in [-1, 1] that follows its command c_i with a
// first-order lag of time constant tau_i, and six coefficient increments
// per unit position, added to the canopy's loads:
//   force   q_c S0 a_i (cx, cy, cz)                   body axes, at C
//   moment  q_c S0 D0 a_i (cl_apex, cm_apex, cn_apex) about the apex
// (a positive cm_apex pitches the canopy about +y).
#ifndef CHUTEDYN_CONTROL_CHANNELS_HPP
#define CHUTEDYN_CONTROL_CHANNELS_HPP

#include <cmath>

#include "chutedyn/core/status.hpp"

namespace chutedyn {

template <typename Scalar>
struct ControlChannel {
  Scalar time_constant_s = 0;  // tau >= 0; 0: the position is the command
  Scalar cx = 0;               // force increments per unit position
  Scalar cy = 0;
  Scalar cz = 0;
  Scalar cl_apex = 0;  // moment increments about the apex per unit position
  Scalar cm_apex = 0;
  Scalar cn_apex = 0;
  // At the start time, both in [-1, 1]: the command held until the caller
  // gives another, and the position (with tau = 0 the position is the
  // command and initial_position is not used).
  Scalar initial_command = 0;
  Scalar initial_position = 0;
};

// Up to Capacity channels, the first `count` of them in use.
// A command or position is in [-1, 1] (NaN is not).
template <typename Scalar>
constexpr bool in_unit_range(Scalar x) {
  return x >= Scalar(-1) && x <= Scalar(1);
}
// A finite command clamped to [-1, 1]; clamped says whether it moved.
template <typename Scalar>
constexpr Scalar clamp_command(Scalar value, bool& clamped) {
  const Scalar c = value < Scalar(-1) ? Scalar(-1) : (value > Scalar(1) ? Scalar(1) : value);
  clamped = c != value;
  return c;
}

template <typename Scalar, int Capacity>
struct ControlSetup {
  static_assert(Capacity >= 1, "a control setup has room for at least one channel");
  static constexpr int kCapacity = Capacity;
  int count = 0;
  ControlChannel<Scalar> channel[Capacity]{};

  // Status::ok, or the first problem by name.
  [[nodiscard]] Status validate() const {
    if (count < 0 || count > Capacity) return Status::control_channel_count_invalid;
    for (int i = 0; i < count; ++i) {
      const ControlChannel<Scalar>& c = channel[i];
      if (!std::isfinite(c.time_constant_s) || c.time_constant_s < Scalar(0))
        return Status::control_time_constant_invalid;
      const Scalar coefficients[6] = {c.cx, c.cy, c.cz, c.cl_apex, c.cm_apex, c.cn_apex};
      for (const Scalar k : coefficients)
        if (!std::isfinite(k)) return Status::control_coefficient_not_finite;
      if (!in_unit_range(c.initial_command) || !in_unit_range(c.initial_position))
        return Status::control_position_invalid;
    }
    return Status::ok;
  }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_CONTROL_CHANNELS_HPP
