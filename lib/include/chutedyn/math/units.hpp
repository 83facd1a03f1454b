// Unit conversions for the edges of the library (case files, output, the
// paper's ft/lb/ft-s data). Inside, everything is SI and radians.
#ifndef CHUTEDYN_UNITS_HPP
#define CHUTEDYN_UNITS_HPP

namespace chutedyn {

template <typename Scalar>
inline constexpr Scalar kPi = Scalar(3.14159265358979323846264338327950288L);

inline constexpr double kStandardGravity_m_s2 = 9.80665;
inline constexpr double kFootInMetres = 0.3048;          // exact
inline constexpr double kPoundInKilograms = 0.45359237;  // exact (avoirdupois)
// slug = lbf s^2 / ft, so slug ft^2 = lb * g0 * ft in kg m^2
inline constexpr double kSlugFootSquaredInKgMetreSquared =
    kPoundInKilograms * kStandardGravity_m_s2 * kFootInMetres;

template <typename Scalar>
constexpr Scalar deg_to_rad(Scalar deg) {
  return deg * (kPi<Scalar> / Scalar(180));
}
template <typename Scalar>
constexpr Scalar rad_to_deg(Scalar rad) {
  return rad * (Scalar(180) / kPi<Scalar>);
}
template <typename Scalar>
constexpr Scalar feet_to_metres(Scalar ft) {
  return ft * Scalar(kFootInMetres);
}
template <typename Scalar>
constexpr Scalar metres_to_feet(Scalar m) {
  return m / Scalar(kFootInMetres);
}
template <typename Scalar>
constexpr Scalar pounds_to_kilograms(Scalar lb) {
  return lb * Scalar(kPoundInKilograms);
}
template <typename Scalar>
constexpr Scalar slug_ft2_to_kg_m2(Scalar slug_ft2) {
  return slug_ft2 * Scalar(kSlugFootSquaredInKgMetreSquared);
}

}  // namespace chutedyn

#endif  // CHUTEDYN_UNITS_HPP
