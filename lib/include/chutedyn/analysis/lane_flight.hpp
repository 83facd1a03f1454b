// W drops of the paper's model flown at once in the lanes of one value
// (analysis/lanes.hpp), for campaigns: each lane's state, at every step, is
// the bits of its drop flown alone by
// Simulator<T, Wind, AttitudeForm::euler, Abm4, PaperModel> from t = 0
// with the same step, where LaneWind gives in each lane what that drop's
// Wind gives (LaneWindMix for WindMix; StillAir or SteadyWind of lanes).
//
// init() checks what the simulator checks (the parameters and the table of
// each drop with its own status, the wind, the step, each initial state);
// what lanes must share (analysis/lane_drops.hpp) is refused with
// Status::lanes_configuration_differs. A step flies every lane or none: its
// flags are every lane's, OR-ed, and an error in any lane fails the step
// with nothing changed (the caller then flies the drops alone, each to its
// own result). No heap, no exceptions; the object is large (kilobytes a
// lane) and holds the table its model views: not copyable.
#ifndef CHUTEDYN_ANALYSIS_LANE_FLIGHT_HPP
#define CHUTEDYN_ANALYSIS_LANE_FLIGHT_HPP

#include <cmath>
#include <cstdint>

#include "chutedyn/aero/table.hpp"
#include "chutedyn/analysis/lane_drops.hpp"
#include "chutedyn/analysis/lanes.hpp"
#include "chutedyn/core/state.hpp"
#include "chutedyn/core/state_limits.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/integrate/abm4.hpp"
#include "chutedyn/model/diagnostics.hpp"
#include "chutedyn/model/model.hpp"
#include "chutedyn/model/options.hpp"
#include "chutedyn/model/parameters.hpp"
#include "chutedyn/sim/model_system.hpp"
#include "chutedyn/sim/step_result.hpp"
#include "chutedyn/wind/source.hpp"

namespace chutedyn {

template <typename T, int W, class LaneWind>
class LaneFlight {
 public:
  using L = Lanes<T, W>;
  static constexpr int kWidth = W;

  LaneFlight() = default;
  LaneFlight(const LaneFlight&) = delete;
  LaneFlight& operator=(const LaneFlight&) = delete;

  // Drop l: params[l], *tables[l] (copied), initial[l]; one step step_s > 0
  // for all, from t = 0. The wind must outlive the flight (it is a view, as
  // LaneWindMix's drops are). On failure the flight is not initialised.
  [[nodiscard]] Status init(const Parameters<T> (&params)[W],
                            const AeroTableData<T>* const (&tables)[W],
                            const InitialState<T> (&initial)[W], T step_s, const LaneWind& wind) {
    initialised_ = false;
    Parameters<L> packed;
    Status s = pack_lanes(params, packed);
    if (s == Status::ok) s = pack_lanes(tables, table_);
    if (s == Status::ok) s = model_.init(packed, table_);
    if (s == Status::ok) s = wind_validate(wind);
    if (s == Status::ok) s = model_.set_wind_rate_interval(L(step_s));
    if (s == Status::ok) s = check_start_time(T(0), step_s);
    StateVector<L> y;
    for (int l = 0; l < W && s == Status::ok; ++l) {
      const StateVector<T> y0 = initial[l].to_vector();
      s = check_state(y0);
      set_lane(y, l, y0);
      cos_sign_.set(l, detail::cos_theta_sign(y0));
    }
    if (s != Status::ok) return s;
    wind_ = &wind;
    h_ = step_s;
    Diagnostics<L> diag;
    System sys{&model_, wind_, &diag, cos_sign_, true};
    const std::uint32_t flags = stepper_.start(sys, L(T(0)), y);
    s = status_from_flags(flags);
    if (s != Status::ok) return s;
    active_ = 0;
    current_[0].point = StepPoint<L, kStateSize>{};
    current_[0].point.y = y;
    current_[0].diag = diag;
    steps_ = 0;
    initialised_ = true;
    return Status::ok;
  }

  // One step of every lane (Simulator::step's arithmetic).
  StepResult<T> step() {
    StepResult<T> r;
    if (!initialised_) return r;
    const T t = static_cast<T>(steps_) * h_;  // Simulator::time_s() from t0 = 0
    Current& to = current_[active_ ^ 1u];
    System sys{&model_, wind_, &to.diag, cos_sign_, false};
    r.flags = stepper_.step(sys, L(t), L(h_), current_[active_].point, to.point, false);
    r.status = status_from_flags(r.flags);
    if (r.status != Status::ok) return r;
    active_ ^= 1u;
    ++steps_;
    return r;
  }

  bool initialised() const { return initialised_; }
  T time_s() const { return static_cast<T>(steps_) * h_; }
  std::uint64_t step_count() const { return steps_; }
  // Lane l's state, and the diagnostics of its last evaluation (at it).
  StateVector<T> state(int lane) const { return lane_of(current_[active_].point.y, lane); }
  Diagnostics<T> diagnostics(int lane) const {
    const Diagnostics<L>& d = current_[active_].diag;
    Diagnostics<T> r;
    r.alpha_c_rad = d.alpha_c_rad[lane];
    r.cos_theta = d.cos_theta[lane];
    r.air_velocity_c_body_m_s = lane_of(d.air_velocity_c_body_m_s, lane);
    r.air_velocity_p_body_m_s = lane_of(d.air_velocity_p_body_m_s, lane);
    r.force_body_n = lane_of(d.force_body_n, lane);
    r.moment_body_n_m = lane_of(d.moment_body_n_m, lane);
    return r;
  }

 private:
  using ModelType = Model<L, PaperModel>;
  using System = detail::ModelSystem<L, ModelType, LaneWind>;
  struct Current {
    StepPoint<L, kStateSize> point{};
    Diagnostics<L> diag{};
  };

  Current current_[2]{};
  unsigned active_ = 0;
  Abm4Stepper<L, kStateSize> stepper_{};
  T h_ = 0;
  L cos_sign_ = L(T(1));
  std::uint64_t steps_ = 0;
  const LaneWind* wind_ = nullptr;
  bool initialised_ = false;
  AeroTableData<L> table_{};
  ModelType model_{};
};

}  // namespace chutedyn

#endif  // CHUTEDYN_ANALYSIS_LANE_FLIGHT_HPP
