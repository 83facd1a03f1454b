// Linear stability of a steady descent in still air: the trim (a state
// whose velocities and rates do not change), the Jacobian of the right-hand
// side there by central differences, and its eigenvalues as modes with a
// period and a damping (lib/docs/stability.md).
//
// An analysis for the desktop or a ground station, not for the flight loop:
// allocation-free and without exceptions like the rest of the core (fixed-
// size Eigen and eigen_small.hpp's solver), but it needs a few kilobytes of
// stack. Templates only: a program that does not call
// it carries none of it.
#ifndef CHUTEDYN_ANALYSIS_STABILITY_HPP
#define CHUTEDYN_ANALYSIS_STABILITY_HPP

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <utility>

#include "chutedyn/analysis/eigen_small.hpp"
#include "chutedyn/control/actuators.hpp"
#include "chutedyn/control/channels.hpp"
#include "chutedyn/core/state.hpp"
#include "chutedyn/core/status.hpp"
#include "chutedyn/core/step_flags.hpp"
#include "chutedyn/math/types.hpp"
#include "chutedyn/math/units.hpp"
#include "chutedyn/model/model.hpp"
#include "chutedyn/wind/source.hpp"
#include "chutedyn/wind/steady.hpp"

namespace chutedyn {

template <typename Scalar>
using StateMatrix = Eigen::Matrix<Scalar, kStateSize, kStateSize>;

// Control channels the analysis can hold at fixed positions.
inline constexpr int kStabilityControlChannels = 8;

// The model the analysis linearises: every option selectable (the case
// decides), and the parameters it was made from, which the trim's first
// guess reads; optionally control channels held at fixed positions
// (MODEL.md section 8).
template <typename Scalar>
class StabilityModel {
 public:
  using ControlSetupType = ControlSetup<Scalar, kStabilityControlChannels>;

  template <class AeroData>
  Status init(const Parameters<Scalar>& p, const AeroData& aero) {
    params_ = p;
    controls_ = 0;
    return model_.init(p, aero);
  }
  // The channels of setup (its time constants and initial values are not
  // used), held at positions[i] in [-1, 1] (control_position_invalid
  // otherwise); a count of 0 removes them. Call after init.
  Status hold_controls(const ControlSetupType& setup,
                       const Scalar (&positions)[kStabilityControlChannels]) {
    if (!model_.initialised()) return Status::not_initialised;
    ControlSetupType held = setup;
    for (int i = 0; i < kStabilityControlChannels; ++i) {
      held.channel[i].time_constant_s = Scalar(0);
      held.channel[i].initial_position = Scalar(0);
      held.channel[i].initial_command = i < setup.count ? positions[i] : Scalar(0);
    }
    const Status s = actuators_.init(held, params_.canopy.nominal_diameter_m,
                                     params_.canopy.apex_to_centroid_m, Scalar(1));
    if (s != Status::ok) return s;
    held_ = actuators_.initial_state();
    controls_ = held.count;
    return Status::ok;
  }
  int control_count() const { return controls_; }
  // The data are viewed (Model::init): a temporary table would not outlive it.
  Status init(const Parameters<Scalar>& p, const AeroTableData<Scalar>&& table) = delete;

  bool initialised() const { return model_.initialised(); }
  const Parameters<Scalar>& parameters() const { return params_; }
  const Model<Scalar, SelectableModel>& model() const { return model_; }
  Scalar axial_drag_coefficient() const { return model_.axial_drag_coefficient(); }
  // The single-angle table's coefficients (with a table).
  const AeroCoefficients<Scalar>& aero() const { return model_.canopy().table(); }
  template <class Wind>
  std::uint32_t derivatives(Scalar t_s, const StateVector<Scalar>& y, const Wind& wind,
                            StateVector<Scalar>& dydt, Diagnostics<Scalar>& diag) const {
    if (controls_ == 0) return model_.derivatives(t_s, y, wind, dydt, diag);
    const ControlView<Scalar, kStabilityControlChannels> held{&actuators_, &held_, t_s};
    return model_.derivatives(t_s, y, wind, dydt, diag, true, held);
  }

