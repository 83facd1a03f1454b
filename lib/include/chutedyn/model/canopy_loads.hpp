// The canopy-loads stage (MODEL.md section 4): the aerodynamic force on the
// canopy at C and its moment about C, from the air-relative velocity of C,
// as a compile-time policy of the model (model/options.hpp):
//   TableCanopy       the single-angle table (the paper's CL, CD, CM_apex
//                     against the incidence, aero/table.hpp)
//   GridCanopy        coefficients over the incidence and the cross-flow's
//                     azimuth (aero/grid.hpp, lib/docs/plane_symmetry.md)
//   SelectableCanopy  either, as the data given to init say (a run-time
//                     branch per evaluation)
// All share the incidence and the dynamic pressure:
//   s_c = |(u_c, v_c)|, alpha_c = atan2(s_c, w_c) in [0, pi], q_c S0 = rho S0 V_c^2 / 2.
#ifndef CHUTEDYN_MODEL_CANOPY_LOADS_HPP
#define CHUTEDYN_MODEL_CANOPY_LOADS_HPP

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "chutedyn/aero/grid.hpp"
#include "chutedyn/aero/table.hpp"
#include "chutedyn/aero/table_lookup.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/model/loads.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

template <typename Scalar>
struct CanopyLoads : Loads<Scalar> {
  Scalar alpha_rad;  // the incidence at C
};

namespace detail {
// The incidence and q_c S0 of an air-relative velocity.
template <typename Scalar>
struct CanopyAir {
  Scalar lateral;  // s_c
  Scalar alpha;    // alpha_c
  Scalar qs;       // q_c S0

  CanopyAir(const Vector3<Scalar>& rel_c, Scalar half_rho_s0) {
    const Scalar lateral2 = mul_add(rel_c.x(), rel_c.x(), rel_c.y() * rel_c.y());
    using std::sqrt;
    lateral = sqrt(lateral2);
    const Scalar speed2 = mul_add(rel_c.z(), rel_c.z(), lateral2);
    alpha = trig::incidence(lateral, rel_c.z());
    qs = half_rho_s0 * speed2;
  }
};
}  // namespace detail

template <typename Scalar>
class TableCanopy {
 public:
  using Data = AeroTableData<Scalar>;

  // The table is a view (aero/table_lookup.hpp): it must outlive the model
  // and not change.
  Status init(const Parameters<Scalar>& p, const AeroTableData<Scalar>& table) {
    const auto& c = p.canopy;
    d0_ = c.nominal_diameter_m;
    return aero_.build(table, c.apex_to_centroid_m / c.nominal_diameter_m);
  }
  Status init(const Parameters<Scalar>& p, const AeroTableData<Scalar>&& table) = delete;
  // F_c = -q_c S0 (CN e_lat + CT e_z), M_c = q_c S0 D0 CM (e_lat x e_z), with
  // e_lat = (u_c, v_c) / s_c, taken as zero when s_c = 0 (the force is then
  // axial and the moment zero). Past the last table angle:
  // step_flag::table_range_left.
  CanopyLoads<Scalar> loads(const Vector3<Scalar>& rel_c, Scalar half_rho_s0,
                            std::uint32_t& flags) const {
    const detail::CanopyAir<Scalar> air(rel_c, half_rho_s0);
    const Scalar zero(0);
    const Scalar inv_lateral = choose_lazy(
        air.lateral > zero, [&] { return Scalar(1) / air.lateral; }, [&] { return zero; });
    const Scalar ex = rel_c.x() * inv_lateral, ey = rel_c.y() * inv_lateral;
    const AeroSample<Scalar> coef = aero_.lookup(air.alpha);
    flags |= detail::flag_if(coef.beyond_table, step_flag::table_range_left);
    const Scalar qs = air.qs;
    CanopyLoads<Scalar> out;
    out.force_n = Vector3<Scalar>(-qs * coef.cn * ex, -qs * coef.cn * ey, -qs * coef.ct);
    const Scalar qsd_cm = qs * d0_ * coef.cm;
    out.moment_n_m = Vector3<Scalar>(qsd_cm * ey, -qsd_cm * ex, zero);
    out.alpha_rad = air.alpha;
    return out;
  }
  // CT at alpha = 0: the drag coefficient in axial flow.
  Scalar axial_drag_coefficient() const { return aero_.ct(0); }
  const AeroCoefficients<Scalar>& table() const { return aero_; }

 private:
  Scalar d0_ = 0;
  AeroCoefficients<Scalar> aero_{};
};

template <typename Scalar>
class GridCanopy {
 public:
  using Data = AeroGrid<Scalar>;

  // The grid is a view of the caller's arrays: they must outlive the model
  // and not change.
  Status init(const Parameters<Scalar>& p, const AeroGrid<Scalar>& grid) {
    const auto& c = p.canopy;
    d0_ = c.nominal_diameter_m;
    return grid_.build(grid, c.apex_to_centroid_m / c.nominal_diameter_m);
  }
  // F_c = q_c S0 (cx, cy, cz), M_c = q_c S0 D0 (cl, cm, cn) about C (the
  // lookup moves the apex moment to C and mirrors).
  CanopyLoads<Scalar> loads(const Vector3<Scalar>& rel_c, Scalar half_rho_s0,
                            std::uint32_t& flags) const {
    const detail::CanopyAir<Scalar> air(rel_c, half_rho_s0);
    const AeroGridSample<Scalar> coef = grid_.lookup(air.alpha, rel_c.x(), rel_c.y());
    flags |= detail::flag_if(coef.beyond_table, step_flag::table_range_left);
    CanopyLoads<Scalar> out;
    out.force_n = air.qs * coef.force;
    out.moment_n_m = (air.qs * d0_) * coef.moment;
    out.alpha_rad = air.alpha;
    return out;
  }
  Scalar axial_drag_coefficient() const { return -grid_.grid().at(0, 0).cz; }
  const AeroGridLookup<Scalar>& grid() const { return grid_; }

 private:
  Scalar d0_ = 0;
  AeroGridLookup<Scalar> grid_{};
};

template <typename Scalar>
class SelectableCanopy {
 public:
  Status init(const Parameters<Scalar>& p, const AeroTableData<Scalar>& table) {
    two_angle_ = false;
    return table_.init(p, table);
  }
  Status init(const Parameters<Scalar>& p, const AeroTableData<Scalar>&& table) = delete;
  Status init(const Parameters<Scalar>& p, const AeroGrid<Scalar>& grid) {
    two_angle_ = true;
    return grid_.init(p, grid);
  }
  CanopyLoads<Scalar> loads(const Vector3<Scalar>& rel_c, Scalar half_rho_s0,
                            std::uint32_t& flags) const {
    return two_angle_ ? grid_.loads(rel_c, half_rho_s0, flags)
                      : table_.loads(rel_c, half_rho_s0, flags);
  }
  Scalar axial_drag_coefficient() const {
    return two_angle_ ? grid_.axial_drag_coefficient() : table_.axial_drag_coefficient();
  }
  bool two_angle() const { return two_angle_; }
  const AeroCoefficients<Scalar>& table() const { return table_.table(); }
  const AeroGridLookup<Scalar>& grid() const { return grid_.grid(); }

 private:
  TableCanopy<Scalar> table_{};
  GridCanopy<Scalar> grid_{};
  bool two_angle_ = false;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_MODEL_CANOPY_LOADS_HPP
