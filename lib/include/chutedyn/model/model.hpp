// The right-hand side of the equations of motion (the paper's PARA), in
// named stages, each on its own page of MODEL.md:
//   kinematics          the body frame from the state (Euler or quaternion),
//                       and at the end the attitude's and position's rates
//   air data            the wind at the canopy and the payload, the
//                       air-relative velocities (AIR)
//   density             rho at each (constant or the standard atmosphere)
//   canopy loads        table or grid (FORCES), the control channels'
//                       increments (MODEL.md section 8) and the unsteady
//                       pitch damping (model/pitch_damping.hpp)
//   payload loads, weight
//   equations of motion the paper's or Kirchhoff's, solved for the accelerations
// The choices are the Options' (model/options.hpp), made at compile time.
#ifndef CHUTEDYN_MODEL_MODEL_HPP
#define CHUTEDYN_MODEL_MODEL_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/control/actuators.hpp"
#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/air_data.hpp"
#include "chutedyn/model/canopy_loads.hpp"
#include "chutedyn/model/density.hpp"
#include "chutedyn/model/diagnostics.hpp"
#include "chutedyn/model/equations_of_motion.hpp"
#include "chutedyn/model/kinematics.hpp"
#include "chutedyn/model/mass_properties.hpp"
#include "chutedyn/model/options.hpp"
#include "chutedyn/model/parameters.hpp"
#include "chutedyn/model/payload_loads.hpp"
#include "chutedyn/model/weight.hpp"
#include "chutedyn/wind/source.hpp"

namespace chutedyn {

template <typename Scalar, class Options = PaperModel>
class Model {
 public:
  using Canopy = typename Options::template Canopy<Scalar>;
  using Equations = typename Options::template Equations<Scalar>;
  using Density = typename Options::template Density<Scalar>;
  using Damping = typename damping_of<Options, Scalar>::type;

  // Validates the parameters and the aerodynamic data (AeroTableData or
  // AeroGrid, as the canopy policy takes), computes the mass properties and
  // everything else the stages hold. Nothing of this is repeated per
  // evaluation. Either data is a view: it must outlive the model (and every
  // copy of it) unchanged. On failure the model is left uninitialised.
  template <class AeroData>
  Status init(const Parameters<Scalar>& params, const AeroData& data) {
    initialised_ = false;
    Status s = params.validate();
    if (s != Status::ok) return s;
    s = density_.init(params);
    if (s != Status::ok) return s;
    // The mass matrix's included and apparent air at the density the
    // density policy says (the origin's, with the standard atmosphere).
    Parameters<Scalar> for_mass = params;
    for_mass.environment.air_density_kg_m3 = Density::mass_density(params);
    MassProperties<Scalar> mass;
    s = mass.compute(for_mass);
    if (s != Status::ok) return s;
    s = equations_.init(params, mass);
    if (s != Status::ok) return s;
    s = canopy_.init(params, data);
    if (s != Status::ok) return s;
    s = air_.init(params);
    if (s != Status::ok) return s;
    s = payload_.init(params);
    if (s != Status::ok) return s;
    s = weight_.init(params, mass);
    if (s != Status::ok) return s;
    s = damping_.init(params);
    if (s != Status::ok) return s;
    initialised_ = true;
    return Status::ok;
  }
  // A temporary table would not outlive the model.
  Status init(const Parameters<Scalar>& params, const AeroTableData<Scalar>&& table) = delete;

  // The interval of the wind's rate along the path (Kirchhoff's equations,
  // AirDataStage); the simulator sets it to its step.
  Status set_wind_rate_interval(Scalar interval_s) {
    return air_.set_wind_rate_interval(interval_s);
  }

  bool initialised() const { return initialised_; }
  const Canopy& canopy() const { return canopy_; }
  const Equations& equations() const { return equations_; }
  const Density& density() const { return density_; }
  Scalar axial_drag_coefficient() const { return canopy_.axial_drag_coefficient(); }

