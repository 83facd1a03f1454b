// Canopy coefficients about the centroid (the paper's INITL, CNF, CTF, CMF):
// converted once from the supplied table, then interpolated linearly in
// alpha at a cost that does not depend on alpha.
#ifndef CHUTEDYN_AERO_COEFFICIENTS_HPP
#define CHUTEDYN_AERO_COEFFICIENTS_HPP

#include <cmath>
#include <cstddef>

#include "chutedyn/aero/table.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/segment_search.hpp"
#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/units.hpp"
#include "chutedyn/profile.hpp"

namespace chutedyn {

template <typename Scalar>
struct AeroSample {
  Scalar cn = 0;              // normal force coefficient (along -e_lat)
  Scalar ct = 0;              // tangential force coefficient (along -z)
  Scalar cm = 0;              // pitching moment about C (positive increases alpha)
  bool beyond_table = false;  // alpha was past the last angle: mirrored values
};

template <typename Scalar>
class AeroCoefficients {
 public:
  // INITL: CN = CL cos(a) + CD sin(a), CT = CD cos(a) - CL sin(a),
  // CM = CM_apex - (d / D0) CN. d_over_d0: apex-to-centroid distance over the
  // nominal diameter.
  Status build(const AeroTableData<Scalar>& table, Scalar d_over_d0) {
    const Status s = table.validate();
    if (s != Status::ok) return s;
    count_ = table.count;
    for (std::size_t i = 0; i < count_; ++i) {
      const Scalar a = table.alpha_rad[i];
      Scalar sa = 0, ca = 1;
      trig::sincos(a, sa, ca);  // as the right-hand side's: the same bits on every target
      alpha_[i] = a;
      cn_[i] = table.cl[i] * ca + table.cd[i] * sa;
      ct_[i] = table.cd[i] * ca - table.cl[i] * sa;
      cm_[i] = table.cm_apex[i] - d_over_d0 * cn_[i];
    }
    alpha_[0] = Scalar(0);  // validate() allowed rounding slack here
    for (std::size_t i = 0; i + 1 < count_; ++i) {
      const Scalar inv = Scalar(1) / (alpha_[i + 1] - alpha_[i]);
      dcn_[i] = (cn_[i + 1] - cn_[i]) * inv;
      dct_[i] = (ct_[i + 1] - ct_[i]) * inv;
      dcm_[i] = (cm_[i + 1] - cm_[i]) * inv;
    }
    last_alpha_ = alpha_[count_ - 1];
    last_segment_ = count_ - 2;
    // A uniform grid (the usual case: every 5 deg) is indexed in O(1).
    const Scalar spacing = last_alpha_ / static_cast<Scalar>(count_ - 1);
    uniform_ = true;
    for (std::size_t i = 0; i < count_; ++i) {
      const Scalar expected = spacing * static_cast<Scalar>(i);
      if (std::abs(alpha_[i] - expected) > Scalar(1e-4) * spacing) uniform_ = false;
    }
    inv_spacing_ = Scalar(1) / spacing;
    return Status::ok;
  }

  // alpha in [0, pi]. Past the last table angle L the canopy is moving
  // backwards relative to the air; the table is then mirrored as for a body
  // symmetric under z -> -z about C: CN(a) = CN(pi - a), CT(a) = -CT(pi - a),
  // CM(a) = -CM(pi - a) (MODEL.md section 4 leaves this to us; derivation in
  // lib/docs/implementation.md), and beyond_table is set. Branch-free apart from the
  // choice of index method, which is fixed per table.
  AeroSample<Scalar> lookup(Scalar alpha) const {
    const bool beyond = alpha > last_alpha_;
    const Scalar a = beyond ? kPi<Scalar> - alpha : alpha;
    const Scalar sign = beyond ? Scalar(-1) : Scalar(1);
    const std::size_t i = uniform_ ? uniform_index(a) : searched_index(a);
    const Scalar da = a - alpha_[i];
    AeroSample<Scalar> out;
    out.cn = mul_add(dcn_[i], da, cn_[i]);  // fused where the target fuses (detail/fused.hpp)
    out.ct = sign * mul_add(dct_[i], da, ct_[i]);
    out.cm = sign * mul_add(dcm_[i], da, cm_[i]);
    out.beyond_table = beyond;
    return out;
  }

  std::size_t size() const { return count_; }
  bool uniform() const { return uniform_; }
  Scalar last_alpha_rad() const { return last_alpha_; }
  Scalar alpha_rad(std::size_t i) const { return alpha_[i]; }
  Scalar cn(std::size_t i) const { return cn_[i]; }
  Scalar ct(std::size_t i) const { return ct_[i]; }
  Scalar cm(std::size_t i) const { return cm_[i]; }

 private:
  std::size_t uniform_index(Scalar a) const {
    Scalar x = a * inv_spacing_;
    // Clamp before converting: NaN and out-of-range values must not reach
    // the float-to-integer conversion (undefined behaviour).
    const Scalar top = static_cast<Scalar>(last_segment_);
    x = !(x >= Scalar(0)) ? Scalar(0) : x;
    x = x > top ? top : x;
    return static_cast<std::size_t>(x);
  }

  std::size_t searched_index(Scalar a) const { return detail::segment_index(alpha_, count_, a); }

  std::size_t count_ = 0;
  std::size_t last_segment_ = 0;
  bool uniform_ = false;
  Scalar inv_spacing_ = 0;
  Scalar last_alpha_ = 0;
  Scalar alpha_[kTableCapacity] = {};
  Scalar cn_[kTableCapacity] = {};
  Scalar ct_[kTableCapacity] = {};
  Scalar cm_[kTableCapacity] = {};
  Scalar dcn_[kTableCapacity] = {};
  Scalar dct_[kTableCapacity] = {};
  Scalar dcm_[kTableCapacity] = {};
};

}  // namespace chutedyn

#endif  // CHUTEDYN_AERO_COEFFICIENTS_HPP
