// The fixed-step simulator: the model, a wind source and a stepper, for
// calling step() at a fixed rate inside the caller's loop.
//
//   Simulator<Scalar, Wind, Attitude, Stepper, Model>
//     Scalar    float or double
//     Wind      a wind source (wind/source.hpp); StillAir by default
//     Attitude  AttitudeForm::euler (the paper's, the default) or quaternion
//     Stepper   Abm4 (the default: ABM4 PECE with RK4 start-up) or Rk4
//               (integrate/stepper.hpp)
//     Model     the model's compile-time options (model/options.hpp);
//               PaperModel by default; Steerable<..., N> adds N control
//               channels (MODEL.md section 8, control/)
#ifndef CHUTEDYN_SIM_SIMULATOR_HPP
#define CHUTEDYN_SIM_SIMULATOR_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/aero/grid.hpp"
#include "chutedyn/aero/table.hpp"
#include "chutedyn/control/actuators.hpp"
#include "chutedyn/control/channels.hpp"
#include "chutedyn/core/state.hpp"
#include "chutedyn/core/state_limits.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/integrate/abm4.hpp"
#include "chutedyn/integrate/stepper.hpp"
#include "chutedyn/math/quaternion.hpp"
#include "chutedyn/math/rotation.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/model.hpp"
#include "chutedyn/model/options.hpp"
#include "chutedyn/model/parameters.hpp"
#include "chutedyn/sim/fingerprint.hpp"
#include "chutedyn/sim/model_system.hpp"
#include "chutedyn/sim/outputs.hpp"
#include "chutedyn/sim/snapshot.hpp"
#include "chutedyn/sim/step_result.hpp"
#include "chutedyn/sim/telemetry.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/steady.hpp"

namespace chutedyn {

namespace detail {
// What the quaternion form keeps besides its integrated vector: the state
// in the paper's form (Euler angles), for state() and the outputs. The
// Euler form has nothing (an empty base: no bytes).
template <typename Scalar, bool Quaternion>
struct EulerView {};
template <typename Scalar>
struct EulerView<Scalar, true> {
  StateVector<Scalar> euler = StateVector<Scalar>::Zero();
};

// What a snapshot must match: every input of init() but the initial state
// (a checkpoint restores into a simulator started anywhere), and the types
// (sim/fingerprint.hpp).
template <typename Scalar, class Wind, class AeroData, int Channels>
std::uint64_t config_fingerprint(const Parameters<Scalar>& p, const AeroData& aero,
                                 const Wind& wind, Scalar step_s, Scalar t0_s,
                                 std::size_t snapshot_payload_bytes, AttitudeForm form,
                                 std::uint8_t stepper_id,
                                 const ControlSetup<Scalar, Channels>& controls) {
  Fingerprint f;
  f(static_cast<std::uint32_t>(sizeof(Scalar)));
  f(form);
  f(stepper_id);
  f(static_cast<std::uint64_t>(sizeof(Wind)));
  f(static_cast<std::uint64_t>(snapshot_payload_bytes));
  f.parameters(p);
  f(static_cast<std::uint8_t>(std::is_same_v<AeroData, AeroGrid<Scalar>> ? 2 : 1));
  aero.configuration(f);
  wind_configuration(wind, f);
  f(step_s);
  f(t0_s);
  // Only with channels: a simulator without them has the fingerprint it
  // had before channels existed (its snapshots restore).
  if (controls.count > 0) f(controls.count);
  for (int i = 0; i < controls.count; ++i) {
    const ControlChannel<Scalar>& c = controls.channel[i];
    const Scalar fields[9] = {c.time_constant_s, c.cx,      c.cy,      c.cz,
                              c.cl_apex,         c.cm_apex, c.cn_apex, c.initial_command,
                              c.initial_position};
    f(fields);
  }
  return f.value();
}

// What a simulator with control channels keeps (MODEL.md section 8): the
// actuators, their state at the current time, and the commands given for
// the next step. Without channels, nothing (an empty base: no bytes).
template <typename Scalar, int N>
struct SimulatorControls {
  Actuators<Scalar, N> actuators{};
  ActuatorState<Scalar, N> actuator_state{};
  Scalar pending_command[N]{};
  bool pending_clamped = false;
};
template <typename Scalar>
struct SimulatorControls<Scalar, 0> {};
}  // namespace detail

template <typename Scalar, class Wind = StillAir<Scalar>, AttitudeForm Form = AttitudeForm::euler,
          class StepperTag = Abm4, class ModelOptions = PaperModel>
class Simulator : private detail::SimulatorControls<Scalar, control_capacity_v<ModelOptions>> {
  static constexpr bool kQuaternion = Form == AttitudeForm::quaternion;
  static constexpr int kControls = control_capacity_v<ModelOptions>;
  using Controls = detail::SimulatorControls<Scalar, kControls>;

