// Effective masses and inertias of canopy + payload + included and apparent
// air, and the constant 6x6 mass matrix of the equations of motion
// (MODEL.md sections 2 and 3).
#ifndef CHUTEDYN_MASS_PROPERTIES_HPP
#define CHUTEDYN_MASS_PROPERTIES_HPP

#include <cmath>

#include "chutedyn/core/status.hpp"
#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"
#include "chutedyn/model/apparent_mass.hpp"
#include "chutedyn/model/parameters.hpp"

namespace chutedyn {

template <typename Scalar>
struct MassProperties {
  ApparentMassCoefficients<Scalar> k{};  // the coefficients used (Lamb's or the override)
  Scalar included_mass_kg = 0;           // m_e, the spheroid of air
  Scalar M1 = 0, M2 = 0, M3 = 0;         // effective masses, kg
  Scalar I1 = 0, I2 = 0, I3 = 0;         // effective inertias about C, kg m^2
  // The differences of the rotational velocity products (eq. 1), once.
  Scalar I2_minus_I3 = 0, I1_minus_I3 = 0, I2_minus_I1 = 0;
  Scalar A3 = 0;            // first moment m_p l, kg m
  Scalar body_mass_kg = 0;  // m_c + m_p: the mass that has weight
  // The air's part of M1, M2, M3: (1 + k_i) m_e, included plus apparent
  // (Kirchhoff's equations give it the air-relative velocity).
  Scalar air_mass1_kg = 0, air_mass2_kg = 0, air_mass3_kg = 0;

  // Rows (X, Y, Z, L, M, N), columns (dU, dV, dW, dP, dQ, dR) of eq. (1).
  Matrix6<Scalar> mass_matrix = Matrix6<Scalar>::Zero();
  Matrix6<Scalar> inverse_mass_matrix = Matrix6<Scalar>::Zero();
  // The inverse's only non-zero entries: the mass matrix couples U with Q
  // and V with P (through A3) and nothing else, so its inverse is two 2x2
  // blocks and two diagonal entries. Each evaluation multiplies by these
  // ten numbers instead of the 36 of the full matrix (tests check the rest
  // of the inverse is exactly zero).
  struct InverseBlocks {
    Scalar uu = 0, uq = 0, qu = 0, qq = 0;  // (dU, dQ) from (X, M)
    Scalar vv = 0, vp = 0, pv = 0, pp = 0;  // (dV, dP) from (Y, L)
    Scalar ww = 0, rr = 0;                  // dW from Z, dR from N
  } inverse{};

  // Computes everything from valid parameters; checks the two conditions
  // that make the mass matrix invertible. Call once at initialisation.
  Status compute(const Parameters<Scalar>& params);
};

// Gauss-Jordan inversion with partial pivoting of a small fixed-size matrix.
// Written out rather than taken from Eigen's LU, whose generic solver keeps
// a heap path (for large matrices) in the object code even when it is never
// taken; flight code must not even reference malloc. Returns false if a pivot
// vanishes.
template <typename Scalar, int N>
bool invert_in_place(Eigen::Matrix<Scalar, N, N>& a) {
  if constexpr (detail::LaneTraits<Scalar>::kLanes) {
    // Lane by lane (each its own pivots); false if any lane's fails.
    using L = detail::LaneTraits<Scalar>;
    for (int l = 0; l < L::kWidth; ++l) {
      Eigen::Matrix<typename L::Element, N, N> one;
      for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c)
          one(r, c) = L::get(a(r, c), l);
      if (!invert_in_place(one)) return false;
      for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c)
          L::set(a(r, c), l, one(r, c));
    }
    return true;
  } else {
    Eigen::Matrix<Scalar, N, N> inv = Eigen::Matrix<Scalar, N, N>::Identity();
    for (int col = 0; col < N; ++col) {
      int pivot = col;
      for (int r = col + 1; r < N; ++r)
        if (std::abs(a(r, col)) > std::abs(a(pivot, col))) pivot = r;
      if (!(std::abs(a(pivot, col)) > Scalar(0))) return false;
      a.row(col).swap(a.row(pivot));
      inv.row(col).swap(inv.row(pivot));
      const Scalar scale = Scalar(1) / a(col, col);
      a.row(col) *= scale;
      inv.row(col) *= scale;
      for (int r = 0; r < N; ++r) {
        if (r == col) continue;
        const Scalar f = a(r, col);
        a.row(r) -= f * a.row(col);
        inv.row(r) -= f * inv.row(col);
      }
    }
    a = inv;
    return true;
  }
}