 private:
  Model<Scalar, SelectableModel> model_{};
  Parameters<Scalar> params_{};
  Actuators<Scalar, kStabilityControlChannels> actuators_{};
  ActuatorState<Scalar, kStabilityControlChannels> held_{};
  int controls_ = 0;
};

// A steady descent in the x1-z1 plane: v = p = q = r = phi = psi = 0 and
// u, w, theta such that du/dt = dw/dt = dq/dt = 0. The flight path is then
// straight: vertical when the canopy hangs with its axis vertical, inclined
// (gliding) when it trims at an incidence.
template <typename Scalar>
struct Trim {
  StateVector<Scalar> state = StateVector<Scalar>::Zero();
  Scalar descent_rate_m_s = 0;      // dz1/dt
  Scalar horizontal_speed_m_s = 0;  // dx1/dt
  Scalar glide_angle_rad = 0;       // flight path from the vertical, atan2(dx1, dz1)
  Scalar alpha_c_rad = 0;           // incidence at the canopy
  Scalar residual_m_s2 = 0;         // max of |du/dt|, |dw/dt|, |dq/dt| l at the trim
  int iterations = 0;               // Newton iterations taken
  // find_glide only (out of the plane; 0 from find_trim):
  Scalar lateral_speed_m_s = 0;        // dy1/dt
  Scalar track_rad = 0;                // horizontal velocity's direction, x1 toward y1
  Scalar yaw_acceleration_rad_s2 = 0;  // dr/dt: 0 unless a moment about z is unbalanced
};

// One eigenvalue of the Jacobian (one entry per complex-conjugate pair, with
// the positive imaginary part) and the state that dominates its eigenvector.
template <typename Scalar>
struct Mode {
  Scalar real_per_s = 0;   // Re(lambda): < 0 decays, > 0 grows
  Scalar imag_rad_s = 0;   // Im(lambda) >= 0: the angular frequency
  int dominant_state = 0;  // state:: index, by the scaled eigenvector (stability.md)