 public:
  using State = StateVector<Scalar>;
  // The vector the stepper integrates: State, or QuaternionStateVector.
  using Integrated = std::conditional_t<kQuaternion, QuaternionStateVector<Scalar>, State>;
  static constexpr int kIntegratedSize = kQuaternion ? kQuaternionStateSize : kStateSize;
  using Stepper = typename StepperTag::template type<Scalar, kIntegratedSize>;
  using ModelType = Model<Scalar, ModelOptions>;
  // Room for control channels: the model's (Steerable<..., N>), 0 without.
  static constexpr int kControlCapacity = kControls;
  using ControlSetupType = ControlSetup<Scalar, (kControls > 0 ? kControls : 1)>;

  // Validates everything, computes the model and evaluates the derivatives
  // at the initial state (which gives the outputs at t0). step_s > 0 is the
  // fixed step. AeroData: AeroTableData or AeroGrid, as the model's canopy
  // policy takes; both are views: the table (or the grid's arrays) must
  // outlive the simulator and every copy of it, unchanged. On failure the
  // simulator is left uninitialised.
  template <class AeroData>
  Status init(const Parameters<Scalar>& params, const AeroData& aero,
              const InitialState<Scalar>& initial, Scalar step_s, const Wind& wind = Wind(),
              Scalar t0_s = Scalar(0)) {
    return init(params, aero, initial, step_s, ControlSetupType{}, wind, t0_s);
  }
  // With control channels (MODEL.md section 8): controls.count of them, at
  // most kControlCapacity (Status::control_channel_count_invalid beyond;
  // a simulator without room for channels takes only a count of 0).
  template <class AeroData>
  Status init(const Parameters<Scalar>& params, const AeroData& aero,
              const InitialState<Scalar>& initial, Scalar step_s, const ControlSetupType& controls,
              const Wind& wind = Wind(), Scalar t0_s = Scalar(0)) {
    initialised_ = false;
    Status s = model_.init(params, aero);
    if (s != Status::ok) return s;
    s = wind_validate(wind);
    if (s != Status::ok) return s;
    s = model_.set_wind_rate_interval(step_s);  // checks step_s
    if (s != Status::ok) return s;
    s = check_start_time(t0_s, step_s);
    if (s != Status::ok) return s;
    if constexpr (kControls > 0) {
      s = this->actuators.init(controls, params.canopy.nominal_diameter_m,
                               params.canopy.apex_to_centroid_m, step_s);
      if (s != Status::ok) return s;
    } else {
      s = controls.validate();
      if (s != Status::ok) return s;
      if (controls.count != 0) return Status::control_channel_count_invalid;
    }
    wind_ = wind;
    h_ = step_s;
    t0_ = t0_s;
    initial_ = initial.to_vector();
    StateSizer sizer;
    serialize_state(sizer);
    config_hash_ = detail::config_fingerprint(params, aero, wind_, step_s, t0_s, sizer.size(), Form,
                                              Stepper::kId, controls);
    initialised_ = true;
    s = reset();
    if (s != Status::ok) initialised_ = false;
    return s;
  }

  // A temporary table would not outlive the simulator.
  Status init(const Parameters<Scalar>& params, const AeroTableData<Scalar>&& table,
              const InitialState<Scalar>& initial, Scalar step_s, const Wind& wind = Wind(),
              Scalar t0_s = Scalar(0)) = delete;
  Status init(const Parameters<Scalar>& params, const AeroTableData<Scalar>&& table,
              const InitialState<Scalar>& initial, Scalar step_s, const ControlSetupType& controls,
              const Wind& wind = Wind(), Scalar t0_s = Scalar(0)) = delete;

