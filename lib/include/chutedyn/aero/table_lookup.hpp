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
  Scalar cn = 0;                  // normal force coefficient (along -e_lat)
  Scalar ct = 0;                  // tangential force coefficient (along -z)
  Scalar cm = 0;                  // pitching moment about C (positive increases alpha)
  MaskOf<Scalar> beyond_table{};  // alpha was past the last angle: mirrored values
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
    // A uniform grid (the usual case: every 5 deg) is indexed in O(1). In
    // lanes, each lane's table is judged as it would be alone.
    const Scalar spacing = last_alpha_ / static_cast<Scalar>(table.count - 1);
    using std::abs;
    uniform_ = detail::LaneTraits<Scalar>::all_true();
    for (std::size_t i = 0; i < table.count; ++i) {
      const Scalar expected = spacing * static_cast<Scalar>(i);
      uniform_ =
          detail::both(uniform_, !(abs(table.alpha_rad[i] - expected) > Scalar(1e-4) * spacing));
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
  // In lanes, each lane's segment is found in its own table and gathered.
  AeroSample<Scalar> lookup(Scalar alpha) const {
    const AeroTableData<Scalar>& t = *table_;
    const MaskOf<Scalar> beyond = alpha > last_alpha_;
    const Scalar a = choose_lazy(
        beyond, [&] { return Scalar(kPi<Element>) - alpha; }, [&] { return alpha; });
    const Scalar sign = choose_lazy(
        beyond, [] { return Scalar(-1); }, [] { return Scalar(1); });
    // The segment's point: in lanes, each lane's from its own table.
    Scalar alpha_i, cn_slope, cn, ct_slope, ct, cm_slope, cm;
    if constexpr (detail::LaneTraits<Scalar>::kLanes) {
      using L = detail::LaneTraits<Scalar>;
      alpha_i = cn_slope = cn = ct_slope = ct = cm_slope = cm = a;
      for (int l = 0; l < L::kWidth; ++l) {
        const Element al = L::get(a, l);
        const std::size_t i = uniform_[l]
                                  ? uniform_index_of(al, L::get(inv_spacing_, l), last_segment_)
                                  : detail::segment_index_of_lane(t.alpha_rad, t.count, al, l);
        L::set(alpha_i, l, L::get(t.alpha_rad[i], l));
        L::set(cn_slope, l, L::get(t.cn_slope(i), l));
        L::set(cn, l, L::get(t.cn(i), l));
        L::set(ct_slope, l, L::get(t.ct_slope(i), l));
        L::set(ct, l, L::get(t.ct(i), l));
        L::set(cm_slope, l, L::get(t.cm_apex_slope(i), l));
        L::set(cm, l, L::get(t.cm_apex[i], l));
      }
    } else {
      const std::size_t i = uniform_ ? uniform_index(a) : searched_index(a);
      alpha_i = t.alpha_rad[i];
      cn_slope = t.cn_slope(i);
      cn = t.cn(i);
      ct_slope = t.ct_slope(i);
      ct = t.ct(i);
      cm_slope = t.cm_apex_slope(i);
      cm = t.cm_apex[i];
    }
    const Scalar da = a - alpha_i;
    AeroSample<Scalar> out;
    // fused where the target fuses (detail/fused.hpp)
    out.cn = mul_add(cn_slope, da, cn);
    out.ct = sign * mul_add(ct_slope, da, ct);
    out.cm = sign * (mul_add(cm_slope, da, cm) - d_over_d0_ * out.cn);
    out.beyond_table = beyond;
    return out;
  }

  std::size_t size() const { return table_ == nullptr ? 0 : table_->count; }
  MaskOf<Scalar> uniform() const { return uniform_; }
  Scalar last_alpha_rad() const { return last_alpha_; }
  // The table's points, as the lookup reads them (CM about C).
  Scalar alpha_rad(std::size_t i) const { return table_->alpha_rad[i]; }
  Scalar cn(std::size_t i) const { return table_->cn(i); }
  Scalar ct(std::size_t i) const { return table_->ct(i); }
  Scalar cm(std::size_t i) const { return table_->cm_apex[i] - d_over_d0_ * table_->cn(i); }

 private:
  using Element = typename detail::LaneTraits<Scalar>::Element;

  std::size_t uniform_index(Scalar a) const {
    return uniform_index_of(a, inv_spacing_, last_segment_);
  }
  static std::size_t uniform_index_of(Element a, Element inv_spacing, std::size_t last_segment) {
    Element x = a * inv_spacing;
    // Clamp before converting: NaN and out-of-range values must not reach
    // the float-to-integer conversion (undefined behaviour).
    const Element top = static_cast<Element>(last_segment);
    x = !(x >= Element(0)) ? Element(0) : x;
    x = x > top ? top : x;
    return static_cast<std::size_t>(x);
  }

  std::size_t searched_index(Scalar a) const {
    return detail::segment_index(table_->alpha_rad, table_->count, a);
  }

  const AeroTableData<Scalar>* table_ = nullptr;
  std::size_t last_segment_ = 0;
  MaskOf<Scalar> uniform_{};
  Scalar inv_spacing_ = 0;
  Scalar last_alpha_ = 0;
  Scalar d_over_d0_ = 0;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_AERO_COEFFICIENTS_HPP
