// Aerodynamic data over two angles, for canopies symmetric about their x-z
// plane only (drive slots, gliding canopies; lib/docs/plane_symmetry.md):
// force and moment coefficients in body axes over the incidence alpha and
// the azimuth of the lateral air-relative velocity around the z axis.
//
// The arrays are the caller's (a const table in flash, say): the model keeps
// a view, never a copy, so the table's size is not bounded by the
// simulator's storage. They must outlive the simulator and must not change
// after init (the snapshot fingerprint is taken there).
#ifndef CHUTEDYN_AERO_GRID_HPP
#define CHUTEDYN_AERO_GRID_HPP

#include <cmath>
#include <cstddef>
#include <limits>

#include "chutedyn/aero/table.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/fused.hpp"
#include "chutedyn/detail/segment_search.hpp"
#include "chutedyn/math/trig.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"

namespace chutedyn {

// One grid point. Force = q S0 (cx, cy, cz) along the body axes; moment
// about the apex = q S0 D0 (cl, cm, cn) about the body axes (q = rho V^2 / 2
// at the centroid, V its airspeed). The axisymmetric table of MODEL.md
// section 4 at azimuth az is cx = -CN cos az, cy = -CN sin az, cz = -CT,
// cl = CM sin az, cm = -CM cos az, cn = 0 (CN, CT from CL, CD at alpha;
// CM about the apex).
template <typename Scalar>
struct AeroGridPoint {
  Scalar cx = 0, cy = 0, cz = 0;
  Scalar cl_apex = 0, cm_apex = 0, cn_apex = 0;
};

// At most this many angles per axis: the segment search's iteration count
// (log2 of it) is fixed by the table, not by the query.
inline constexpr std::size_t kAeroGridAxisLimit = 1024;

// A view over the caller's arrays. alpha: strictly increasing from 0 to an
// end in [90, 180] deg (beyond it the data are mirrored as the
// single-angle table's). azimuth: strictly increasing from 0 to 180 deg,
// the angle from body x toward body y of the centroid's lateral velocity
// relative to the air; negative azimuths are the mirror image in the x-z
// plane. points: alpha_count * azimuth_count, alpha-major
// (points[i * azimuth_count + j] at alpha[i], azimuth[j]).
template <typename Scalar>
struct AeroGrid {
  const Scalar* alpha_rad = nullptr;
  std::size_t alpha_count = 0;
  const Scalar* azimuth_rad = nullptr;
  std::size_t azimuth_count = 0;
  const AeroGridPoint<Scalar>* points = nullptr;

  const AeroGridPoint<Scalar>& at(std::size_t i_alpha, std::size_t i_azimuth) const {
    return points[i_alpha * azimuth_count + i_azimuth];
  }

  // The grid's values (not its addresses: the same data elsewhere in
  // memory restore the same snapshots), for the snapshot fingerprint.
  // Valid grids only (init validates first).
  template <class Archive>
  void configuration(Archive& a) const {
    a(static_cast<std::uint64_t>(alpha_count));
    a(static_cast<std::uint64_t>(azimuth_count));
    for (std::size_t i = 0; i < alpha_count; ++i)
      a(alpha_rad[i]);
    for (std::size_t j = 0; j < azimuth_count; ++j)
      a(azimuth_rad[j]);
    for (std::size_t k = 0; k < alpha_count * azimuth_count; ++k) {
      const AeroGridPoint<Scalar>& c = points[k];
      for (Scalar v : {c.cx, c.cy, c.cz, c.cl_apex, c.cm_apex, c.cn_apex})
        a(v);
    }
  }