  // Back to the initial state and time, the wind source to its start (its
  // reset(), if it has one) and the actuators to their initial positions
  // and commands; restarts the history.
  Status reset() {
    if (!initialised_) return Status::not_initialised;
    wind_reset(wind_);
    if constexpr (kControls > 0) {
      this->actuator_state = this->actuators.initial_state();
      for (int i = 0; i < kControls; ++i)
        this->pending_command[i] = this->actuator_state.command[i];
      this->pending_clamped = false;
    }
    const Status s = restart_at(t0_, initial_);
    if (s == Status::ok) steps_ = 0;
    last_ = StepResult<Scalar>{};
    last_.status = s;
    return s;
  }

  // Replaces the state from outside (keeps the time); restarts the history
  // (MODEL.md section 5). Rejected, with nothing changed, if y is not finite
  // or at the Euler singularity, or the wind there is not finite.
  Status set_state(const State& y) {
    if (!initialised_) return Status::not_initialised;
    const Status s = restart_at(time_s(), y);
    if (s == Status::ok) last_ = StepResult<Scalar>{Status::ok, 0u};
    return s;
  }

  // One fixed step. On failure the state, time and history stay as they
  // were before the call (and the commands given for it stay pending).
  StepResult<Scalar> step();

  // One fixed step with its commands from a command source (an actuator
  // adapter, port/actuator_port.h, through sim/command_source.hpp; or any
  // class with these two members):
  //   std::uint32_t begin_step(Scalar t_s, Scalar step_s, int count, Scalar* commands)
  //     called once, before the step: commands[0, count) hold the pending
  //     commands on entry and this step's on return; returns flags, of
  //     which the port's bits (step_flag::port_mask) go into the result
  //   void end_step(bool kept)
  //     called once after it: true if the step succeeded, false if it
  //     failed or was refused (the source undoes its begin_step)
  // A returned command is taken as command() takes one (clamped and
  // flagged outside [-1, 1]); one that is not finite refuses the step
  // (Status::control_command_not_finite). On failure nothing changes: the
  // pending commands are those before the call.
  template <class Source>
  StepResult<Scalar> step(Source& source) {
    if (!initialised_) return StepResult<Scalar>{};
    constexpr int kRoom = kControls > 0 ? kControls : 1;
    Scalar commands[kRoom]{};
    const int n = control_count();
    Scalar before[kRoom]{};
    bool clamped_before = false;
    if constexpr (kControls > 0) {
      for (int i = 0; i < kControls; ++i)
        before[i] = commands[i] = this->pending_command[i];
      clamped_before = this->pending_clamped;
    }
    const std::uint32_t port = source.begin_step(time_s(), h_, n, commands) & step_flag::port_mask;
    StepResult<Scalar> r{Status::ok, port};
    for (int i = 0; i < n && r.status == Status::ok; ++i)
      r.status = command(i, commands[i]);
    if (r.status == Status::ok) {
      r = step();
      r.flags |= port;
    }
    const bool kept = r.status == Status::ok;
    source.end_step(kept);
    if constexpr (kControls > 0) {
      if (!kept) {
        for (int i = 0; i < kControls; ++i)
          this->pending_command[i] = before[i];
        this->pending_clamped = clamped_before;
      }
    }
    (void)before;
    (void)clamped_before;
    last_ = r;
    return r;
  }

