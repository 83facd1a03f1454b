#include "modes.hpp"

#include <cmath>
#include <cstdio>

#include "formatted.hpp"

namespace chutedyn::host {

bool find_trims(const Case& c, std::vector<TrimModes>& out, std::string& error) {
  out.clear();
  const Parameters<double> params = make_parameters<double>(c);
  CaseAero<double> aero;  // viewed by the model (the grid): outlives it
  Status s = aero.make(c);
  StabilityModel<double> model;
  if (s == Status::ok) s = aero.with([&](const auto& data) { return model.init(params, data); });
  if (s != Status::ok) {
    error = c.path + ": " + status_name(s);
    return false;
  }
  // A grid need not be symmetric in pitch: guesses on both sides.
  for (int guess_deg = aero.two_angle ? -60 : 0; guess_deg <= 60; guess_deg += 5) {
    TrimModes tm;
    if (find_trim(model, deg_to_rad(static_cast<double>(guess_deg)), tm.trim) != Status::ok)
      continue;
    // One trim and its mirror image (theta, u of the other sign) are one,
    // for the single-angle table (a grid's data need not be symmetric in
    // pitch: drive slots glide one way).
    Trim<double>& t = tm.trim;
    if (!aero.two_angle &&
        (t.state(state::theta) < 0 || (t.state(state::theta) == 0 && t.state(state::u) > 0))) {
      t.state(state::theta) = -t.state(state::theta);
      t.state(state::u) = -t.state(state::u);
      t.horizontal_speed_m_s = -t.horizontal_speed_m_s;
      t.glide_angle_rad = -t.glide_angle_rad;
    }
    bool seen = false;
    for (const TrimModes& o : out)
      seen = seen || (std::abs(o.trim.alpha_c_rad - t.alpha_c_rad) < 1e-6 &&
                      std::abs(o.trim.state(state::theta) - t.state(state::theta)) < 1e-6);
    if (seen) continue;
    StateMatrix<double> jac;
    if (linearise(model, t.state, jac) != Status::ok) continue;
    if (modes_of(jac, t.state.head<3>().norm(), params.payload.distance_m, tm.modes) != Status::ok)
      continue;
    auto at = out.begin();
    while (at != out.end() && at->trim.alpha_c_rad < t.alpha_c_rad)
      ++at;
    out.insert(at, tm);
  }
  if (out.empty()) {
    error = c.path + ": " + status_name(Status::trim_not_converged);
    return false;
  }
  return true;
}

namespace {

// The case's model with its channels held at positions (none if empty).
bool held_model(const Case& c, const std::vector<double>& positions, StabilityModel<double>& model,
                CaseAero<double>& aero, std::string& error) {
  const Parameters<double> params = make_parameters<double>(c);
  Status s = aero.make(c);
  if (s == Status::ok) s = aero.with([&](const auto& data) { return model.init(params, data); });
  if (s == Status::ok && !positions.empty()) {
    const auto all = make_controls<double>(c);
    StabilityModel<double>::ControlSetupType setup;
    setup.count = all.count;
    double held[kStabilityControlChannels] = {};
    for (int i = 0; i < all.count; ++i) {
      setup.channel[i] = all.channel[i];
      held[i] = positions[static_cast<size_t>(i)];
    }
    s = model.hold_controls(setup, held);
  }
  if (s != Status::ok) {
    error = c.path + ": " + status_name(s);
    return false;
  }
  return true;
}

bool modes_at(const StabilityModel<double>& model, const Case& c, TrimModes& tm) {
  StateMatrix<double> jac;
  return linearise(model, tm.trim.state, jac) == Status::ok &&
         modes_of(jac, tm.trim.state.head<3>().norm(), c.params.payload.distance_m, tm.modes) ==
             Status::ok;
}

}  // namespace

bool find_glides(const Case& c, const std::vector<double>& positions, std::vector<TrimModes>& out,
                 std::string& error) {
  out.clear();
  CaseAero<double> aero;  // viewed by the model (the grid): outlives it
  StabilityModel<double> model;
  if (!held_model(c, positions, model, aero, error)) return false;
  for (int theta_deg = -30; theta_deg <= 30; theta_deg += 10) {
    for (int phi_deg = -30; phi_deg <= 30; phi_deg += 10) {
      TrimModes tm;
      tm.glide = true;
      if (find_glide(model, deg_to_rad(static_cast<double>(theta_deg)),
                     deg_to_rad(static_cast<double>(phi_deg)), tm.trim) != Status::ok)
        continue;
      bool seen = false;
      for (const TrimModes& o : out)
        seen = seen || (o.trim.state - tm.trim.state).cwiseAbs().maxCoeff() < 1e-6;
      if (seen || !modes_at(model, c, tm)) continue;
      auto at = out.begin();
      while (at != out.end() && at->trim.alpha_c_rad < tm.trim.alpha_c_rad)
        ++at;
      out.insert(at, tm);
    }
  }
  if (out.empty()) {
    error = c.path + ": " + status_name(Status::trim_not_converged);
    return false;
  }
  return true;
}

bool control_authority(const Case& c, std::vector<Authority>& out, std::string& error) {
  out.clear();
  const size_t n = c.controls.channels.size();
  for (size_t i = 0; i < n; ++i) {
    for (const double deflection : {1.0, -1.0}) {
      std::vector<double> positions(n, 0.0);
      positions[i] = deflection;
      CaseAero<double> aero;
      StabilityModel<double> model;
      if (!held_model(c, positions, model, aero, error)) return false;
      Authority a;
      a.channel = c.controls.channels[i].name;
      a.position = deflection;
      // The hanging canopy first, then ever more tilted guesses.
      for (int tilt = 0; tilt <= 30 && !a.found; tilt += 10)
        for (const int sign_theta : {1, -1})
          for (const int sign_phi : {1, -1})
            for (const bool along_phi : {false, true}) {
              if (a.found) break;
              const double theta =
                  deg_to_rad(static_cast<double>(along_phi ? 0 : sign_theta * tilt));
              const double phi = deg_to_rad(static_cast<double>(along_phi ? sign_phi * tilt : 0));
              a.found = find_glide(model, theta, phi, a.glide) == Status::ok;
            }
      out.push_back(a);
    }
  }
  return true;
}

namespace {

#define line(...) (formatted(__VA_ARGS__) + "\n")

const char* describe(const Mode<double>& m) {
  if (m.oscillatory()) return m.stable() ? "damped oscillation" : "growing oscillation";
  return m.stable() ? "subsidence" : "divergence";
}

}  // namespace

std::string format_modes(const Case& c, const std::vector<TrimModes>& trims) {
  const double rad = 180.0 / M_PI;
  std::string r = "# chutedyn modes: " + c.name + "\n";
  r += "# steady descents in still air (the case's wind is not used)";
  r += c.params.environment.atmosphere == AtmosphereModel::us1976
           ? ", density of the standard atmosphere at the origin\n"
           : ", constant density\n";
  r += c.grid.empty()
           ? "# theta >= 0 shown; each trim at an incidence has its mirror image at -theta\n"
           : "# two-angle grid: the trims in the x-z plane, theta of either sign (no mirror "
             "image assumed)\n";
  int n = 0;
  for (const TrimModes& tm : trims) {
    const Trim<double>& t = tm.trim;
    r += "\n";
    r += line("trim %d: %s", ++n,
              std::abs(t.alpha_c_rad) < 1e-6 ? "vertical descent" : "gliding descent");
    r += line(
        "  descent rate %.4f m/s, horizontal speed %.4f m/s, flight path %.2f deg from the "
        "vertical",
        t.descent_rate_m_s, std::abs(t.horizontal_speed_m_s), std::abs(t.glide_angle_rad) * rad);
    if (tm.glide) {
      r += line(
          "  track %.2f deg (x1 toward y1), incidence %.3f deg, theta %.3f deg, phi %.3f deg, "
          "u %.4f, v %.4f, w %.4f m/s (residual %.1e m/s^2, %d iterations)",
          t.track_rad * rad + 0.0, t.alpha_c_rad * rad, t.state(state::theta) * rad + 0.0,
          t.state(state::phi) * rad + 0.0, t.state(state::u) + 0.0, t.state(state::v) + 0.0,
          t.state(state::w), t.residual_m_s2, t.iterations);
      if (t.yaw_acceleration_rad_s2 != 0)
        r += line("  not steady in yaw: r grows at %.4f deg/s^2 (no yaw damping in the model)",
                  t.yaw_acceleration_rad_s2 * rad);
    } else {
      r += line(
          "  incidence %.3f deg, theta %.3f deg, u %.4f m/s, w %.4f m/s (residual %.1e m/s^2, "
          "%d iterations)",
          t.alpha_c_rad * rad, t.state(state::theta) * rad + 0.0, t.state(state::u) + 0.0,
          t.state(state::w), t.residual_m_s2, t.iterations);
    }
    r += "  mode  Re(1/s)    Im(rad/s)  period(s)  damping  amplitude          dominant  motion\n";
    for (int i = 0; i < tm.modes.count; ++i) {
      const Mode<double>& m = tm.modes.modes[i];
      const std::string amp = m.real_per_s == 0 ? std::string("constant")
                                                : formatted("%.2f s to %s", m.amplitude_time_s(),
                                                            m.stable() ? "half" : "double");
      r += line("  %-4d  %+9.5f  %9.5f  %9.3f  %+7.4f  %-17s  %-8s  %s", i + 1, m.real_per_s,
                m.imag_rad_s, m.period_s(), m.damping_ratio(), amp.c_str(),
                state_name(m.dominant_state), describe(m));
    }
    if (tm.modes.neutral > 0)
      r += line("  and %d neutral (zero) eigenvalue%s: the yaw rate%s", tm.modes.neutral,
                tm.modes.neutral > 1 ? "s" : "",
                tm.modes.neutral > 1 ? " and the direction of the glide" : "");
    bool stable = true;
    for (int i = 0; i < tm.modes.count; ++i)
      stable = stable && tm.modes.modes[i].stable();
    r += stable ? "  stable: every mode decays\n" : "  unstable: a disturbance grows\n";
  }
  return r;
}

std::string format_authority(const std::vector<Authority>& table) {
  const double rad = 180.0 / M_PI;
  std::string r = "\n# control authority: each channel alone at full deflection, the others at 0\n";
  r += "  channel           position  horizontal(m/s)  track(deg)  descent(m/s)  "
       "yaw accel(deg/s^2)\n";
  for (const Authority& a : table) {
    if (!a.found) {
      r += line("  %-16s  %+8.0f  no steady glide found", a.channel.c_str(), a.position);
      continue;
    }
    const Trim<double>& g = a.glide;
    r += line("  %-16s  %+8.0f  %15.4f  %10.2f  %12.4f  %18.4f", a.channel.c_str(), a.position,
              g.horizontal_speed_m_s, g.track_rad * rad + 0.0, g.descent_rate_m_s,
              g.yaw_acceleration_rad_s2 * rad + 0.0);
  }
  return r;
}
#undef line

}  // namespace chutedyn::host
