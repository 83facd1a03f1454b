#include "modes.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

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

std::string text(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string text(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}
#define line(...) (text(__VA_ARGS__) + "\n")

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
    r += line(
        "  incidence %.3f deg, theta %.3f deg, u %.4f m/s, w %.4f m/s (residual %.1e m/s^2, "
        "%d iterations)",
        t.alpha_c_rad * rad, t.state(state::theta) * rad + 0.0, t.state(state::u) + 0.0,
        t.state(state::w), t.residual_m_s2, t.iterations);
    r += "  mode  Re(1/s)    Im(rad/s)  period(s)  damping  amplitude          dominant  motion\n";
    for (int i = 0; i < tm.modes.count; ++i) {
      const Mode<double>& m = tm.modes.modes[i];
      const std::string amp = m.real_per_s == 0 ? std::string("constant")
                                                : text("%.2f s to %s", m.amplitude_time_s(),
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

}  // namespace chutedyn::host
