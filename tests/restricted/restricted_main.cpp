// Runs the core built with -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC and
// checks what it computed. A plain program (GoogleTest needs exceptions and
// RTTI in the translation units that use it); exit code 0 means pass.
#include <cmath>
#include <cstdio>

extern "C" int chutedyn_restricted_descent(int use_float, double* w_final, double* attitude_final);
extern "C" int chutedyn_restricted_sensor_drop(int use_float, double* y1_final);
extern "C" int chutedyn_restricted_stability(int use_float, double* descent_m_s,
                                             double* least_stable_per_s);

int main() {
  // Terminal speed of the restricted build's canopy in axial descent:
  // sqrt(2 m g / (rho (CT(0) S0 + CDp Sp))) with CT(0) = 0.80, S0 = pi 7.32^2/4.
  const double s0 = 3.14159265358979 * 7.32 * 7.32 / 4;
  const double w_terminal = std::sqrt(2 * 108 * 9.80665 / (1.225 * (0.80 * s0 + 0.9 * 0.25)));
  int failures = 0;
  for (int use_float = 0; use_float < 2; ++use_float) {
    double w = 0, attitude = 0;
    const int status = chutedyn_restricted_descent(use_float, &w, &attitude);
    // After 60 s a 2 deg start has settled (the 3 m/s gust passed at 10-14 s).
    const bool ok = status == 0 && std::abs(w - w_terminal) < 0.05 * w_terminal &&
                    std::isfinite(attitude) && attitude < 0.2;
    std::printf("%s: status %d, w %.4f m/s (terminal %.4f), attitude %.5f rad: %s\n",
                use_float ? "float" : "double", status, w, w_terminal, attitude,
                ok ? "ok" : "FAILED");
    failures += ok ? 0 : 1;
  }
  for (int use_float = 0; use_float < 2; ++use_float) {
    // 10 s of a 4 m/s east wind from the sensor, then the fallback's profile
    // (3.5 falling to 2.4 m/s east at the heights passed) plus light
    // turbulence: the air moves about 70 m east; the canopy starts at rest
    // and lags it by a few seconds.
    double y1 = 0;
    const int failed = chutedyn_restricted_sensor_drop(use_float, &y1);
    const bool ok = failed == 0 && y1 > 40 && y1 < 75;
    std::printf("%s: sensor drop: %d failed steps, y1 %.2f m: %s\n", use_float ? "float" : "double",
                failed, y1, ok ? "ok" : "FAILED");
    failures += ok ? 0 : 1;
  }
  for (int use_float = 0; use_float < 2; ++use_float) {
    // The vertical trim is the terminal speed above (to rounding); the
    // restoring table makes every mode decay.
    double descent = 0, least_stable = 0;
    const int status = chutedyn_restricted_stability(use_float, &descent, &least_stable);
    const bool ok =
        status == 0 && std::abs(descent - w_terminal) < 1e-5 * w_terminal && least_stable < 0;
    std::printf("%s: stability: status %d, trim %.6f m/s, least stable mode %.5f /s: %s\n",
                use_float ? "float" : "double", status, descent, least_stable,
                ok ? "ok" : "FAILED");
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
