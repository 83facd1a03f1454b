// Dryden turbulence, MIL-F-8785C (3.7.2) / MIL-HDBK-1797 low-altitude form,
// as a wind source.
//
// Below 1000 ft, with h the altitude in ft and W20 the wind speed at 20 ft:
//   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2          (ft)
//   sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4
// u is along the mean wind (horizontal, at mean_wind_heading_rad from x1
// toward y1), v horizontal across it, w along z1 (down). With V the
// vehicle's airspeed (Taylor's frozen field) the velocity correlations are
//   R_u(tau) = sigma_u^2 exp(-V tau / L_u)
//   R_v(tau) = sigma_v^2 (1 - V tau / (2 L_v)) exp(-V tau / L_v), w likewise.
//
// Discretisation: exact for the fixed step, not forward Euler. Each component
// is kept normalised to unit variance (so altitude can change sigma and L
// without a transient): u as a first-order Gauss-Markov process,
// z <- a z + sqrt(1 - a^2) n with a = exp(-h V / L_u); v and w as the
// Dryden filter (1 + sqrt(3) T s) / (1 + T s)^2, T = L / V, written as two
// identical first-order lags (x1 driven by noise, x2 by x1; output
// sqrt(3) x1 + (1 - sqrt(3)) x2), propagated with their exact transition
// matrix exp(-r) [[1, 0], [r, 1]], r = h / T, and the exact covariance of the
// noise over a step, Q = integral_0^r exp(-2 p) [[1, p], [p, p^2]] dp,
// through its Cholesky factor. The derivation is in lib/docs/wind.md.
//
// The process is advanced once per step (begin_step, kept by end_step(true))
// and interpolated linearly across the step, so the wind seen by the integrator is continuous
// and the Adams history stays valid. It starts from calm (zero state) at
// reset(), like a shaping filter switched on, and reaches its statistics
// after a few L / V.
//
// The scale lengths and intensities are defined between 10 and 1000 ft: the
// altitude is held inside that range and wind_flag::turbulence_altitude_limited
// reports it; the airspeed is floored (airspeed_floor_m_s, so nothing divides
// by zero) and wind_flag::turbulence_airspeed_floored reports it.
#ifndef CHUTEDYN_DRYDEN_HPP
#define CHUTEDYN_DRYDEN_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/math/deterministic_math.hpp"
#include "chutedyn/math/random.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"
#include "chutedyn/wind/flags.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/step_state.hpp"

namespace chutedyn {

enum class TurbulenceLevel : unsigned char { light, moderate, severe };

// W20 of MIL-F-8785C's probability classes: 15, 30 and 45 knots.
template <typename Scalar>
constexpr Scalar dryden_w20_m_s(TurbulenceLevel level) {
  const Scalar knot_m_s = Scalar(1852.0 / 3600.0);
  switch (level) {
    case TurbulenceLevel::light:
      return Scalar(15) * knot_m_s;
    case TurbulenceLevel::moderate:
      return Scalar(30) * knot_m_s;
    case TurbulenceLevel::severe:
      return Scalar(45) * knot_m_s;
  }
  return Scalar(0);
}

template <typename Scalar>
struct DrydenConfig {
  std::uint64_t seed = 1;
  Scalar w20_m_s = 0;                // wind speed at 20 ft; see dryden_w20_m_s()
  Scalar origin_altitude_m = 0;      // altitude above ground of the Earth origin (z1 = 0)
  Scalar mean_wind_heading_rad = 0;  // direction of u: from x1 toward y1
  Scalar airspeed_floor_m_s = 1;     // V below this is taken as this
};

// Scale lengths (m) and intensities (m/s) at an altitude, as defined above.
template <typename Scalar>
struct DrydenScales {
  Scalar length_u_m, length_v_m, length_w_m;
  Scalar sigma_u_m_s, sigma_v_m_s, sigma_w_m_s;
};

template <typename Scalar>
class DrydenTurbulence {
 public:
  using wind_uniform_in_space = DrydenTurbulence;  // a function of time alone
  static constexpr Scalar kMinAltitude_m = Scalar(10 * 0.3048);
  static constexpr Scalar kMaxAltitude_m = Scalar(1000 * 0.3048);

  explicit DrydenTurbulence(const DrydenConfig<Scalar>& config = DrydenConfig<Scalar>())
      : config_(config) {
    set_heading();
    reset();
  }

  const DrydenConfig<Scalar>& config() const { return config_; }

  Status validate() const {
    const DrydenConfig<Scalar>& c = config_;
    const bool ok = std::isfinite(c.w20_m_s) && c.w20_m_s >= Scalar(0) &&
                    std::isfinite(c.origin_altitude_m) && std::isfinite(c.mean_wind_heading_rad) &&
                    std::isfinite(c.airspeed_floor_m_s) && c.airspeed_floor_m_s > Scalar(0);
    return ok ? Status::ok : Status::turbulence_parameter_invalid;
  }

