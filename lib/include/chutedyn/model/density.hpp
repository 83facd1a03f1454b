// The air density of the right-hand side, as a compile-time policy of the
// model (model/options.hpp):
//   ConstantDensity       the paper's constant rho (environment.rho)
//   StandardAtmosphere    the 1976 US Standard Atmosphere at the canopy's and
//                         at the payload's own altitude (lib/docs/atmosphere.md)
//   SelectableDensity     either, as Parameters::environment.atmosphere says at
//                         init (a run-time branch per evaluation)
// Each gives, per evaluation, rho S0 / 2 for the canopy and rho CDp Sp / 2
// for the payload, and at init the density the mass matrix's air is taken
// at (held constant through the drop: lib/docs/atmosphere.md says why).
#ifndef CHUTEDYN_MODEL_DENSITY_HPP
#define CHUTEDYN_MODEL_DENSITY_HPP

#include <cstdint>

#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/math/units.hpp"
#include "chutedyn/model/atmosphere.hpp"
#include "chutedyn/model/kinematics.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

template <typename Scalar>
struct DensityFactors {
  Scalar half_rho_s0;      // rho S0 / 2 at the canopy, kg/m
  Scalar half_rho_cdp_sp;  // rho CDp Sp / 2 at the payload, kg/m
};

template <typename Scalar>
class ConstantDensity {
 public:
  Status init(const Parameters<Scalar>& p) {
    if (p.environment.atmosphere != AtmosphereModel::constant_density)
      return Status::atmosphere_not_in_model;
    const Scalar rho = p.environment.air_density_kg_m3;
    const Scalar d0 = p.canopy.nominal_diameter_m;
    const Scalar s0 = kPi<Scalar> * d0 * d0 / Scalar(4);
    half_rho_s0_ = rho * s0 / Scalar(2);
    half_rho_cdp_sp_ = rho * p.payload.drag_coefficient * p.payload.reference_area_m2 / Scalar(2);
    return Status::ok;
  }
  static Scalar mass_density(const Parameters<Scalar>& p) {
    return p.environment.air_density_kg_m3;
  }
  DensityFactors<Scalar> at(const BodyFrame<Scalar>& /*f*/, std::uint32_t& /*flags*/) const {
    return {half_rho_s0_, half_rho_cdp_sp_};
  }

 private:
  Scalar half_rho_s0_ = 0;
  Scalar half_rho_cdp_sp_ = 0;
};

template <typename Scalar>
class StandardAtmosphere {
 public:
  Status init(const Parameters<Scalar>& p) {
    if (p.environment.atmosphere != AtmosphereModel::us1976) return Status::atmosphere_not_in_model;
    const Scalar d0 = p.canopy.nominal_diameter_m;
    const Scalar s0 = kPi<Scalar> * d0 * d0 / Scalar(4);
    half_s0_ = s0 / Scalar(2);
    half_cdp_sp_ = p.payload.drag_coefficient * p.payload.reference_area_m2 / Scalar(2);
    origin_altitude_msl_m_ = p.environment.origin_altitude_msl_m;
    l_ = p.payload.distance_m;
    return Status::ok;
  }
  // The origin's density.
  static Scalar mass_density(const Parameters<Scalar>& p) {
    return Us1976Atmosphere<Scalar>::at(p.environment.origin_altitude_msl_m).density_kg_m3;
  }
  // Outside the standard's range: step_flag::altitude_outside_atmosphere.
  DensityFactors<Scalar> at(const BodyFrame<Scalar>& f, std::uint32_t& flags) const {
    const Scalar z_c = f.position_m.z();
    const AtmosphereSample<Scalar> at_c =
        Us1976Atmosphere<Scalar>::at(origin_altitude_msl_m_ - z_c);
    const AtmosphereSample<Scalar> at_p =
        Us1976Atmosphere<Scalar>::at(origin_altitude_msl_m_ - (z_c + l_ * f.c22));
    flags |= (at_c.inside && at_p.inside) ? 0u : step_flag::altitude_outside_atmosphere;
    return {at_c.density_kg_m3 * half_s0_, at_p.density_kg_m3 * half_cdp_sp_};
  }

 private:
  Scalar half_s0_ = 0;      // S0 / 2
  Scalar half_cdp_sp_ = 0;  // CDp Sp / 2
  Scalar origin_altitude_msl_m_ = 0;
  Scalar l_ = 0;
};

template <typename Scalar>
class SelectableDensity {
 public:
  Status init(const Parameters<Scalar>& p) {
    standard_ = p.environment.atmosphere == AtmosphereModel::us1976;
    return standard_ ? standard_atmosphere_.init(p) : constant_.init(p);
  }
  static Scalar mass_density(const Parameters<Scalar>& p) {
    return p.environment.atmosphere == AtmosphereModel::us1976
               ? StandardAtmosphere<Scalar>::mass_density(p)
               : ConstantDensity<Scalar>::mass_density(p);
  }
  DensityFactors<Scalar> at(const BodyFrame<Scalar>& f, std::uint32_t& flags) const {
    return standard_ ? standard_atmosphere_.at(f, flags) : constant_.at(f, flags);
  }

 private:
  ConstantDensity<Scalar> constant_{};
  StandardAtmosphere<Scalar> standard_atmosphere_{};
  bool standard_ = false;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_DENSITY_HPP
