// The canopy's aerodynamic data as supplied: lift, drag and pitching moment
// about the apex at discrete angles of incidence (MODEL.md section 4).
#ifndef CHUTEDYN_AERO_TABLE_HPP
#define CHUTEDYN_AERO_TABLE_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/units.hpp"
#include "chutedyn/profile.hpp"

namespace chutedyn {

template <typename Scalar>
struct AeroTableData {
  std::size_t count = 0;
  Scalar alpha_rad[kTableCapacity] = {};
  Scalar cl[kTableCapacity] = {};
  Scalar cd[kTableCapacity] = {};
  Scalar cm_apex[kTableCapacity] = {};

  // Appends one point; table_too_long when the capacity is used up. Also
  // converts it (MODEL.md section 4, the paper's INITL) to the normal and
  // tangential coefficients and the slopes of the segment it closes, which
  // the simulator reads in place: a simulator initialised with a table
  // keeps a view of it (it must outlive the simulator, unchanged). Fill
  // the arrays only through add_point (validate() refuses a table whose
  // arrays were written otherwise: table_changed_outside_add_point).
  Status add_point(Scalar alpha, Scalar lift, Scalar drag, Scalar moment_apex) {
    if (count >= kTableCapacity) return Status::table_too_long;
    alpha_rad[count] = alpha;
    cl[count] = lift;
    cd[count] = drag;
    cm_apex[count] = moment_apex;
    node(alpha, lift, drag, cn_[count], ct_[count]);
    if (count > 0) segment(count - 1, dcn_[count - 1], dct_[count - 1], dcm_apex_[count - 1]);
    ++count;
    return Status::ok;
  }

  // The table's values, for the snapshot fingerprint (sim/fingerprint.hpp).
  template <class Archive>
  void configuration(Archive& a) const {
    a(static_cast<std::uint64_t>(count));
    for (std::size_t i = 0; i < count && i < kTableCapacity; ++i) {
      a(alpha_rad[i]);
      a(cl[i]);
      a(cd[i]);
      a(cm_apex[i]);
    }
  }

  // At least 2 points, finite, CD >= 0, strictly increasing angles from 0 to an end
  // in [90, 180] deg (beyond the last angle the coefficients are mirrored,
  // which needs the table to reach 90 deg; see AeroCoefficients), the
  // derived coefficients and slopes finite in Scalar too (coefficients
  // near the scalar's largest value, or two angles a rounding apart, make
  // them overflow: table_value_not_finite), and those of the points
  // (table_changed_outside_add_point).
  Status validate() const {
    if (count < 2) return Status::table_too_short;
    if (count > kTableCapacity) return Status::table_too_long;
    for (std::size_t i = 0; i < count; ++i) {
      if (!(detail::all_finite(alpha_rad[i]) && detail::all_finite(cl[i]) &&
            detail::all_finite(cd[i]) && detail::all_finite(cm_apex[i])))
        return Status::table_value_not_finite;
      // A drag coefficient below zero is thrust: a sign error, not a canopy.
      if (detail::any(cd[i] < Scalar(0))) return Status::table_drag_negative;
    }
    // In lanes, every check holds in every lane.
    using Element = typename detail::LaneTraits<Scalar>::Element;
    using std::abs;
    const Scalar pi(kPi<Element>);
    // Angles usually come from degrees: allow the rounding of that conversion.
    const Scalar slack(Element(64) * std::numeric_limits<Element>::epsilon() * kPi<Element>);
    if (detail::any(abs(alpha_rad[0]) > slack)) return Status::table_start_not_zero;
    for (std::size_t i = 1; i < count; ++i) {
      if (!detail::every(alpha_rad[i] > alpha_rad[i - 1])) return Status::table_not_monotonic;
    }
    const Scalar last = alpha_rad[count - 1];
    if (detail::any(last < pi / Scalar(2) - slack)) return Status::table_end_below_90_deg;
    if (detail::any(last > pi + slack)) return Status::table_end_above_180_deg;
    // Recomputed by the same functions as add_point's: an unchanged table
    // matches to the bit.
    for (std::size_t i = 0; i < count; ++i) {
      Scalar n = 0, t = 0;
      node(alpha_rad[i], cl[i], cd[i], n, t);
      if (!(detail::all_finite(n) && detail::all_finite(t))) return Status::table_value_not_finite;
      if (!(detail::every(n == cn_[i]) && detail::every(t == ct_[i])))
        return Status::table_changed_outside_add_point;
    }
    for (std::size_t i = 0; i + 1 < count; ++i) {
      Scalar dn = 0, dt = 0, dm = 0;
      segment(i, dn, dt, dm);
      if (!(detail::all_finite(dn) && detail::all_finite(dt) && detail::all_finite(dm)))
        return Status::table_value_not_finite;
      if (!(detail::every(dn == dcn_[i]) && detail::every(dt == dct_[i]) &&
            detail::every(dm == dcm_apex_[i])))
        return Status::table_changed_outside_add_point;
    }
    return Status::ok;
  }

  // The derived coefficients at point i (valid once validate() is ok):
  // CN = CL cos(alpha) + CD sin(alpha), CT = CD cos(alpha) - CL sin(alpha),
  // and the slopes per radian of CN, CT and CM_apex on the segment from
  // point i to point i + 1 (zero after the last point).
  Scalar cn(std::size_t i) const { return cn_[i]; }
  Scalar ct(std::size_t i) const { return ct_[i]; }
  Scalar cn_slope(std::size_t i) const { return dcn_[i]; }
  Scalar ct_slope(std::size_t i) const { return dct_[i]; }
  Scalar cm_apex_slope(std::size_t i) const { return dcm_apex_[i]; }

 private:
  static void node(Scalar alpha, Scalar lift, Scalar drag, Scalar& cn, Scalar& ct) {
    Scalar sa = 0, ca = 1;
    trig::sincos(alpha, sa, ca);  // as the right-hand side's: the same bits on every target
    cn = lift * ca + drag * sa;
    ct = drag * ca - lift * sa;
  }
  void segment(std::size_t i, Scalar& dcn, Scalar& dct, Scalar& dcm_apex) const {
    const Scalar inv = Scalar(1) / (alpha_rad[i + 1] - alpha_rad[i]);
    dcn = (cn_[i + 1] - cn_[i]) * inv;
    dct = (ct_[i + 1] - ct_[i]) * inv;
    dcm_apex = (cm_apex[i + 1] - cm_apex[i]) * inv;
  }

  Scalar cn_[kTableCapacity] = {};
  Scalar ct_[kTableCapacity] = {};
  Scalar dcn_[kTableCapacity] = {};
  Scalar dct_[kTableCapacity] = {};
  Scalar dcm_apex_[kTableCapacity] = {};
};

}  // namespace chutedyn

#endif  // CHUTEDYN_AERO_TABLE_HPP