  // Back to calm, and the generator back to the seed: a reset run repeats.
  void reset() {
    Process p{};
    p.rng.seed_with(config_.seed);
    process_.reset(p);
  }

  // The low-altitude scales at altitude h (held in 10..1000 ft).
  DrydenScales<Scalar> scales(Scalar altitude_m) const {
    const Scalar h_m = altitude_m < kMinAltitude_m
                           ? kMinAltitude_m
                           : (altitude_m > kMaxAltitude_m ? kMaxAltitude_m : altitude_m);
    const Scalar h_ft = h_m / Scalar(0.3048);
    const Scalar base = Scalar(0.177) + Scalar(0.000823) * h_ft;
    const Scalar base_04 = det::exp(Scalar(0.4) * det::log(base));  // base^0.4
    DrydenScales<Scalar> s;
    s.length_w_m = h_m;
    s.length_u_m = s.length_v_m = h_m / (base_04 * base_04 * base_04);  // h / base^1.2
    s.sigma_w_m_s = Scalar(0.1) * config_.w20_m_s;
    s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s / base_04;
    return s;
  }

  // Advances a copy of the process: end_step(true) keeps it.
  std::uint32_t begin_step(Scalar t_s, Scalar step_s, const WindStepContext<Scalar>& context) {
    Process& p = process_.begin();
    std::uint32_t flags = 0;
    const Scalar z1 = context.state != nullptr ? (*context.state)(state::z1) : Scalar(0);
    const Scalar altitude_m = config_.origin_altitude_m - z1;
    flags |= (altitude_m >= kMinAltitude_m && altitude_m <= kMaxAltitude_m)
                 ? 0u
                 : wind_flag::turbulence_altitude_limited;
    const bool slow = !(context.airspeed_m_s >= config_.airspeed_floor_m_s);
    flags |= slow ? wind_flag::turbulence_airspeed_floored : 0u;
    const Scalar airspeed = slow ? config_.airspeed_floor_m_s : context.airspeed_m_s;
    const DrydenScales<Scalar> s = scales(altitude_m);

    Scalar n[6];
    normal_pair(p.rng, n[0], n[1]);
    normal_pair(p.rng, n[2], n[3]);
    normal_pair(p.rng, n[4], n[5]);  // n[5] unused: pairs keep the cost fixed

    // Distance flown through the frozen field over the step, in scale
    // lengths. L_u = L_v, so u and v share r (and its exponential and
    // covariance); w has its own.
    const Scalar distance_m = step_s * airspeed;
    const StepTransition uv = transition(distance_m / s.length_u_m);
    const StepTransition ww = transition(distance_m / s.length_w_m);
    p.zu = uv.a * p.zu + uv.sqrt_2q0 * n[0];  // 1 - a^2 = 2 Q_0
    advance_dryden_pair(p.zv, uv, n[1], n[2]);
    advance_dryden_pair(p.zw, ww, n[3], n[4]);

    const Scalar root3 = Scalar(1.73205080756887729353L);
    const Scalar u = s.sigma_u_m_s * p.zu;
    const Scalar v = s.sigma_v_m_s * (root3 * p.zv[0] + (Scalar(1) - root3) * p.zv[1]);
    const Scalar w = s.sigma_w_m_s * (root3 * p.zw[0] + (Scalar(1) - root3) * p.zw[1]);

    p.from = p.to;
    p.to = u * u_axis_ + v * v_axis_ + Vector3<Scalar>(0, 0, w);
    p.t_start_s = t_s;
    p.inv_step = Scalar(1) / step_s;
    return flags;
  }

  void end_step(bool step_succeeded) { process_.end(step_succeeded); }

  Vector3<Scalar> operator()(Scalar t_s, const Vector3<Scalar>& /*position*/) const {
    const Process& p = process_.working();
    Scalar f = (t_s - p.t_start_s) * p.inv_step;
    f = f < Scalar(0) ? Scalar(0) : (f > Scalar(1) ? Scalar(1) : f);
    return p.from + f * (p.to - p.from);
  }

  // The random process's state, for snapshots (snapshot.hpp); the
  // configuration (and the axes it gives) comes from the constructor.
  template <class Archive>
  void serialize_state(Archive& a) {
    Process& p = process_.kept();
    p.rng.serialize_state(a);
    a(p.zu);
    a(p.zv);
    a(p.zw);
    a(p.from);
    a(p.to);
    a(p.t_start_s);
    a(p.inv_step);
    if constexpr (Archive::loading) process_.loaded();  // a restore: the state in use too
  }

  template <class Archive>
  void configuration(Archive& a) const {
    a(config_.seed);
    a(config_.w20_m_s);
    a(config_.origin_altitude_m);
    a(config_.mean_wind_heading_rad);
    a(config_.airspeed_floor_m_s);
  }

  // The turbulence velocity reached at the end of the current step.
  const Vector3<Scalar>& latest_m_s() const { return process_.working().to; }