  Status validate() const {
    if (alpha_rad == nullptr || azimuth_rad == nullptr || points == nullptr || alpha_count < 2 ||
        azimuth_count < 2 || alpha_count > kAeroGridAxisLimit || azimuth_count > kAeroGridAxisLimit)
      return Status::aero_grid_shape_invalid;
    Scalar scale = 1;  // the largest coefficient, for the equality checks
    for (std::size_t i = 0; i < alpha_count; ++i) {
      if (!std::isfinite(alpha_rad[i])) return Status::aero_grid_value_not_finite;
      for (std::size_t j = 0; j < azimuth_count; ++j) {
        const AeroGridPoint<Scalar>& c = at(i, j);
        for (Scalar v : {c.cx, c.cy, c.cz, c.cl_apex, c.cm_apex, c.cn_apex}) {
          if (!std::isfinite(v)) return Status::aero_grid_value_not_finite;
          scale = std::abs(v) > scale ? std::abs(v) : scale;
        }
      }
    }
    for (std::size_t j = 0; j < azimuth_count; ++j)
      if (!std::isfinite(azimuth_rad[j])) return Status::aero_grid_value_not_finite;
    // Angles usually come from degrees: allow the rounding of that conversion.
    const Scalar slack = Scalar(64) * std::numeric_limits<Scalar>::epsilon() * kPi<Scalar>;
    const Scalar last_alpha = alpha_rad[alpha_count - 1];
    if (std::abs(alpha_rad[0]) > slack || last_alpha < kPi<Scalar> / Scalar(2) - slack ||
        last_alpha > kPi<Scalar> + slack || !increasing(alpha_rad, alpha_count))
      return Status::aero_grid_alpha_invalid;
    if (std::abs(azimuth_rad[0]) > slack ||
        std::abs(azimuth_rad[azimuth_count - 1] - kPi<Scalar>) > slack ||
        !increasing(azimuth_rad, azimuth_count))
      return Status::aero_grid_azimuth_invalid;
    // Coefficients computed from formulas (cos 180 deg) carry rounding.
    const Scalar tolerance = Scalar(1024) * std::numeric_limits<Scalar>::epsilon() * scale;
    const auto same = [&](Scalar a, Scalar b) { return std::abs(a - b) <= tolerance; };
    // Along the axis (alpha = 0, and 180 deg if the grid reaches it) the
    // azimuth is undefined: the data must not depend on it.
    const bool reaches_180 = std::abs(last_alpha - kPi<Scalar>) <= slack;
    for (std::size_t i : {std::size_t(0), alpha_count - 1}) {
      if (i != 0 && !reaches_180) continue;
      for (std::size_t j = 1; j < azimuth_count; ++j) {
        const AeroGridPoint<Scalar>&a = at(i, 0), &b = at(i, j);
        if (!(same(a.cx, b.cx) && same(a.cy, b.cy) && same(a.cz, b.cz) &&
              same(a.cl_apex, b.cl_apex) && same(a.cm_apex, b.cm_apex) &&
              same(a.cn_apex, b.cn_apex)))
          return Status::aero_grid_pole_not_unique;
      }
    }
    // In the plane of symmetry (azimuth 0 and 180 deg) the side force,
    // rolling and yawing moments are their own mirror images: zero.
    for (std::size_t i = 0; i < alpha_count; ++i) {
      for (std::size_t j : {std::size_t(0), azimuth_count - 1}) {
        const AeroGridPoint<Scalar>& c = at(i, j);
        if (!(same(c.cy, 0) && same(c.cl_apex, 0) && same(c.cn_apex, 0)))
          return Status::aero_grid_not_plane_symmetric;
      }
    }
    return Status::ok;
  }

 private:
  static bool increasing(const Scalar* x, std::size_t n) {
    for (std::size_t i = 1; i < n; ++i)
      if (!(x[i] > x[i - 1])) return false;
    return true;
  }
};

// The axisymmetric table (MODEL.md section 4) as grid points, at the
// table's angles and the given azimuths: a start for data with drive
// slots' increments, and the limiting case the tests fly. points holds
// table.count * azimuth_count entries (alpha-major); the grid's alpha
// array is table.alpha_rad. Validates the table (its statuses).
template <typename Scalar>
Status axisymmetric_grid_points(const AeroTableData<Scalar>& table, const Scalar* azimuth_rad,
                                std::size_t azimuth_count, AeroGridPoint<Scalar>* points) {
  const Status s = table.validate();
  if (s != Status::ok) return s;
  if (azimuth_rad == nullptr || points == nullptr) return Status::aero_grid_shape_invalid;
  for (std::size_t i = 0; i < table.count; ++i) {
    const Scalar cn = table.cn(i), ct = table.ct(i);
    for (std::size_t j = 0; j < azimuth_count; ++j) {
      Scalar sz = 0, cz = 1;
      trig::sincos(azimuth_rad[j], sz, cz);
      AeroGridPoint<Scalar>& c = points[i * azimuth_count + j];
      c.cx = -cn * cz;
      c.cy = -cn * sz;
      c.cz = -ct;
      c.cl_apex = table.cm_apex[i] * sz;
      c.cm_apex = -table.cm_apex[i] * cz;
      c.cn_apex = 0;
    }
  }
  return Status::ok;
}

// Coefficients about the centroid C, in body axes.
template <typename Scalar>
struct AeroGridSample {
  Vector3<Scalar> force = Vector3<Scalar>::Zero();   // F / (q S0)
  Vector3<Scalar> moment = Vector3<Scalar>::Zero();  // M_C / (q S0 D0)
  bool beyond_table = false;                         // alpha past the last angle: mirrored
};

namespace detail {
// One axis of a grid (its angles start at 0): the segment holding a value
// and the fraction within it, held to [0, 1] (NaN and rounding past the
// ends must not extrapolate; the model's angles are in range). Evenly
// spaced angles (to rounding: 64 ulps of the last) are indexed directly,
// others by the fixed-length search; the choice is made once per grid, so
// the cost is the same for every query.
template <typename Scalar>
class GridAxis {
 public:
  void build(const Scalar* x, std::size_t n) {
    x_ = x;
    n_ = n;
    const Scalar spacing = x[n - 1] / static_cast<Scalar>(n - 1);
    const Scalar tolerance = Scalar(64) * std::numeric_limits<Scalar>::epsilon() * x[n - 1];
    uniform_ = true;
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(x[i] - spacing * static_cast<Scalar>(i)) > tolerance) uniform_ = false;
    inv_spacing_ = Scalar(1) / spacing;
    top_ = static_cast<Scalar>(n - 2);
  }