  // Control channels (MODEL.md section 8). A command for channel i in
  // [0, control_count()) holds from the start of the next step on (the
  // step that ends now used the previous one). Outside [-1, 1] it is
  // clamped and the next step reports step_flag::control_command_clamped;
  // NaN or infinity is refused (Status::control_command_not_finite) and
  // the previous command stays.
  int control_count() const {
    if constexpr (kControls > 0) {
      return this->actuators.count();
    } else {
      return 0;
    }
  }
  Status command(int channel, Scalar value) {
    if (!initialised_) return Status::not_initialised;
    if (channel < 0 || channel >= control_count()) return Status::control_channel_invalid;
    if (!std::isfinite(value)) return Status::control_command_not_finite;
    if constexpr (kControls > 0) {
      bool clamped = false;
      this->pending_command[channel] = clamp_command(value, clamped);
      this->pending_clamped = this->pending_clamped || clamped;
    }
    return Status::ok;
  }
  // Replaces one actuator's position and command at the current time from
  // outside (a predictor starting a copy where the flight is, say), as
  // set_state replaces the state: the pending command becomes this one and
  // the history restarts (the derivatives are evaluated again, as by
  // set_state, whose rules apply; a refusal changes nothing). Both in
  // [-1, 1] (with no lag the
  // position is the command); control_position_invalid otherwise, nothing
  // changed.
  Status set_actuator(int channel, Scalar position, Scalar commanded) {
    if (!initialised_) return Status::not_initialised;
    if (channel < 0 || channel >= control_count()) return Status::control_channel_invalid;
    if (!in_unit_range(position) || !in_unit_range(commanded))
      return Status::control_position_invalid;
    if constexpr (kControls > 0) {
      const ActuatorState<Scalar, kControls> before = this->actuator_state;
      const bool lag = this->actuators.lagged(channel);
      this->actuator_state.command[channel] = commanded;
      this->actuator_state.lag[channel] = lag ? position - commanded : Scalar(0);
      const State y = state();  // a copy: restart_at rewrites what state() views
      const Status s = restart_at(time_s(), y);
      if (s != Status::ok) {
        this->actuator_state = before;
        return s;
      }
      this->pending_command[channel] = commanded;
      last_ = StepResult<Scalar>{Status::ok, 0u};
    }
    return Status::ok;
  }
  // The command in effect at the current time and the actuator's position
  // there (0 for a channel that does not exist).
  Scalar control_command(int channel) const {
    if constexpr (kControls > 0) {
      if (channel >= 0 && channel < control_count()) return this->actuator_state.command[channel];
    }
    (void)channel;
    return Scalar(0);
  }
  Scalar control_position(int channel) const {
    if constexpr (kControls > 0) {
      if (channel >= 0 && channel < control_count()) return this->actuator_state.position(channel);
    }
    (void)channel;
    return Scalar(0);
  }

  // The telemetry frame at the current state, with the last step's result.
  Telemetry<Scalar> telemetry() const {
    const Current& c = now();
    Telemetry<Scalar> f{};
    f.step_count = steps_;
    f.time_s = static_cast<double>(t0_) + static_cast<double>(steps_) * static_cast<double>(h_);
    const State& y = state();
    for (int i = 0; i < kStateSize; ++i)
      f.state[i] = y(i);
    f.attitude_rad = attitude_rad(y(state::theta), y(state::phi));
    f.alpha_c_rad = c.diag.alpha_c_rad;
    f.alpha_p_rad = c.diag.alpha_p_rad();
    f.airspeed_c_m_s = c.diag.airspeed_c_m_s();
    f.airspeed_p_m_s = c.diag.airspeed_p_m_s();
    for (int i = 0; i < 3; ++i) {
      f.force_body_n[i] = c.diag.force_body_n(i);
      f.moment_body_n_m[i] = c.diag.moment_body_n_m(i);
    }
    f.max_error_estimate = max_error_estimate();
    f.flags = last_.flags;
    f.status = static_cast<std::uint32_t>(last_.status);
    return f;
  }
  // Result of the last step (or the status of init, reset, set_state, restore).
  const StepResult<Scalar>& last_result() const { return last_; }