  bool oscillatory() const { return imag_rad_s > Scalar(0); }
  bool stable() const { return real_per_s < Scalar(0); }
  // 2 pi / Im(lambda); 0 for a mode that does not oscillate.
  Scalar period_s() const {
    return oscillatory() ? Scalar(2) * kPi<Scalar> / imag_rad_s : Scalar(0);
  }
  // -Re / |lambda|: 1 for a pure decay, 0 for an undamped oscillation,
  // negative for a growing one.
  Scalar damping_ratio() const {
    const Scalar mag = std::hypot(real_per_s, imag_rad_s);
    return mag > Scalar(0) ? -real_per_s / mag : Scalar(0);
  }
  // ln 2 / |Re|: the time to halve (stable) or double (unstable) the
  // amplitude; 0 where Re is 0.
  Scalar amplitude_time_s() const {
    const Scalar re = std::abs(real_per_s);
    return re > Scalar(0) ? std::log(Scalar(2)) / re : Scalar(0);
  }
};

template <typename Scalar>
struct ModeSet {
  Mode<Scalar> modes[8];  // one per real eigenvalue or conjugate pair
  int count = 0;          // entries used, least stable (largest real part) first
  int neutral = 0;        // eigenvalues counted as zero (the yaw rate's)
};

namespace detail {

// Still-air derivatives; the error bits of the evaluation as a bool.
template <typename Scalar>
bool still_air_derivatives(const StabilityModel<Scalar>& model, const StateVector<Scalar>& y,
                           StateVector<Scalar>& dydt) {
  Diagnostics<Scalar> diag;
  const std::uint32_t flags = model.derivatives(Scalar(0), y, StillAir<Scalar>{}, dydt, diag);
  return (flags & step_flag::error_mask) == 0u;
}

// The trim equations' residual at (u, w, theta), scaled to m/s^2.
template <typename Scalar>
bool trim_residual(const StabilityModel<Scalar>& model, const Eigen::Matrix<Scalar, 3, 1>& x,
                   Eigen::Matrix<Scalar, 3, 1>& f) {
  StateVector<Scalar> y = StateVector<Scalar>::Zero();
  y(state::u) = x(0);
  y(state::w) = x(1);
  y(state::theta) = x(2);
  StateVector<Scalar> dydt;
  if (!still_air_derivatives(model, y, dydt)) return false;
  f << dydt(state::u), dydt(state::w), dydt(state::q) * model.parameters().payload.distance_m;
  return std::isfinite(f.sum());
}

// Central-difference step for a state of this size: cbrt(eps) balances the
// truncation error (h^2) against rounding (eps / h).
template <typename Scalar>
Scalar difference_step(Scalar value, Scalar scale) {
  const Scalar cbrt_eps = std::cbrt(std::numeric_limits<Scalar>::epsilon());
  return cbrt_eps * std::max(std::abs(value), scale);
}

}  // namespace detail

// Newton's method on (u, w, theta) from a canopy hanging at theta_guess_rad
// with its centroid moving straight down at the speed where weight and drag
// at zero incidence balance. Fails with trim_not_converged (out unchanged)
// when the iteration does not reach a residual of a few hundred ulps of g
// within 60 iterations, or leaves the Euler range or the table.
template <typename Scalar>
Status find_trim(const StabilityModel<Scalar>& model, Scalar theta_guess_rad, Trim<Scalar>& out) {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
  if (!model.initialised()) return Status::not_initialised;
  if (!std::isfinite(theta_guess_rad) || !(std::abs(theta_guess_rad) < kPi<Scalar> / Scalar(2)))
    return Status::trim_not_converged;
  const Parameters<Scalar>& p = model.parameters();
  const Scalar g = p.environment.gravity_m_s2;
  const Scalar rho =
      p.environment.atmosphere == AtmosphereModel::us1976
          ? Us1976Atmosphere<Scalar>::at(p.environment.origin_altitude_msl_m).density_kg_m3
          : p.environment.air_density_kg_m3;
  const Scalar s0 =
      kPi<Scalar> * p.canopy.nominal_diameter_m * p.canopy.nominal_diameter_m / Scalar(4);
  const Scalar drag_area = rho * (model.axial_drag_coefficient() * s0 +
                                  p.payload.drag_coefficient * p.payload.reference_area_m2);
  const Scalar mass = p.canopy.mass_kg + p.payload.mass_kg;
  const Scalar speed = std::sqrt(Scalar(2) * mass * g / std::max(drag_area, Scalar(1e-6)));
  const Scalar st = std::sin(theta_guess_rad), ct = std::cos(theta_guess_rad);
  Vec3 x(-speed * st, speed * ct, theta_guess_rad);
  const Scalar tolerance = Scalar(256) * std::numeric_limits<Scalar>::epsilon() * g;
  const Vec3 scale(speed, speed, Scalar(1));

  Vec3 f;
  if (!detail::trim_residual(model, x, f)) return Status::trim_not_converged;
  Scalar norm = f.cwiseAbs().maxCoeff();
  int iterations = 0;
  while (norm > tolerance) {
    if (++iterations > 60) return Status::trim_not_converged;
    Mat3 jac;
    for (int j = 0; j < 3; ++j) {
      const Scalar h = detail::difference_step(x(j), scale(j));
      Vec3 xp = x, xm = x, fp, fm;
      xp(j) += h;
      xm(j) -= h;
      if (!detail::trim_residual(model, xp, fp) || !detail::trim_residual(model, xm, fm))
        return Status::trim_not_converged;
      jac.col(j) = (fp - fm) / (Scalar(2) * h);
    }
    Vec3 dx;
    // The 3x3 inverse by model/mass_properties.hpp's Gauss-Jordan (Eigen's
    // LU would link a heap path).
    Mat3 inv = jac;
    if (!invert_in_place(inv)) return Status::trim_not_converged;
    dx = -(inv * f);
    if (!std::isfinite(dx.sum())) return Status::trim_not_converged;
    // Halve the Newton step until the residual falls (global convergence
    // from a rough guess); the last halving accepts what it has.
    bool reduced = false;
    for (int k = 0; k < 30 && !reduced; ++k, dx /= Scalar(2)) {
      Vec3 fn;
      const Vec3 xn = x + dx;
      if (detail::trim_residual(model, xn, fn) && fn.cwiseAbs().maxCoeff() < norm) {
        x = xn;
        f = fn;
        norm = fn.cwiseAbs().maxCoeff();
        reduced = true;
      }
    }
    if (!reduced) return Status::trim_not_converged;
  }

  Trim<Scalar> t;
  t.state(state::u) = x(0);
  t.state(state::w) = x(1);
  t.state(state::theta) = x(2);
  StateVector<Scalar> dydt;
  Diagnostics<Scalar> diag;
  (void)model.derivatives(Scalar(0), t.state, StillAir<Scalar>{}, dydt, diag);
  t.descent_rate_m_s = dydt(state::z1);
  t.horizontal_speed_m_s = dydt(state::x1);
  t.glide_angle_rad = std::atan2(dydt(state::x1), dydt(state::z1));
  t.alpha_c_rad = diag.alpha_c_rad;
  t.residual_m_s2 = norm;
  t.iterations = iterations;
  out = t;
  return Status::ok;
}

namespace detail {
// The glide equations' residual at (u, v, w, theta, phi), scaled to m/s^2.
template <typename Scalar>
bool glide_residual(const StabilityModel<Scalar>& model, const Eigen::Matrix<Scalar, 5, 1>& x,
                    Eigen::Matrix<Scalar, 5, 1>& f) {
  StateVector<Scalar> y = StateVector<Scalar>::Zero();
  y(state::u) = x(0);
  y(state::v) = x(1);
  y(state::w) = x(2);
  y(state::theta) = x(3);
  y(state::phi) = x(4);
  StateVector<Scalar> dydt;
  if (!still_air_derivatives(model, y, dydt)) return false;
  const Scalar l = model.parameters().payload.distance_m;
  f << dydt(state::u), dydt(state::v), dydt(state::w), dydt(state::p) * l, dydt(state::q) * l;
  return std::isfinite(f.sum());
}
}  // namespace detail

// A steady glide in any direction, for a canopy whose controls (or data)
// push it out of the x1-z1 plane: u, v, w, theta and phi such that du/dt =
// dv/dt = dw/dt = dp/dt = dq/dt = 0 with p = q = r = psi = 0, by Newton's
// method from (theta, phi) = the guesses, the speed as find_trim's. The
// yaw moment is not an unknown: a channel that turns the canopy (cn) leaves
// dr/dt != 0 at the glide, reported as yaw_acceleration_rad_s2 (the paper's
// model has no yaw damping: the canopy spins up). horizontal_speed_m_s is
// |(dx1, dy1)|/dt here, lateral_speed_m_s dy1/dt and glide_angle_rad the
// flight path's angle from the vertical. Fails as find_trim does.
template <typename Scalar>
Status find_glide(const StabilityModel<Scalar>& model, Scalar theta_guess_rad, Scalar phi_guess_rad,
                  Trim<Scalar>& out) {
  using Vec5 = Eigen::Matrix<Scalar, 5, 1>;
  using Mat5 = Eigen::Matrix<Scalar, 5, 5>;
  if (!model.initialised()) return Status::not_initialised;
  const Scalar limit = kPi<Scalar> / Scalar(2);
  if (!std::isfinite(theta_guess_rad) || !std::isfinite(phi_guess_rad) ||
      !(std::abs(theta_guess_rad) < limit) || !(std::abs(phi_guess_rad) < limit))
    return Status::trim_not_converged;
  const Parameters<Scalar>& p = model.parameters();
  const Scalar g = p.environment.gravity_m_s2;
  const Scalar rho =
      p.environment.atmosphere == AtmosphereModel::us1976
          ? Us1976Atmosphere<Scalar>::at(p.environment.origin_altitude_msl_m).density_kg_m3
          : p.environment.air_density_kg_m3;
  const Scalar s0 =
      kPi<Scalar> * p.canopy.nominal_diameter_m * p.canopy.nominal_diameter_m / Scalar(4);
  const Scalar drag_area = rho * (model.axial_drag_coefficient() * s0 +
                                  p.payload.drag_coefficient * p.payload.reference_area_m2);
  const Scalar mass = p.canopy.mass_kg + p.payload.mass_kg;
  const Scalar speed = std::sqrt(Scalar(2) * mass * g / std::max(drag_area, Scalar(1e-6)));
  // The centroid straight down, in body axes.
  const Scalar st = std::sin(theta_guess_rad), ct = std::cos(theta_guess_rad);
  const Scalar sf = std::sin(phi_guess_rad), cf = std::cos(phi_guess_rad);
  Vec5 x;
  x << -speed * st, speed * sf * ct, speed * cf * ct, theta_guess_rad, phi_guess_rad;
  const Scalar tolerance = Scalar(256) * std::numeric_limits<Scalar>::epsilon() * g;
  Vec5 scale;
  scale << speed, speed, speed, Scalar(1), Scalar(1);

  Vec5 f;
  if (!detail::glide_residual(model, x, f)) return Status::trim_not_converged;
  Scalar norm = f.cwiseAbs().maxCoeff();
  int iterations = 0;
  while (norm > tolerance) {
    if (++iterations > 60) return Status::trim_not_converged;
    Mat5 jac;
    for (int j = 0; j < 5; ++j) {
      const Scalar h = detail::difference_step(x(j), scale(j));
      Vec5 xp = x, xm = x, fp, fm;
      xp(j) += h;
      xm(j) -= h;
      if (!detail::glide_residual(model, xp, fp) || !detail::glide_residual(model, xm, fm))
        return Status::trim_not_converged;
      jac.col(j) = (fp - fm) / (Scalar(2) * h);
    }
    Mat5 inv = jac;
    if (!invert_in_place(inv)) return Status::trim_not_converged;
    Vec5 dx = -(inv * f);
    if (!std::isfinite(dx.sum())) return Status::trim_not_converged;
    bool reduced = false;
    for (int k = 0; k < 30 && !reduced; ++k, dx /= Scalar(2)) {
      Vec5 fn;
      const Vec5 xn = x + dx;
      if (std::abs(xn(3)) < limit && std::abs(xn(4)) < limit &&
          detail::glide_residual(model, xn, fn) && fn.cwiseAbs().maxCoeff() < norm) {
        x = xn;
        f = fn;
        norm = fn.cwiseAbs().maxCoeff();
        reduced = true;
      }
    }
    if (!reduced) return Status::trim_not_converged;
  }

  Trim<Scalar> t;
  t.state(state::u) = x(0);
  t.state(state::v) = x(1);
  t.state(state::w) = x(2);
  t.state(state::theta) = x(3);
  t.state(state::phi) = x(4);
  StateVector<Scalar> dydt;
  Diagnostics<Scalar> diag;
  (void)model.derivatives(Scalar(0), t.state, StillAir<Scalar>{}, dydt, diag);
  t.descent_rate_m_s = dydt(state::z1);
  t.horizontal_speed_m_s = std::hypot(dydt(state::x1), dydt(state::y1));
  t.lateral_speed_m_s = dydt(state::y1);
  t.track_rad = std::atan2(dydt(state::y1), dydt(state::x1));
  t.glide_angle_rad = std::atan2(t.horizontal_speed_m_s, dydt(state::z1));
  t.alpha_c_rad = diag.alpha_c_rad;
  t.yaw_acceleration_rad_s2 = dydt(state::r);
  t.residual_m_s2 = norm;
  t.iterations = iterations;
  out = t;
  return Status::ok;
}

// The Jacobian d(dy/dt)/dy at y in still air, column by column by central
// differences (velocities stepped relative to the speed, rates and angles
// to 1). Fails with state_not_finite, or with the step's own status (Euler
// singularity, table range, atmosphere), if any evaluation does.
template <typename Scalar>
Status linearise(const StabilityModel<Scalar>& model, const StateVector<Scalar>& y,
                 StateMatrix<Scalar>& a) {
  if (!model.initialised()) return Status::not_initialised;
  if (!std::isfinite(y.sum())) return Status::initial_state_not_finite;
  const Scalar speed = std::max(Scalar(1), y.template head<3>().norm());
  for (int j = 0; j < kStateSize; ++j) {
    const Scalar scale = j < 3 ? speed : j >= state::x1 ? Scalar(100) : Scalar(1);
    const Scalar h = detail::difference_step(y(j), scale);
    StateVector<Scalar> yp = y, ym = y, fp, fm;
    yp(j) += h;
    ym(j) -= h;
    Diagnostics<Scalar> diag;
    const std::uint32_t flags = model.derivatives(Scalar(0), yp, StillAir<Scalar>{}, fp, diag) |
                                model.derivatives(Scalar(0), ym, StillAir<Scalar>{}, fm, diag);
    const Status s = status_from_flags(flags);
    if (s != Status::ok) return s;
    a.col(j) = (fp - fm) / (Scalar(2) * h);
  }
  return Status::ok;
}

// The states whose motion the modes describe: u, v, w, p, q, r, theta, phi.
// The positions and the heading are ignorable in still air (nothing in
// the derivatives depends on them; with the standard atmosphere, z1 only
// through the density, which the analysis holds at the trim's altitude):
// each contributes an exact zero eigenvalue, left out so that it cannot
// mix with the others in the solver's rounding.
inline constexpr int kDynamicStateCount = 8;

// The eigenvalues of a's dynamic block (the states u to phi) as modes. One
// of modulus below sqrt(eps) max(1, |a|) is counted as neutral (the yaw
// rate, on which nothing acts in the paper's model). The dominant state is
// the largest entry of the eigenvector with velocities divided by
// speed_m_s and rates multiplied by length_m / speed_m_s.
template <typename Scalar>
Status modes_of(const StateMatrix<Scalar>& a, Scalar speed_m_s, Scalar length_m,
                ModeSet<Scalar>& out) {
  using Block = Eigen::Matrix<Scalar, kDynamicStateCount, kDynamicStateCount>;
  if (!std::isfinite(a.sum()) || !(speed_m_s > Scalar(0)) || !(length_m > Scalar(0)))
    return Status::eigenvalues_not_converged;
  const Block dynamic = a.template topLeftCorner<kDynamicStateCount, kDynamicStateCount>();
  SmallEigen<Scalar, kDynamicStateCount> eig;
  const Status s = small_eigen(dynamic, eig);
  if (s != Status::ok) return s;
  const Scalar zero_limit = std::sqrt(std::numeric_limits<Scalar>::epsilon()) *
                            std::max(Scalar(1), dynamic.cwiseAbs().rowwise().sum().maxCoeff());
  ModeSet<Scalar> set;
  for (int i = 0; i < kDynamicStateCount; ++i) {
    const std::complex<Scalar> lambda = eig.values[i];
    if (std::abs(lambda) < zero_limit) {
      ++set.neutral;
      continue;
    }
    if (lambda.imag() < Scalar(0)) continue;  // its conjugate is listed
    Mode<Scalar> m;
    m.real_per_s = lambda.real();
    m.imag_rad_s = lambda.imag();
    Scalar largest = -1;
    for (int k = 0; k < kDynamicStateCount; ++k) {
      const Scalar weight = k < 3   ? Scalar(1) / speed_m_s
                            : k < 6 ? length_m / speed_m_s
                                    : Scalar(1);
      const Scalar size = std::abs(eig.vectors(k, i)) * weight;
      if (size > largest) {
        largest = size;
        m.dominant_state = k;
      }
    }
    // Insertion by real part, largest first (ties: lower frequency first).
    int at = set.count++;
    while (at > 0 && (set.modes[at - 1].real_per_s < m.real_per_s ||
                      (set.modes[at - 1].real_per_s == m.real_per_s &&
                       set.modes[at - 1].imag_rad_s > m.imag_rad_s))) {
      set.modes[at] = set.modes[at - 1];
      --at;
    }
    set.modes[at] = m;
  }
  out = set;
  return Status::ok;
}

// The name of a state index, for reports ("u", "theta", ...).
inline const char* state_name(int index) {
  static const char* const names[kStateSize] = {"u",     "v",   "w",   "p",  "q",  "r",
                                                "theta", "phi", "psi", "x1", "y1", "z1"};
  return index >= 0 && index < kStateSize ? names[index] : "?";
}

}  // namespace chutedyn

#endif  // CHUTEDYN_ANALYSIS_STABILITY_HPP
