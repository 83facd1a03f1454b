// The soak: long runs that nothing else in CI flies.
//
//   chutedyn_soak [--steps N] [--energy-steps M]
//
// 1. N steps (default 10^8) in each scalar, shared equally by the reference
//    drops below, each flown as the CLI flies it (its wind, its model
//    options). A drop is restarted from its initial state (reset()) when
//    it reaches the ground (a case with environment.origin_altitude: its
//    altitude above ground at or below 0); one without a ground every
//    kRestartSteps steps, 10^4 s of descent, so that its position stays far
//    inside the plausibility limit (core/state_limits.hpp, 1e7 m) and
//    float's resolution of it under 1 cm; and at the Euler form's
//    singularity (status euler_singularity, a named refusal that keeps the
//    state: the turbulent drops reach theta near 90 deg now and then over
//    hours), counted. Every other step must succeed and leave a finite
//    state; the first that does not ends the soak (exit 1) with the case,
//    scalar, step and status.
// 2. The conservation case (vacuum, no gravity: a torque-free, force-free
//    rigid body spinning with a small nutation; tests/conservation_test.cpp
//    flies 2 x 10^4 steps of it) for M steps (default 10^7, 10^5 s) in each
//    scalar: the largest relative drift of the kinetic energy, which the
//    exact motion conserves, printed (every 100th step, in double from the
//    state). Stated, not asserted: the figure is the integrator's and the
//    scalar's (bench/RESULTS.md).
// Prints one line per drop and scalar and per scalar of the energy run.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "case_file.hpp"