  void locate(Scalar a, std::size_t& i, Scalar& t) const {
    if (uniform_) {
      Scalar u = a * inv_spacing_;
      u = !(u >= Scalar(0)) ? Scalar(0) : u;  // before the conversion: NaN, negative
      u = u > top_ ? top_ : u;
      i = static_cast<std::size_t>(u);
    } else {
      i = segment_index(x_, n_, a);
    }
    const Scalar f = (a - x_[i]) / (x_[i + 1] - x_[i]);
    t = !(f > Scalar(0)) ? Scalar(0) : (f > Scalar(1) ? Scalar(1) : f);
  }

  bool uniform() const { return uniform_; }

 private:
  const Scalar* x_ = nullptr;
  std::size_t n_ = 0;
  bool uniform_ = false;
  Scalar inv_spacing_ = 0;
  Scalar top_ = 0;
};
}  // namespace detail

// The lookup: bilinear in (alpha, |azimuth|), then the moment moved from
// the apex to C, then the mirror images. The same operations for every
// query: two cells located (directly on evenly spaced angles, else by
// fixed-length searches), 24 loads, no branch on the data.
template <typename Scalar>
class AeroGridLookup {
 public:
  // Validates the grid and keeps the view. d_over_d0: apex-to-centroid
  // distance over the nominal diameter (the apex is at -d on the z axis).
  Status build(const AeroGrid<Scalar>& grid, Scalar d_over_d0) {
    const Status s = grid.validate();
    if (s != Status::ok) return s;
    grid_ = grid;
    d_over_d0_ = d_over_d0;
    alpha_.build(grid.alpha_rad, grid.alpha_count);
    azimuth_.build(grid.azimuth_rad, grid.azimuth_count);
    return Status::ok;
  }

  const AeroGrid<Scalar>& grid() const { return grid_; }
  // Whether each axis is indexed directly (evenly spaced angles).
  bool uniform_alpha() const { return alpha_.uniform(); }
  bool uniform_azimuth() const { return azimuth_.uniform(); }

  // alpha in [0, pi]; (lateral_x, lateral_y): the centroid's lateral
  // velocity relative to the air, whose direction is the azimuth (zero
  // vector: azimuth 0, where the data do not depend on it). Beyond the last
  // angle L, as the single-angle table: the body taken as symmetric under
  // z -> -z about C, the data at pi - alpha with cz, cl, cm negated. A
  // negative lateral_y: the mirror image, cy, cl, cn negated.
  AeroGridSample<Scalar> lookup(Scalar alpha, Scalar lateral_x, Scalar lateral_y) const {
    const Scalar last = grid_.alpha_rad[grid_.alpha_count - 1];
    const bool beyond = alpha > last;
    const Scalar a = beyond ? kPi<Scalar> - alpha : alpha;
    const Scalar azimuth = trig::incidence(std::abs(lateral_y), lateral_x);  // [0, pi]
    const Scalar z_sign = beyond ? Scalar(-1) : Scalar(1);
    const Scalar y_sign = lateral_y < Scalar(0) ? Scalar(-1) : Scalar(1);

    std::size_t i = 0, j = 0;
    Scalar s = 0, t = 0;
    alpha_.locate(a, i, s);
    azimuth_.locate(azimuth, j, t);
    const Scalar w00 = (Scalar(1) - s) * (Scalar(1) - t), w01 = (Scalar(1) - s) * t,
                 w10 = s * (Scalar(1) - t), w11 = s * t;
    const AeroGridPoint<Scalar>&p00 = grid_.at(i, j), &p01 = grid_.at(i, j + 1),
          &p10 = grid_.at(i + 1, j), &p11 = grid_.at(i + 1, j + 1);
    // Sums of products by mul_add (fused where the target fuses, detail/fused.hpp).
    const auto mix = [&](Scalar AeroGridPoint<Scalar>::*c) {
      return mul_add(w01, p01.*c, w00 * p00.*c) + mul_add(w11, p11.*c, w10 * p10.*c);
    };
    const Scalar cx = mix(&AeroGridPoint<Scalar>::cx), cy = mix(&AeroGridPoint<Scalar>::cy);
    // Moment about C = moment about the apex + (0, 0, -d) x F.
    const Scalar cl = mul_add(d_over_d0_, cy, mix(&AeroGridPoint<Scalar>::cl_apex));
    const Scalar cm = mul_add(-d_over_d0_, cx, mix(&AeroGridPoint<Scalar>::cm_apex));
    AeroGridSample<Scalar> out;
    out.force = Vector3<Scalar>(cx, y_sign * cy, z_sign * mix(&AeroGridPoint<Scalar>::cz));
    out.moment = Vector3<Scalar>(z_sign * y_sign * cl, z_sign * cm,
                                 y_sign * mix(&AeroGridPoint<Scalar>::cn_apex));
    out.beyond_table = beyond;
    return out;
  }

 private:
  AeroGrid<Scalar> grid_{};
  Scalar d_over_d0_ = 0;
  detail::GridAxis<Scalar> alpha_{}, azimuth_{};
};

}  // namespace chutedyn

#endif  // CHUTEDYN_AERO_GRID_HPP