  // Snapshots (sim/snapshot.hpp): the complete dynamic state, history and
  // the wind source's state included. Restoring it into a simulator
  // initialised the same way and stepping repeats the original run bit for
  // bit.
  std::size_t snapshot_size() const {
    StateSizer sizer;
    const_cast<Simulator&>(*this).serialize_state(sizer);  // the sizer writes nothing
    return snapshot_format::kHeaderBytes + sizer.size();
  }
  Status snapshot(void* buffer, std::size_t capacity, std::size_t* written = nullptr) const {
    if (written != nullptr) *written = 0;
    if (!initialised_) return Status::not_initialised;
    const std::size_t size = snapshot_size();
    if (buffer == nullptr || capacity < size) return Status::snapshot_buffer_too_small;
    auto* out = static_cast<unsigned char*>(buffer);
    unsigned char* payload = out + snapshot_format::kHeaderBytes;
    StateWriter writer(payload, size - snapshot_format::kHeaderBytes);
    const_cast<Simulator&>(*this).serialize_state(writer);  // the writer only reads
    SnapshotHeader header;
    header.scalar_bytes = static_cast<std::uint8_t>(sizeof(Scalar));
    header.byte_order = snapshot_format::byte_order();
    header.payload_bytes = static_cast<std::uint32_t>(writer.size());
    header.crc32 = snapshot_format::crc32(payload, writer.size());
    header.config_fingerprint = config_hash_;
    header.write(out);
    if (written != nullptr) *written = size;
    return Status::ok;
  }
  // Checks everything before changing anything: on any failure the
  // simulator is exactly as it was.
  Status restore(const void* buffer, std::size_t size) {
    if (!initialised_) return Status::not_initialised;
    if (buffer == nullptr || size < snapshot_format::kHeaderBytes)
      return Status::snapshot_not_a_snapshot;
    const auto* in = static_cast<const unsigned char*>(buffer);
    SnapshotHeader header;
    header.read(in);
    if (header.magic != snapshot_format::kMagic) return Status::snapshot_not_a_snapshot;
    if (header.version != snapshot_format::kVersion) return Status::snapshot_version_unsupported;
    if (header.scalar_bytes != sizeof(Scalar) || header.byte_order != snapshot_format::byte_order())
      return Status::snapshot_platform_mismatch;
    if (header.config_fingerprint != config_hash_) return Status::snapshot_config_mismatch;
    const std::size_t payload_size = size - snapshot_format::kHeaderBytes;
    // The reserved bytes are outside the CRC: zero, or the header is damaged.
    if (header.payload_bytes != payload_size || size != snapshot_size() || header.reserved != 0u)
      return Status::snapshot_corrupt;
    const unsigned char* payload = in + snapshot_format::kHeaderBytes;
    if (snapshot_format::crc32(payload, payload_size) != header.crc32)
      return Status::snapshot_corrupt;
    StateChecker checker(payload, payload_size);
    serialize_state(checker);
    if (!checker.ok()) return Status::snapshot_value_invalid;
    StateReader reader(payload);
    serialize_state(reader);
    return Status::ok;
  }

  bool initialised() const { return initialised_; }
  // The state in the paper's form (Euler angles) in either form.
  const State& state() const {
    if constexpr (kQuaternion) {
      return now().euler;
    } else {
      return now().point.y;
    }
  }
  // The quaternion form's attitude (unit norm; q0 >= 0 is not kept: the
  // sign follows the motion).
  template <bool Q = kQuaternion, typename = std::enable_if_t<Q>>
  Quaternion<Scalar> attitude_quaternion() const {
    return now().point.y.template segment<4>(qstate::q0);
  }
  Scalar time_s() const { return t0_ + static_cast<Scalar>(steps_) * h_; }
  Scalar step_s() const { return h_; }
  std::uint64_t step_count() const { return steps_; }
  // Per-component local error estimate of the last successful step (of
  // the integrated vector: the quaternion's four components in that form),
  // zero after init, reset, set_state and a restart of the history.
  // Computed here, when asked, from what the step kept (the same
  // arithmetic as in the step, so the same bits), so that a step costs
  // nothing for an estimate nobody reads.
  Integrated error_estimate() const {
    Integrated e;
    (void)stepper_.error_estimate(now().point, e);
    return e;
  }
  // Its largest component.
  Scalar max_error_estimate() const {
    Integrated e;
    return stepper_.error_estimate(now().point, e);
  }
  bool in_startup() const { return stepper_.in_startup(); }
  const Diagnostics<Scalar>& diagnostics() const { return now().diag; }
  Outputs<Scalar> outputs() const { return outputs_at(time_s(), state(), now().diag); }
  const ModelType& model() const { return model_; }
  Wind& wind() { return wind_; }
  const Wind& wind() const { return wind_; }