namespace {
using namespace chutedyn;

constexpr std::uint64_t kRestartSteps = 1000000;
const char* const kDrops[] = {"flat-circular-still-air", "aeroconical-still-air",
                              "flat-circular-gust",      "flat-circular-turbulence-severe",
                              "aeroconical-shear",       "aeroconical-high-altitude"};

host::Case load(const char* name) {
  host::Case c;
  std::string error;
  const std::string path = std::string(CHUTEDYN_SOURCE_DIR "/examples/cases/") + name + ".json";
  if (!host::load_case(path, c, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::exit(2);
  }
  return c;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <typename Scalar>
const char* scalar_name() {
  return sizeof(Scalar) == 4 ? "float" : "double";
}

// Flies one drop for `steps` steps; false (with a message) at the first
// step that fails or leaves a non-finite state.
template <typename Scalar>
bool soak_drop(const char* name, std::uint64_t steps) {
  const host::Case c = load(name);
  host::CaseAero<Scalar> aero;
  WindMix<Scalar> wind;
  Simulator<Scalar, WindMix<Scalar>, AttitudeForm::euler, Abm4, SelectableModel> sim;
  Status s = aero.make(c);
  if (s == Status::ok) s = host::make_wind<Scalar>(c, wind);
  if (s == Status::ok)
    s = aero.with([&](const auto& data) {
      return sim.init(host::make_parameters<Scalar>(c), data, host::make_initial_state<Scalar>(c),
                      host::narrow<Scalar>(c.step), wind);
    });
  if (s != Status::ok) {
    std::fprintf(stderr, "%s (%s): init: %s\n", name, scalar_name<Scalar>(), status_name(s));
    return false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t restarts = 0, singular = 0, since_restart = 0;
  double largest_speed = 0;
  for (std::uint64_t n = 1; n <= steps; ++n) {
    const StepResult<Scalar> r = sim.step();
    if (r.status == Status::euler_singularity) {
      // The Euler form's documented limit (theta near 90 deg, which the
      // turbulent drops reach now and then over hours): a named refusal
      // that kept the state, and a restart.
      ++singular;
      if (sim.reset() != Status::ok) {
        std::fprintf(stderr, "%s (%s): reset failed\n", name, scalar_name<Scalar>());
        return false;
      }
      since_restart = 0;
      continue;
    }
    if (!r.ok() || !sim.state().allFinite()) {
      std::fprintf(stderr, "%s (%s): step %llu (t = %.6g s after the last restart): %s\n", name,
                   scalar_name<Scalar>(), static_cast<unsigned long long>(n),
                   static_cast<double>(sim.time_s()),
                   r.ok() ? "a non-finite state" : status_name(r.status));
      return false;
    }
    const double speed = static_cast<double>(sim.state().template head<3>().norm());
    largest_speed = speed > largest_speed ? speed : largest_speed;
    const bool landed =
        c.origin_altitude > 0 && static_cast<double>(sim.state()(state::z1)) >= c.origin_altitude;
    if (landed || (c.origin_altitude <= 0 && ++since_restart == kRestartSteps)) {
      if (sim.reset() != Status::ok) {
        std::fprintf(stderr, "%s (%s): reset failed\n", name, scalar_name<Scalar>());
        return false;
      }
      since_restart = 0;
      ++restarts;
    }
  }
  std::printf(
      "soak %-32s %-6s %llu steps, all finite; %llu restarts (%s), %llu at the Euler "
      "singularity; largest speed %.3f m/s; %.1f s\n",
      name, scalar_name<Scalar>(), static_cast<unsigned long long>(steps),
      static_cast<unsigned long long>(restarts),
      c.origin_altitude > 0 ? "landed" : "every 10^6 steps",
      static_cast<unsigned long long>(singular), largest_speed, seconds_since(t0));
  return true;
}

// The conservation case: the reference parameters in vacuum without
// gravity, spinning at 2 rad/s about the axis with a small transverse rate.
template <typename Scalar>
bool energy_drift(std::uint64_t steps) {
  host::Case c = load("flat-circular-still-air");
  c.params.environment.air_density_kg_m3 = 0;
  c.params.environment.gravity_m_s2 = 0;
  const Parameters<Scalar> p = host::make_parameters<Scalar>(c);
  AeroTableData<Scalar> table;
  InitialState<Scalar> x0;
  x0.p_rad_s = Scalar(0.005);
  x0.q_rad_s = Scalar(-0.003);
  x0.r_rad_s = Scalar(2);
  Simulator<Scalar> sim;
  MassProperties<Scalar> mass;
  Status s = host::make_table(c, table);
  if (s == Status::ok) s = mass.compute(p);
  if (s == Status::ok) s = sim.init(p, table, x0, host::narrow<Scalar>(c.step));
  if (s != Status::ok) {
    std::fprintf(stderr, "energy (%s): init: %s\n", scalar_name<Scalar>(), status_name(s));
    return false;
  }
  const Matrix6<double> m = mass.mass_matrix.template cast<double>();
  const auto energy = [&] {
    const Vector6<double> v = sim.state().template head<6>().template cast<double>();
    return 0.5 * v.dot(m * v);
  };
  const double e0 = energy();
  double drift = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t n = 1; n <= steps; ++n) {
    if (!sim.step().ok()) {
      std::fprintf(stderr, "energy (%s): step %llu failed\n", scalar_name<Scalar>(),
                   static_cast<unsigned long long>(n));
      return false;
    }
    if (n % 100 == 0) {
      const double d = std::abs(energy() - e0) / e0;
      drift = d > drift ? d : drift;
    }
  }
  std::printf(
      "energy %-6s %llu steps (%.0f s): largest relative drift of the kinetic energy %.3e, "
      "at the end %.3e, %.1f s\n",
      scalar_name<Scalar>(), static_cast<unsigned long long>(steps),
      static_cast<double>(steps) * c.step, drift, std::abs(energy() - e0) / e0, seconds_since(t0));
  return true;
}

std::uint64_t count_argument(int argc, char** argv, const char* flag, std::uint64_t fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], flag) == 0) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(argv[i + 1], &end, 10);
      if (end == argv[i + 1] || *end != '\0' || v == 0) {
        std::fprintf(stderr, "%s: expected a positive whole number\n", flag);
        std::exit(2);
      }
      return v;
    }
  return fallback;
}
}  // namespace

int main(int argc, char** argv) {
  const std::uint64_t steps = count_argument(argc, argv, "--steps", 100000000);
  const std::uint64_t energy_steps = count_argument(argc, argv, "--energy-steps", 10000000);
  const std::uint64_t drops = sizeof kDrops / sizeof kDrops[0];
  bool ok = true;
  for (std::uint64_t i = 0; i < drops; ++i) {
    // N shared out whole: the first N mod drops drops fly one step more.
    const std::uint64_t share = steps / drops + (i < steps % drops ? 1 : 0);
    ok = ok && soak_drop<float>(kDrops[i], share);
    ok = ok && soak_drop<double>(kDrops[i], share);
  }
  ok = ok && energy_drift<float>(energy_steps) && energy_drift<double>(energy_steps);
  return ok ? 0 : 1;
}
