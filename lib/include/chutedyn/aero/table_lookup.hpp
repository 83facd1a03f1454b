// Canopy coefficients about the centroid (the paper's CNF, CTF, CMF): read
// from the table's points and the coefficients add_point converted them to
// (the paper's INITL), interpolated linearly in alpha at a cost that does not
// depend on alpha.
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
  // A view of the table (its arrays and the coefficients add_point derived,
  // aero/table.hpp): the table must outlive this object, unchanged. CM about
  // C is CM_apex - (d / D0) CN (MODEL.md section 4), d_over_d0 the
  // apex-to-centroid distance over the nominal diameter.
  Status build(const AeroTableData<Scalar>& table, Scalar d_over_d0) {
    const Status s = table.validate();
    if (s != Status::ok) return s;
    table_ = &table;
    d_over_d0_ = d_over_d0;
    last_segment_ = table.count - 2;
    last_alpha_ = table.alpha_rad[table.count - 1];
    // A uniform grid (the usual case: every 5 deg) is indexed in O(1).
    const Scalar spacing = last_alpha_ / static_cast<Scalar>(table.count - 1);
    uniform_ = true;
    for (std::size_t i = 0; i < table.count; ++i) {
      const Scalar expected = spacing * static_cast<Scalar>(i);
      if (std::abs(table.alpha_rad[i] - expected) > Scalar(1e-4) * spacing) uniform_ = false;
    }
    inv_spacing_ = Scalar(1) / spacing;
    return Status::ok;
  }
  // The table lives on: a temporary would not.
  Status build(const AeroTableData<Scalar>&& table, Scalar d_over_d0) = delete;

  // alpha in [0, pi]. Past the last table angle L the canopy is moving
  // backwards relative to the air; the table is then mirrored as for a body
  // symmetric under z -> -z about C: CN(a) = CN(pi - a), CT(a) = -CT(pi - a),
  // CM(a) = -CM(pi - a) (MODEL.md section 4 leaves this to us; derivation in
  // lib/docs/implementation.md), and beyond_table is set. Branch-free apart from the
  // choice of index method, which is fixed per table. Requires build() ok.
  AeroSample<Scalar> lookup(Scalar alpha) const {
    const AeroTableData<Scalar>& t = *table_;
    const bool beyond = alpha > last_alpha_;
    const Scalar a = beyond ? kPi<Scalar> - alpha : alpha;
    const Scalar sign = beyond ? Scalar(-1) : Scalar(1);
    const std::size_t i = uniform_ ? uniform_index(a) : searched_index(a);
    const Scalar da = a - t.alpha_rad[i];
    AeroSample<Scalar> out;
    // fused where the target fuses (detail/fused.hpp)
    out.cn = mul_add(t.cn_slope(i), da, t.cn(i));
    out.ct = sign * mul_add(t.ct_slope(i), da, t.ct(i));
    out.cm = sign * (mul_add(t.cm_apex_slope(i), da, t.cm_apex[i]) - d_over_d0_ * out.cn);
    out.beyond_table = beyond;
    return out;
  }

  std::size_t size() const { return table_ == nullptr ? 0 : table_->count; }
  bool uniform() const { return uniform_; }
  Scalar last_alpha_rad() const { return last_alpha_; }
  // The table's points, as the lookup reads them (CM about C).
  Scalar alpha_rad(std::size_t i) const { return table_->alpha_rad[i]; }
  Scalar cn(std::size_t i) const { return table_->cn(i); }
  Scalar ct(std::size_t i) const { return table_->ct(i); }
  Scalar cm(std::size_t i) const { return table_->cm_apex[i] - d_over_d0_ * table_->cn(i); }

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

  std::size_t searched_index(Scalar a) const {
    return detail::segment_index(table_->alpha_rad, table_->count, a);
  }

  const AeroTableData<Scalar>* table_ = nullptr;
  std::size_t last_segment_ = 0;
  bool uniform_ = false;
  Scalar inv_spacing_ = 0;
  Scalar last_alpha_ = 0;
  Scalar d_over_d0_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_AERO_COEFFICIENTS_HPP
