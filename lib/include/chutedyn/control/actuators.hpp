// The actuators of the control channels (MODEL.md section 8) and the loads
// their positions add to the canopy's.
//
// Commands are piecewise constant and change only at step boundaries, so
// between them each position is exact in closed form:
//   a(t) = c + (a(t_k) - c) exp(-(t - t_k) / tau)      (tau = 0: a = c)
// An ActuatorState holds the commands and the positions at one time (the
// simulator's current time) as a - c, the part that decays: a step
// multiplies it by e^(-h/tau), so it goes to zero without stalling a few
// ulps short of the command as a position would. A right-hand-side
// evaluation a time dt later in the step reads the positions at its own
// time from it.
//
// The exponential is det::exp (math/deterministic_math.hpp): the same bits
// on every platform and C library. Its argument is -dt / tau; below
// kDecayFloor the decay is taken as 0 (the position is its command to far
// below the scalar's resolution: e^-80 < 2e-35).
#ifndef CHUTEDYN_CONTROL_ACTUATORS_HPP
#define CHUTEDYN_CONTROL_ACTUATORS_HPP

#include "chutedyn/control/channels.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/math/deterministic_math.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/loads.hpp"

namespace chutedyn {

template <typename Scalar, int N>
struct ActuatorState {
  Scalar command[N]{};  // c in [-1, 1], held since the last step boundary
  Scalar lag[N]{};      // a - c at the state's time, in [-2, 2]; 0 without lag
  Scalar position(int i) const { return command[i] + lag[i]; }
};

template <typename Scalar, int N>
class Actuators {
 public:
  static constexpr int kCapacity = N;
  using State = ActuatorState<Scalar, N>;
  using Setup = ControlSetup<Scalar, N>;

  // Validates the setup. nominal_diameter_m (D0 > 0) and
  // apex_to_centroid_m (d) are the canopy's (validated parameters), step_s
  // > 0 the simulator's fixed step.
  [[nodiscard]] Status init(const Setup& setup, Scalar nominal_diameter_m,
                            Scalar apex_to_centroid_m, Scalar step_s) {
    const Status s = setup.validate();
    if (s != Status::ok) return s;
    count_ = setup.count;
    d0_ = nominal_diameter_m;
    const Scalar d_over_d0 = apex_to_centroid_m / nominal_diameter_m;
    for (int i = 0; i < N; ++i) {
      const ControlChannel<Scalar> c = i < count_ ? setup.channel[i] : ControlChannel<Scalar>{};
      const bool lag = c.time_constant_s > Scalar(0);
      inv_tau_[i] = lag ? Scalar(1) / c.time_constant_s : Scalar(0);
      step_decay_[i] = lag ? decay(step_s * inv_tau_[i]) : Scalar(0);
      force_[i] = Vector3<Scalar>(c.cx, c.cy, c.cz);
      // The apex moment plus r_A x dF, r_A = (0, 0, -d): about C.
      moment_c_[i] =
          Vector3<Scalar>(c.cl_apex + d_over_d0 * c.cy, c.cm_apex - d_over_d0 * c.cx, c.cn_apex);
      initial_.command[i] = c.initial_command;
      initial_.lag[i] = lag ? c.initial_position - c.initial_command : Scalar(0);
    }
    return Status::ok;
  }

  int count() const { return count_; }
  bool lagged(int i) const { return inv_tau_[i] > Scalar(0); }
  const State& initial_state() const { return initial_; }

  // Position of channel i a time dt >= 0 after the state's time.
  Scalar position_after(const State& s, int i, Scalar dt) const {
    if (!lagged(i) || dt == Scalar(0)) return s.position(i);
    return s.command[i] + s.lag[i] * decay(dt * inv_tau_[i]);
  }

  // The commands of the next step take effect at its start (the state's
  // time). Returns true if a position jumped (a new command on a channel
  // without lag): the right-hand side is discontinuous there.
  bool apply_commands(State& s, const Scalar (&commands)[N]) const {
    bool jumped = false;
    for (int i = 0; i < count_; ++i) {
      if (commands[i] == s.command[i]) continue;
      if (lagged(i)) {
        s.lag[i] = s.position(i) - commands[i];  // the position is continuous
      } else {
        jumped = true;
      }
      s.command[i] = commands[i];
    }
    return jumped;
  }

  // The state one fixed step later (the step given to init).
  void advance_one_step(State& s) const {
    for (int i = 0; i < count_; ++i)
      s.lag[i] *= step_decay_[i];
  }

  // The loads the positions a time dt after the state's add at C, with
  // qs = q_c S0 (MODEL.md section 8):
  //   dF = q_c S0 sum a_i (cx, cy, cz)
  //   dM = q_c S0 D0 sum a_i (cl + (d/D0) cy, cm - (d/D0) cx, cn)
  Loads<Scalar> loads(const State& s, Scalar dt, Scalar qs) const {
    Vector3<Scalar> f = Vector3<Scalar>::Zero();
    Vector3<Scalar> m = Vector3<Scalar>::Zero();
    for (int i = 0; i < count_; ++i) {
      const Scalar a = position_after(s, i, dt);
      f += a * force_[i];
      m += a * moment_c_[i];
    }
    Loads<Scalar> out;
    out.force_n = qs * f;
    out.moment_n_m = (qs * d0_) * m;
    return out;
  }

 private:
  static constexpr Scalar kDecayFloor = Scalar(-80);
  // e^-x for x >= 0.
  static Scalar decay(Scalar x) {
    const Scalar arg = -x;
    return arg > kDecayFloor ? det::exp(arg) : Scalar(0);
  }

  int count_ = 0;
  Scalar d0_ = 0;
  Scalar inv_tau_[N]{};     // 1 / tau, 0 without lag
  Scalar step_decay_[N]{};  // e^(-h / tau), 0 without lag
  Vector3<Scalar> force_[N]{};
  Vector3<Scalar> moment_c_[N]{};  // about C, per unit position, in units of q_c S0 D0
  State initial_{};
};

// What one right-hand-side evaluation reads of the controls: the
// actuators, their state at the step's start and the start's time.
template <typename Scalar, int N>
struct ControlView {
  static constexpr int kChannels = N;
  const Actuators<Scalar, N>* actuators;
  const ActuatorState<Scalar, N>* state;
  Scalar start_time_s;
  Loads<Scalar> loads(Scalar t_s, Scalar qs) const {
    return actuators->loads(*state, t_s - start_time_s, qs);
  }
};

// A model without control channels: the paper's.
struct NoControls {
  static constexpr int kChannels = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_CONTROL_ACTUATORS_HPP