template <typename Scalar>
Status MassProperties<Scalar>::compute(const Parameters<Scalar>& params) {
  const auto& c = params.canopy;
  const auto& p = params.payload;
  const Scalar rho = params.environment.air_density_kg_m3;

  k = c.override_apparent_mass ? c.apparent_mass : lamb_coefficients(c.ellipsoid_axis_ratio);

  const Scalar a = c.inflated_diameter_m / Scalar(2);
  const Scalar polar = c.ellipsoid_axis_ratio * a;
  included_mass_kg = rho * (Scalar(4) / Scalar(3)) * kPi<Scalar> * a * a * polar;
  const Scalar ie_eq = included_mass_kg * (a * a + polar * polar) / Scalar(5);
  const Scalar ie_ax = Scalar(2) * included_mass_kg * a * a / Scalar(5);

  const Scalar mh1 = (Scalar(1) + k.k1) * included_mass_kg;
  const Scalar mh3 = (Scalar(1) + k.k3) * included_mass_kg;
  const Scalar ih1 = (Scalar(1) + k.k1p) * ie_eq;
  const Scalar ih3 = (Scalar(1) + k.k3p) * ie_ax;

  body_mass_kg = c.mass_kg + p.mass_kg;
  const Scalar payload_transverse =
      p.inertia_equatorial_kg_m2 + p.mass_kg * p.distance_m * p.distance_m;
  air_mass1_kg = air_mass2_kg = mh1;
  air_mass3_kg = mh3;
  M1 = M2 = body_mass_kg + mh1;
  M3 = body_mass_kg + mh3;
  I1 = I2 = c.inertia_equatorial_kg_m2 + payload_transverse + ih1;
  I3 = c.inertia_axial_kg_m2 + p.inertia_axial_kg_m2 + ih3;
  if (c.plane_symmetry.enabled) {
    // The y axis's own values; the included air's spheroid is the same, its
    // apparent part along and about y is k2, k2'.
    const PlaneSymmetry<Scalar>& ps = c.plane_symmetry;
    air_mass2_kg = (Scalar(1) + ps.k2) * included_mass_kg;
    M2 = body_mass_kg + air_mass2_kg;
    I2 = ps.inertia_y_kg_m2 + payload_transverse + (Scalar(1) + ps.k2p) * ie_eq;
  }
  A3 = p.mass_kg * p.distance_m;

  // In lanes, every check holds in every lane.
  if (!detail::every(body_mass_kg > Scalar(0))) return Status::total_mass_not_positive;
  // Determinant of the (U, Q) and (V, P) blocks; checked relative to the
  // product so that rounding cannot make a singular matrix look invertible.
  if (!detail::every(M1 * I2 - A3 * A3 >
                     Scalar(16) * Eigen::NumTraits<Scalar>::epsilon() * M1 * I2) ||
      !detail::every(M2 * I1 - A3 * A3 >
                     Scalar(16) * Eigen::NumTraits<Scalar>::epsilon() * M2 * I1))
    return Status::pitch_coupling_singular;
  if (!detail::every(I3 > Scalar(0))) return Status::axial_inertia_not_positive;
  I2_minus_I3 = I2 - I3;
  I1_minus_I3 = I1 - I3;
  I2_minus_I1 = I2 - I1;

  mass_matrix.setZero();
  mass_matrix(0, 0) = M1;
  mass_matrix(0, 4) = A3;
  mass_matrix(1, 1) = M2;
  mass_matrix(1, 3) = -A3;
  mass_matrix(2, 2) = M3;
  mass_matrix(3, 1) = -A3;
  mass_matrix(3, 3) = I1;
  mass_matrix(4, 0) = A3;
  mass_matrix(4, 4) = I2;
  mass_matrix(5, 5) = I3;
  // Inverted once; each evaluation is then a product.
  inverse_mass_matrix = mass_matrix;
  if (!invert_in_place(inverse_mass_matrix)) return Status::pitch_coupling_singular;
  const Matrix6<Scalar>& inv = inverse_mass_matrix;
  inverse.uu = inv(0, 0);
  inverse.uq = inv(0, 4);
  inverse.qu = inv(4, 0);
  inverse.qq = inv(4, 4);
  inverse.vv = inv(1, 1);
  inverse.vp = inv(1, 3);
  inverse.pv = inv(3, 1);
  inverse.pp = inv(3, 3);
  inverse.ww = inv(2, 2);
  inverse.rr = inv(5, 5);
  return Status::ok;
}

template <typename Scalar>
Status Parameters<Scalar>::validate() const {
  const Status fields = validate_fields();
  if (fields != Status::ok) return fields;
  MassProperties<Scalar> mass;
  return mass.compute(*this);
}

}  // namespace chutedyn

#endif  // CHUTEDYN_MASS_PROPERTIES_HPP
