// Air density that varies with altitude: the 1976 US Standard Atmosphere
// from -5 km to 20 km geometric altitude (lib/docs/atmosphere.md).
//
// Why: the paper holds the density constant, which is right for its 30 s
// drops; over a drop of several kilometres the density halves every 6-7 km
// and the descent rate follows it (terminal velocity goes as 1/sqrt(rho)).
//
// The standard's two lowest layers, in geopotential altitude
// H = r0 h / (r0 + h) (r0 = 6356766 m):
//   troposphere, H < 11 km: T = 288.15 K - 6.5 K/km H,
//                           p = 101325 Pa (T / 288.15 K)^(g0 / (6.5 K/km R))
//   tropopause,  H >= 11 km: T = 216.65 K,
//                           p = p11 exp(-g0 (H - 11 km) / (R 216.65 K))
// with g0 = 9.80665 m/s^2, R = R* / M0 = 8.31432 / 0.0289644 J/(kg K) and
// p11 = 22632.06397 Pa (the troposphere's p at 11 km); rho = p / (R T).
// Both layers are computed and one selected, so the cost is the same at
// every altitude; exp and log are the project's deterministic ones
// (deterministic_math.hpp), so the density has the same bits on every
// IEEE target.
#ifndef CHUTEDYN_ATMOSPHERE_HPP
#define CHUTEDYN_ATMOSPHERE_HPP

#include <cstdint>

#include "chutedyn/math/deterministic_math.hpp"

namespace chutedyn {

// Which density the model uses. The paper's constant density is the default.
enum class AtmosphereModel : std::uint8_t {
  constant_density = 0,  // EnvironmentParameters::air_density_kg_m3 everywhere
  us1976 = 1,            // 1976 US Standard Atmosphere at h = origin altitude - z1
};

template <typename Scalar>
struct AtmosphereSample {
  Scalar density_kg_m3 = 0;
  Scalar temperature_k = 0;
  Scalar pressure_pa = 0;
  bool inside = false;  // altitude within [min_altitude_m, max_altitude_m]
};

template <typename Scalar>
struct Us1976Atmosphere {
  static constexpr Scalar min_altitude_m = Scalar(-5000);
  static constexpr Scalar max_altitude_m = Scalar(20000);

  // The standard at geometric altitude h above mean sea level. Outside the
  // range (or for NaN) inside is false and the values are those at the
  // nearest end, finite, so a rejected evaluation stays finite.
  static AtmosphereSample<Scalar> at(Scalar h_m) {
    constexpr Scalar r0 = Scalar(6356766.0);
    constexpr Scalar g0 = Scalar(9.80665);
    constexpr Scalar gas_constant = Scalar(8.31432 / 0.0289644);  // J/(kg K)
    constexpr Scalar t0 = Scalar(288.15), p0 = Scalar(101325.0);
    constexpr Scalar lapse = Scalar(0.0065);  // K/m, temperature falling
    constexpr Scalar h_tropopause = Scalar(11000.0);
    constexpr Scalar t11 = Scalar(216.65), p11 = Scalar(22632.06397346295);
    constexpr Scalar exponent = Scalar(9.80665 / (0.0065 * (8.31432 / 0.0289644)));
    AtmosphereSample<Scalar> s;
    s.inside = h_m >= min_altitude_m && h_m <= max_altitude_m;
    const Scalar h =
        !(h_m >= min_altitude_m) ? min_altitude_m : (h_m > max_altitude_m ? max_altitude_m : h_m);
    const Scalar geopotential = r0 * h / (r0 + h);
    const Scalar t_low = t0 - lapse * geopotential;
    const Scalar p_low = p0 * det::exp(exponent * det::log(t_low / t0));
    const Scalar p_high =
        p11 * det::exp(-g0 * (geopotential - h_tropopause) / (gas_constant * t11));
    const bool high = geopotential >= h_tropopause;
    s.temperature_k = high ? t11 : t_low;
    s.pressure_pa = high ? p_high : p_low;
    s.density_kg_m3 = s.pressure_pa / (gas_constant * s.temperature_k);
    return s;
  }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_ATMOSPHERE_HPP