  // Integrals Q_n(r) = integral_0^r p^n exp(-2 p) dp, n = 0, 1, 2: the
  // noise covariance of one step (see the top of the file). A series below
  // r_series, where the closed forms cancel (Q_2 ~ r^3 / 3 is the difference
  // of two numbers near 1/4); the closed forms above, where they lose at
  // most a factor 1 / (4 Q_2) of relative precision (750 at r = 0.1 in
  // double, 12 at r = 0.5 in float).
  static constexpr Scalar kSeriesLimit = std::is_same_v<Scalar, float> ? Scalar(0.5) : Scalar(0.1);
  // Terms of the series: (2 r)^k / k! at the limit below the scalar's epsilon.
  static constexpr int kSeriesTerms = std::is_same_v<Scalar, float> ? 11 : 10;

  static constexpr Scalar kMaxR = Scalar(30);

  static void step_covariance(Scalar r, Scalar& q0, Scalar& q1, Scalar& q2) {
    if (r < kSeriesLimit) {
      // sum_k (-2)^k r^(k+n+1) / (k! (k+n+1)).
      constexpr auto inv = det::detail::reciprocals<Scalar, kSeriesTerms + 3>();
      Scalar term = r;  // (-2 r)^k / k! * r
      const Scalar r2 = r * r;
      q0 = q1 = q2 = 0;
      for (int k = 0; k < kSeriesTerms; ++k) {
        const auto i = static_cast<std::size_t>(k);
        q0 += term * inv[i + 1];
        q1 += term * r * inv[i + 2];
        q2 += term * r2 * inv[i + 3];
        term = term * Scalar(-2) * r * inv[i + 1];
      }
      return;
    }
    // Beyond r = 30, exp(-r) < 1e-13 no longer matters against the unit
    // noise, and holding r there keeps exp(-2 r) a normal float number.
    const Scalar rr = r < kMaxR ? r : kMaxR;
    const Scalar e = det::exp(Scalar(-2) * rr);
    q0 = (Scalar(1) - e) * Scalar(0.5);
    q1 = Scalar(0.25) - e * (rr * Scalar(0.5) + Scalar(0.25));
    q2 = Scalar(0.25) - e * (rr * rr * Scalar(0.5) + rr * Scalar(0.5) + Scalar(0.25));
  }

 private:
  void set_heading() {
    // Through det::sincos_turn, not the C library: the axes, like the noise,
    // are then the same to the bit on every platform.
    Scalar turn = config_.mean_wind_heading_rad / (Scalar(2) * kPi<Scalar>);
    turn -= std::floor(turn);  // [0, 1): floor is exact
    Scalar s = 0, c = 0;
    det::sincos_turn(turn < Scalar(1) ? turn : Scalar(0), s, c);
    u_axis_ = Vector3<Scalar>(c, s, 0);
    v_axis_ = Vector3<Scalar>(-s, c, 0);
  }

  // Everything one step needs for a given r = h V / L.
  struct StepTransition {
    Scalar r, a;           // r (held at or below kMaxR) and exp(-r)
    Scalar sqrt_2q0;       // the first-order process's noise factor
    Scalar l11, l21, l22;  // Cholesky factor of the pair's Q
  };

  static StepTransition transition(Scalar r) {
    StepTransition t;
    t.r = r < kMaxR ? r : kMaxR;
    t.a = det::exp(-t.r);
    Scalar q0 = 0, q1 = 0, q2 = 0;
    step_covariance(r, q0, q1, q2);
    t.sqrt_2q0 = std::sqrt(Scalar(2) * q0);
    t.l11 = std::sqrt(q0);
    t.l21 = q1 / t.l11;
    const Scalar d = q2 - t.l21 * t.l21;
    t.l22 = std::sqrt(d > Scalar(0) ? d : Scalar(0));
    return t;
  }

  // The two-lag form of the Dryden transverse filter over one step.
  static void advance_dryden_pair(Scalar (&z)[2], const StepTransition& t, Scalar n0, Scalar n1) {
    const Scalar z0 = t.a * z[0] + t.l11 * n0;
    const Scalar z1 = t.a * (t.r * z[0] + z[1]) + t.l21 * n0 + t.l22 * n1;
    z[0] = z0;
    z[1] = z1;
  }

  // The random process and the step's interpolation.
  struct Process {
    Xoshiro128StarStar rng{};
    Scalar zu = 0;
    Scalar zv[2] = {0, 0};
    Scalar zw[2] = {0, 0};
    Vector3<Scalar> from = Vector3<Scalar>::Zero();
    Vector3<Scalar> to = Vector3<Scalar>::Zero();
    Scalar t_start_s = 0;
    Scalar inv_step = 0;
  };

  DrydenConfig<Scalar> config_{};
  Vector3<Scalar> u_axis_ = Vector3<Scalar>::UnitX();
  Vector3<Scalar> v_axis_ = Vector3<Scalar>::UnitY();
  StepState<Process> process_;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_DRYDEN_HPP