 private:
  using ControlViewType =
      std::conditional_t<(kControls > 0), ControlView<Scalar, kControls>, NoControls>;
  using System = detail::ModelSystem<Scalar, ModelType, Wind, kIntegratedSize, ControlViewType>;

  // The actuators' state a step works on (a copy, kept if it succeeds).
  using ControlStepState =
      std::conditional_t<(kControls > 0), ActuatorState<Scalar, (kControls > 0 ? kControls : 1)>,
                         NoControls>;
  // The controls' view for evaluations in a step that starts at t from
  // actuator state s.
  ControlViewType control_view(const ControlStepState* s, Scalar t) const {
    if constexpr (kControls > 0) {
      return ControlViewType{&this->actuators, s, t};
    } else {
      (void)s;
      (void)t;
      return ControlViewType{};
    }
  }

  // A failed step: nothing changes but the last result (the wind's own
  // step is undone by the caller).
  StepResult<Scalar> fail(StepResult<Scalar>& result, std::uint32_t flags) {
    result.flags = flags;
    result.status = status_from_flags(flags);
    last_ = result;
    return result;
  }

  // The dynamic state, walked by the snapshot archives (sim/snapshot.hpp).
  template <class Archive>
  void serialize_state(Archive& a) {
    Current& c = now();
    a(steps_);
    a(cos_sign_);
    a(c.point.y);
    if constexpr (kQuaternion) a(c.euler);
    a(c.point.compensation);
    a(c.point.estimate_basis);
    a(c.diag.alpha_c_rad);
    a(c.diag.cos_theta);
    a(c.diag.air_velocity_c_body_m_s);
    a(c.diag.air_velocity_p_body_m_s);
    a(c.diag.force_body_n);
    a(c.diag.moment_body_n_m);
    auto status = static_cast<std::uint32_t>(last_.status);
    a.bounded(status, static_cast<std::uint32_t>(kStatusCount));
    if constexpr (Archive::loading) last_.status = static_cast<Status>(status);
    a(last_.flags);
    stepper_.serialize_state(a);
    wind_serialize_state(wind_, a);
    if constexpr (kControls > 0) {
      for (int i = 0; i < kControls; ++i) {
        a.in_range(this->actuator_state.command[i], Scalar(-1), Scalar(1));
        a.in_range(this->actuator_state.lag[i], Scalar(-2), Scalar(2));
        a.in_range(this->pending_command[i], Scalar(-1), Scalar(1));
      }
      a(this->pending_clamped);
    }
  }

  Status restart_at(Scalar t, const State& y) {
    const Status plausible = check_state(y);
    if (plausible != Status::ok) return plausible;
    Diagnostics<Scalar> diag;
    const Scalar sign = detail::cos_theta_sign(y);
    System sys{&model_, &wind_, &diag, sign, true, control_view(controls_state(), t)};
    Integrated integrated;
    if constexpr (kQuaternion) {
      integrated.template head<6>() = y.template head<6>();
      integrated.template segment<4>(qstate::q0) =
          quaternion_from_euler(y(state::theta), y(state::phi), y(state::psi));
      integrated.template tail<3>() = y.template tail<3>();
    } else {
      integrated = y;
    }
    Stepper fresh;
    const std::uint32_t flags = fresh.start(sys, t, integrated);
    const Status s = status_from_flags(flags);
    if (s != Status::ok) return s;
    stepper_ = fresh;
    Current& c = now();
    c.point.y = integrated;
    if constexpr (kQuaternion) c.euler = y;
    c.point.compensation.setZero();
    c.point.estimate_basis.setZero();
    c.diag = diag;
    cos_sign_ = sign;
    return Status::ok;
  }

  // What a step produces and the next one starts from. Two of them: a step
  // writes the other one and, once it succeeds, the simulator switches to
  // it, so nothing is copied per step and a failed step leaves the current
  // one as it was.
  struct Current : detail::EulerView<Scalar, kQuaternion> {
    StepPoint<Scalar, kIntegratedSize> point{};
    Diagnostics<Scalar> diag{};  // of the last evaluation, at point.y
  };

