// The canopy's aerodynamic data as supplied: lift, drag and pitching moment
// about the apex at discrete angles of incidence (MODEL.md section 4).
#ifndef CHUTEDYN_AERO_TABLE_HPP
#define CHUTEDYN_AERO_TABLE_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "chutedyn/core/status.hpp"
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

  // Appends one point; table_too_long when the capacity is used up.
  Status add_point(Scalar alpha, Scalar lift, Scalar drag, Scalar moment_apex) {
    if (count >= kTableCapacity) return Status::table_too_long;
    alpha_rad[count] = alpha;
    cl[count] = lift;
    cd[count] = drag;
    cm_apex[count] = moment_apex;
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

  // At least 2 points, finite, strictly increasing angles from 0 to an end
  // in [90, 180] deg. (Beyond the last angle the coefficients are mirrored,
  // which needs the table to reach 90 deg; see AeroCoefficients.)
  Status validate() const {
    if (count < 2) return Status::table_too_short;
    if (count > kTableCapacity) return Status::table_too_long;
    for (std::size_t i = 0; i < count; ++i) {
      if (!(std::isfinite(alpha_rad[i]) && std::isfinite(cl[i]) && std::isfinite(cd[i]) &&
            std::isfinite(cm_apex[i])))
        return Status::table_value_not_finite;
    }
    // Angles usually come from degrees: allow the rounding of that conversion.
    const Scalar slack = Scalar(64) * std::numeric_limits<Scalar>::epsilon() * kPi<Scalar>;
    if (std::abs(alpha_rad[0]) > slack) return Status::table_start_not_zero;
    for (std::size_t i = 1; i < count; ++i) {
      if (!(alpha_rad[i] > alpha_rad[i - 1])) return Status::table_not_monotonic;
    }
    const Scalar last = alpha_rad[count - 1];
    if (last < kPi<Scalar> / Scalar(2) - slack) return Status::table_end_below_90_deg;
    if (last > kPi<Scalar> + slack) return Status::table_end_above_180_deg;
    return Status::ok;
  }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_AERO_TABLE_HPP