  // dy/dt at (t, y) with the given wind source: the paper's state
  // (StateVector) or the quaternion form's (QuaternionStateVector). Returns
  // step_flag bits; on an error bit the derivatives are not meaningful (but
  // are finite unless the state itself was not). check_finite = false
  // leaves out the final test of the derivatives for non-finite values
  // (state_not_finite), for a caller that tests what it computes from them.
  // Flattened (every stage inlined into this one body): the stages hand
  // each other small structs, which then stay in registers instead of
  // memory (bench/RESULTS.md has what this saves).
  // controls: the control channels' positions (control/actuators.hpp,
  // MODEL.md section 8); their loads join the canopy's. NoControls: the
  // paper's model, with nothing of this compiled in.
  template <class Wind, int N, class Controls = NoControls>
  [[gnu::flatten]] std::uint32_t derivatives(Scalar t_s, const Eigen::Matrix<Scalar, N, 1>& y,
                                             const Wind& wind, Eigen::Matrix<Scalar, N, 1>& dydt,
                                             Diagnostics<Scalar>& diag, bool check_finite = true,
                                             const Controls& controls = Controls{}) const {
    static_assert(N == kStateSize || N == kQuaternionStateSize,
                  "the state is StateVector or QuaternionStateVector");
    using Kinematics = KinematicsOf<Scalar, N>;
    std::uint32_t flags = 0;
    const typename Kinematics::Frame f = Kinematics::frame(y, flags);
    const bool wind_rate = Equations::kMayNeedWindRate && equations_.needs_wind_rate();
    const AirData<Scalar> air = air_.evaluate(t_s, f, wind, wind_rate, flags);
    const DensityFactors<Scalar> rho = density_.at(f, flags);
    CanopyLoads<Scalar> canopy = canopy_.loads(air.rel_c, rho.half_rho_s0, flags);
    if constexpr (Controls::kChannels > 0) {
      const Vector3<Scalar>& v = air.rel_c;
      const Scalar qs =
          rho.half_rho_s0 * mul_add(v.z(), v.z(), mul_add(v.x(), v.x(), v.y() * v.y()));
      const Loads<Scalar> control = controls.loads(t_s, qs);
      canopy.force_n += control.force_n;
      canopy.moment_n_m += control.moment_n_m;
    }
    damping_.add_to(air.rel_c, rho.half_rho_s0, y(state::p), y(state::q), canopy.moment_n_m);
    const Loads<Scalar> payload = payload_.loads(air.rel_p, rho.half_rho_cdp_sp);
    const WeightLoad<Scalar> weight = weight_.load(f);
    // (X, Y, Z) = F_g + F_c + F_p; (L, M, N) the three moments.
    const Vector3<Scalar>& g_b = weight.gravity_m_s2;
    const Scalar m = weight.mass_kg;
    const Vector3<Scalar> force(mul_add(m, g_b.x(), canopy.force_n.x()) + payload.force_n.x(),
                                mul_add(m, g_b.y(), canopy.force_n.y()) + payload.force_n.y(),
                                mul_add(m, g_b.z(), canopy.force_n.z()) + payload.force_n.z());
    const Vector3<Scalar> moment = weight.moment_n_m + canopy.moment_n_m + payload.moment_n_m;
    equations_.accelerations(f, air, force, moment, dydt);
    Kinematics::rates(f, y, dydt);
    if (check_finite) flags |= detail::all_finite(dydt.sum()) ? 0u : step_flag::state_not_finite;

    diag.alpha_c_rad = canopy.alpha_rad;
    diag.cos_theta = f.cos_theta;
    diag.air_velocity_c_body_m_s = air.rel_c;
    diag.air_velocity_p_body_m_s = air.rel_p;
    diag.force_body_n = force;
    diag.moment_body_n_m = moment;
    return flags;
  }
  // The paper's state given as any Eigen expression (a Map over the
  // caller's array, say): evaluated into a StateVector first.
  template <class Wind, class Derived>
  std::uint32_t derivatives(Scalar t_s, const Eigen::MatrixBase<Derived>& y, const Wind& wind,
                            StateVector<Scalar>& dydt, Diagnostics<Scalar>& diag) const {
    const StateVector<Scalar> state = y;
    return derivatives(t_s, state, wind, dydt, diag);
  }

 private:
  // What every evaluation reads, the canopy's data last.
  Weight<Scalar> weight_{};
  PayloadLoads<Scalar> payload_{};
  AirDataStage<Scalar> air_{};
  Equations equations_{};
  Density density_{};
  Damping damping_{};
  bool initialised_ = false;
  Canopy canopy_{};
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_MODEL_HPP