  // The quaternion form after a successful step: back to unit norm (the
  // integration drifts off it by its local error; the compensation of the
  // four components is dropped with the rounding it held), and the Euler
  // view, its angles continued from the last step's.
  void finish_quaternion_step(const Current& from, Current& to) {
    if constexpr (kQuaternion) {  // (an explicit instantiation compiles every member)
      auto q = to.point.y.template segment<4>(qstate::q0);
      q /= std::sqrt(q.squaredNorm());
      to.point.compensation.template segment<4>(qstate::q0).setZero();
      to.euler.template head<6>() = to.point.y.template head<6>();
      to.euler.template tail<3>() = to.point.y.template tail<3>();
      euler_from_quaternion<Scalar>(q, from.euler(state::phi), from.euler(state::psi),
                                    to.euler(state::theta), to.euler(state::phi),
                                    to.euler(state::psi));
    } else {
      (void)from;
      (void)to;
    }
  }
  Current& now() { return current_[active_]; }
  const Current& now() const { return current_[active_]; }
  const ControlStepState* controls_state() const {
    if constexpr (kControls > 0) {
      return &this->actuator_state;
    } else {
      return nullptr;
    }
  }

  // The members a step touches first, the model last.
  Current current_[2]{};
  unsigned active_ = 0;
  Stepper stepper_{};
  Scalar h_ = 0;
  Scalar t0_ = 0;
  Scalar cos_sign_ = 1;
  std::uint64_t steps_ = 0;
  StepResult<Scalar> last_{};
  bool initialised_ = false;
  Wind wind_{};
  std::uint64_t config_hash_ = 0;
  State initial_ = State::Zero();  // in the paper's form, in either form
  ModelType model_{};
};

// Defined out of the class so that a program can compile it once (an
// explicit instantiation) and declare it elsewhere (extern template).
template <typename Scalar, class Wind, AttitudeForm Form, class StepperTag, class ModelOptions>
StepResult<Scalar> Simulator<Scalar, Wind, Form, StepperTag, ModelOptions>::step() {
  StepResult<Scalar> result;
  if (!initialised_) return result;
  const Scalar t = time_s();
  std::uint32_t flags = 0;
  if constexpr (detail::has_begin_step<Wind, Scalar>::value) {
    const WindStepContext<Scalar> context{&state(), now().diag.airspeed_c_m_s()};
    flags = wind_begin_step(wind_, t, h_, context);
    if ((flags & step_flag::error_mask) != 0u) {
      wind_end_step(wind_, false);
      return fail(result, flags);
    }
  }
  // The wind's step, once begun, ends with ours: kept or undone.
  const Current& from = now();
  Current& to = current_[active_ ^ 1u];
  // The commands given for this step hold from its start; a position that
  // jumps there is a discontinuity, as a wind's is.
  bool control_jump = false;
  ControlStepState next{};
  if constexpr (kControls > 0) {
    next = this->actuator_state;
    control_jump = this->actuators.apply_commands(next, this->pending_command);
    if (this->pending_clamped) flags |= step_flag::control_command_clamped;
  }
  // Every evaluation fills to.diag; the last one is at the state reached.
  System sys{&model_, &wind_, &to.diag, cos_sign_, false, control_view(&next, t)};
  // A wind discontinuity restarts the history as part of the step: a
  // failed step keeps the old one.
  const bool restart = (flags & step_flag::wind_discontinuity) != 0u || control_jump;
  flags |= stepper_.step(sys, t, h_, from.point, to.point, restart);
  const bool failed = (flags & step_flag::error_mask) != 0u;
  if constexpr (detail::has_begin_step<Wind, Scalar>::value) wind_end_step(wind_, !failed);
  if (failed) return fail(result, flags);
  if constexpr (kQuaternion) finish_quaternion_step(from, to);
  if constexpr (kControls > 0) {
    this->actuators.advance_one_step(next);
    this->actuator_state = next;
    this->pending_clamped = false;
  }
  active_ ^= 1u;
  ++steps_;
  result.flags = flags;
  result.status = Status::ok;
  last_ = result;
  return result;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_SIMULATOR_HPP
