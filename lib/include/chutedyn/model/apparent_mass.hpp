// Lamb's apparent-mass coefficients of an oblate spheroid (MODEL.md section 2).
#ifndef CHUTEDYN_APPARENT_MASS_HPP
#define CHUTEDYN_APPARENT_MASS_HPP

#include <cmath>

#include "chutedyn/detail/lane_traits.hpp"
#include "chutedyn/math/trig.hpp"

namespace chutedyn {

// k1 = k2: translation across the axis; k3: along it; k1p = k2p (k1'):
// rotation about a transverse axis; k3p (k3'): about the symmetry axis.
template <typename Scalar>
struct ApparentMassCoefficients {
  Scalar k1 = 0, k3 = 0, k1p = 0, k3p = 0;
};

namespace detail {

// Series in e^2 (accurate near the sphere, used for e^2 < 1/2):
//   gamma0 = 2 sum_m c_m e^(2m) / (2m + 3),  c_0 = 1, c_m = c_(m-1) 2m / (2m + 1)
//   D = (gamma0 - alpha0) / e^2 = 3 sum_(m>=1) c_m e^(2m-2) / (2m + 3)
//   k1' = e^4 D / ((2 - e^2) (2 - (2 - e^2) D))
// 64 terms reach double precision for e^2 < 1/2.
template <typename Scalar>
ApparentMassCoefficients<Scalar> lamb_series(Scalar e2) {
  const Scalar one(1), two(2), three(3);
  Scalar c = one, power = one, gamma0 = one / three, d = 0;  // m = 0 term of gamma0 / 2
  for (int m = 1; m <= 64; ++m) {
    const Scalar sm(static_cast<Scalar>(m));
    c *= two * sm / (two * sm + one);
    const Scalar term = c * power / (two * sm + three);  // c_m e^(2m-2) / (2m+3)
    d += term;
    gamma0 += term * e2;
    power *= e2;
  }
  gamma0 *= two;
  d *= three;
  const Scalar alpha0 = one - gamma0 / two;
  ApparentMassCoefficients<Scalar> k{};
  k.k1 = alpha0 / (two - alpha0);
  k.k3 = gamma0 / (two * alpha0);
  k.k1p = e2 * e2 * d / ((two - e2) * (two - (two - e2) * d));
  return k;
}

// Closed form (accurate away from the sphere, used for e^2 >= 1/2):
//   e^2 = 1 - beta^2, r = asin(e)/e,
//   gamma0 = 2 (1 - beta r) / e^2,  alpha0 = beta (r - beta) / e^2
//   k1' = e^4 (2 - 3 beta r + beta^2) /
//         ((1 + beta^2) beta (3 r (1 + beta^2) - 7 beta + beta^3))
// (MODEL.md's k1' with a = 1, c = beta, rearranged so that nothing cancels
// as beta -> 0).
template <typename Scalar>
ApparentMassCoefficients<Scalar> lamb_closed_form(Scalar beta) {
  const Scalar one(1), two(2), three(3);
  const Scalar e2 = (one - beta) * (one + beta);
  const Scalar e = std::sqrt(e2);
  // asin(e)/e, accurate as e -> 1; the core's atan2 (trig.hpp, e >= 0), so
  // the coefficients have the same bits on every target.
  const Scalar r = trig::incidence(e, beta) / e;
  const Scalar b2 = beta * beta;
  const Scalar gamma0 = two * (one - beta * r) / e2;
  const Scalar alpha0 = beta * (r - beta) / e2;
  ApparentMassCoefficients<Scalar> k{};
  k.k1 = alpha0 / (two - alpha0);
  k.k3 = gamma0 / (two * alpha0);  // 2 - gamma0 = 2 alpha0, without the cancellation
  k.k1p = e2 * e2 * (two - three * beta * r + b2) /
          ((one + b2) * beta * (three * r * (one + b2) - Scalar(7) * beta + b2 * beta));
  return k;
}

}  // namespace detail

// Coefficients for an oblate spheroid with polar/equatorial axis ratio beta in
// (0, 1] (beta = 1: sphere), from the closed form of Lamb's integrals
// alpha0, gamma0 (MODEL.md section 2): k1 = alpha0 / (2 - alpha0),
// k3 = gamma0 / (2 - gamma0), k1' as MODEL.md, k3' = 0. Near the sphere the
// closed form cancels, so there its series is used. Call at initialisation
// only; returns zeros for beta outside (0, 1].
template <typename Scalar>
ApparentMassCoefficients<Scalar> lamb_coefficients(Scalar beta) {
  if constexpr (detail::LaneTraits<Scalar>::kLanes) {
    // Lane by lane, each the scalar coefficients.
    using L = detail::LaneTraits<Scalar>;
    ApparentMassCoefficients<Scalar> k{};
    for (int l = 0; l < L::kWidth; ++l) {
      const auto one = lamb_coefficients(L::get(beta, l));
      L::set(k.k1, l, one.k1);
      L::set(k.k3, l, one.k3);
      L::set(k.k1p, l, one.k1p);
      L::set(k.k3p, l, one.k3p);
    }
    return k;
  } else {
    if (!(beta > Scalar(0) && beta <= Scalar(1))) return ApparentMassCoefficients<Scalar>{};
    const Scalar e2 = (Scalar(1) - beta) * (Scalar(1) + beta);
    return e2 < Scalar(0.5) ? detail::lamb_series(e2) : detail::lamb_closed_form(beta);
  }
}

}  // namespace chutedyn

#endif  // CHUTEDYN_APPARENT_MASS_HPP
