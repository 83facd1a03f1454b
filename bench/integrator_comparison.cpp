// chutedyn's step against the integrators a user would pick instead, on the
// same right-hand side (the flat circular model in still air, from the
// settled 20 s state, restored every 1000 steps): boost.odeint's
// adams_bashforth_moulton<4> and runge_kutta4 (Debian's libboost-dev, used
// only here), and a plain RK4 (chutedyn's rk4_step). All are fixed-step
// with a std::array / Eigen fixed-size state, so none allocates.
//
//   build/bench/chutedyn_bench "[comparison]"    Catch2 timings
//   build/bench/chutedyn_bench "[ratios]"        the ratio table (interleaved rounds)
//
// Timings on the shared machines here are noisy, so the ratio table times
// every method in the same rounds, interleaved, and reports the ratios of
// their medians: a baseline run in the same process.
#define CATCH_CONFIG_ENABLE_BENCHMARKING
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_support.hpp"

namespace {

using namespace chutedyn;
namespace odeint = boost::numeric::odeint;

template <typename S>
using Array = std::array<S, kStateSize>;

// The model's right-hand side in the form odeint calls, counting calls.
template <typename S>
struct OdeintSystem {
  const Model<S>* model;
  long* calls;
  void operator()(const Array<S>& x, Array<S>& dxdt, S t) const {
    ++*calls;
    const Eigen::Map<const StateVector<S>> y(x.data());
    StateVector<S> d;
    Diagnostics<S> diag;
    model->derivatives(t, y, StillAir<S>(), d, diag);
    Eigen::Map<StateVector<S>>(dxdt.data()) = d;
  }
};

// The same for chutedyn's rk4_step.
template <typename S>
struct PlainSystem {
  const Model<S>* model;
  long* calls;
  std::uint32_t operator()(S t, const StateVector<S>& y, StateVector<S>& dydt) const {
    ++*calls;
    Diagnostics<S> diag;
    return model->derivatives(t, y, StillAir<S>(), dydt, diag);
  }
};

template <typename S>
using QuaternionSimulator = Simulator<S, StillAir<S>, AttitudeForm::quaternion>;
// Kirchhoff's equations compiled in (model/options.hpp).
using KirchhoffModel = ModelOf<TableCanopy, KirchhoffEquations, ConstantDensity>;
template <typename S>
using KirchhoffSimulator = Simulator<S, StillAir<S>, AttitudeForm::euler, Abm4, KirchhoffModel>;

template <typename S>
struct Setup {
  Simulator<S> settled = bench::settled_reference<S>();
  // The options' costs on the same swing (quaternion.md, kirchhoff.md).
  QuaternionSimulator<S> settled_quaternion =
      bench::settled_variant<S, AttitudeForm::quaternion>(settled, EquationsOfMotion::paper);
  KirchhoffSimulator<S> settled_kirchhoff =
      bench::settled_variant<S, AttitudeForm::euler, KirchhoffModel>(settled,
                                                                     EquationsOfMotion::kirchhoff);
};

// The four methods, each advancing its own state by one step per call.
template <typename S>
struct Methods {
  const Setup<S>& setup;
  const S h = S(0.01);
  long calls = 0;
  Simulator<S> sim;
  odeint::adams_bashforth_moulton<4, Array<S>, S> abm;
  odeint::runge_kutta4<Array<S>, S> rk4;
  Array<S> x_abm{}, x_rk4{};
  StateVector<S> y_plain;
  S t_abm = 0, t_rk4 = 0, t_plain = 0;
  int n_sim = 0, n_abm = 0, n_rk4 = 0, n_plain = 0;

  QuaternionSimulator<S> qsim;
  KirchhoffSimulator<S> ksim;
  int n_q = 0, n_k = 0;

  explicit Methods(const Setup<S>& s)
      : setup(s), sim(s.settled), qsim(s.settled_quaternion), ksim(s.settled_kirchhoff) {
    restart_all();
  }
  std::uint32_t step_quaternion() {
    if (++n_q % 1000 == 0) qsim = setup.settled_quaternion;
    return qsim.step().flags;
  }
  // Every 200 steps: with Kirchhoff's equations the flat circular canopy's
  // swing grows (kirchhoff.md) and would tumble within 10 s.
  std::uint32_t step_kirchhoff() {
    if (++n_k % 200 == 0) ksim = setup.settled_kirchhoff;
    return ksim.step().flags;
  }

  Array<S> settled_array() const {
    Array<S> a{};
    Eigen::Map<StateVector<S>>(a.data()) = setup.settled.state();
    return a;
  }
  void restart_abm() {
    x_abm = settled_array();
    t_abm = setup.settled.time_s();
    abm.initialize(odeint::runge_kutta4<Array<S>, S>(), OdeintSystem<S>{&sim.model(), &calls},
                   x_abm, t_abm, h);
  }
  void restart_all() {
    sim = setup.settled;
    restart_abm();
    x_rk4 = settled_array();
    t_rk4 = setup.settled.time_s();
    y_plain = setup.settled.state();
    t_plain = setup.settled.time_s();
  }
  std::uint32_t step_chutedyn() {
    if (++n_sim % 1000 == 0) sim = setup.settled;
    return sim.step().flags;
  }
  S step_abm() {
    if (++n_abm % 1000 == 0) restart_abm();
    abm.do_step(OdeintSystem<S>{&sim.model(), &calls}, x_abm, t_abm, h);
    t_abm += h;
    return x_abm[0];
  }
  S step_rk4() {
    if (++n_rk4 % 1000 == 0) {
      x_rk4 = settled_array();
      t_rk4 = setup.settled.time_s();
    }
    rk4.do_step(OdeintSystem<S>{&sim.model(), &calls}, x_rk4, t_rk4, h);
    t_rk4 += h;
    return x_rk4[0];
  }
  S step_plain() {
    if (++n_plain % 1000 == 0) {
      y_plain = setup.settled.state();
      t_plain = setup.settled.time_s();
    }
    PlainSystem<S> sys{&sim.model(), &calls};
    rk4_step(sys, t_plain, h, y_plain);
    t_plain += h;
    return y_plain(0);
  }
  std::uint32_t rhs() {
    StateVector<S> d;
    Diagnostics<S> diag;
    return sim.model().derivatives(t_plain, setup.settled.state(), StillAir<S>(), d, diag);
  }
  // The same evaluation, but each call's input depends on the last call's
  // output (the state plus 0 times the last derivative: the same state, and
  // a real data dependency), as the evaluations inside a step do: the
  // processor cannot overlap one with the next. The plain rhs() measures
  // independent calls, which a step never makes.
  StateVector<S> chain = StateVector<S>::Zero();
  std::uint32_t rhs_chained() {
    const StateVector<S> y = setup.settled.state() + S(0) * chain;
    Diagnostics<S> diag;
    return sim.model().derivatives(t_plain, y, StillAir<S>(), chain, diag);
  }
};

template <typename S>
void comparison_benchmarks(const char* name) {
  const Setup<S> setup;
  Methods<S> m(setup);
  const std::string n = name;
  BENCHMARK("chutedyn step (ABM4 PECE) " + n) {
    return m.step_chutedyn();
  };
  BENCHMARK("odeint adams_bashforth_moulton<4> " + n) {
    return m.step_abm();
  };
  BENCHMARK("odeint runge_kutta4 " + n) {
    return m.step_rk4();
  };
  BENCHMARK("plain RK4 (chutedyn rk4_step) " + n) {
    return m.step_plain();
  };
  BENCHMARK("right-hand side " + n) {
    return m.rhs();
  };
}

// Median ns per call of each method over interleaved rounds.
template <typename S>
void ratio_table(const char* name) {
  const Setup<S> setup;
  Methods<S> m(setup);
  constexpr int kRounds = 41, kCalls = 2000;
  using Clock = std::chrono::steady_clock;
  constexpr int kMethods = 8;
  std::vector<double> t[kMethods];
  volatile double sink = 0;
  const auto time = [&](int which) {
    const auto t0 = Clock::now();
    for (int i = 0; i < kCalls; ++i) {
      switch (which) {
        case 0:
          sink = sink + m.step_chutedyn();
          break;
        case 1:
          sink = sink + static_cast<double>(m.step_abm());
          break;
        case 2:
          sink = sink + static_cast<double>(m.step_rk4());
          break;
        case 3:
          sink = sink + static_cast<double>(m.step_plain());
          break;
        case 4:
          sink = sink + m.rhs();
          break;
        case 5:
          sink = sink + m.rhs_chained();
          break;
        case 6:
          sink = sink + m.step_quaternion();
          break;
        default:
          sink = sink + m.step_kirchhoff();
          break;
      }
    }
    const std::chrono::duration<double, std::nano> d = Clock::now() - t0;
    return d.count() / kCalls;
  };
  for (int r = 0; r < kRounds; ++r)
    for (int w = 0; w < kMethods; ++w)
      t[w].push_back(time(w));
  double med[kMethods];
  for (int w = 0; w < kMethods; ++w) {
    std::sort(t[w].begin(), t[w].end());
    med[w] = t[w][kRounds / 2];
  }
  // Right-hand-side evaluations per step of each method (counted).
  long per_step[4];
  m.restart_all();
  for (int w = 1; w < 4; ++w) {
    m.calls = 0;
    for (int i = 0; i < 100; ++i)
      (w == 1) ? (void)m.step_abm() : (w == 2) ? (void)m.step_rk4() : (void)m.step_plain();
    per_step[w] = m.calls;
  }
  per_step[0] = 200;  // PECE: two evaluations per step (RK4 start-up steps aside)
  const char* names[kMethods] = {"chutedyn step (ABM4 PECE)",
                                 "odeint adams_bashforth_moulton<4>",
                                 "odeint runge_kutta4",
                                 "plain RK4",
                                 "right-hand side",
                                 "right-hand side, chained calls",
                                 "chutedyn step, quaternion attitude",
                                 "chutedyn step, Kirchhoff equations"};
  std::printf("\n%s, median of %d interleaved rounds of %d calls:\n", name, kRounds, kCalls);
  std::printf("  %-36s %9s %12s %14s\n", "method", "ns/step", "RHS/step", "vs chutedyn");
  for (int w = 0; w < kMethods; ++w) {
    if (w < 4 || w >= 6)
      std::printf("  %-36s %9.1f %12.2f %13.2fx\n", names[w], med[w],
                  static_cast<double>(w < 4 ? per_step[w] : per_step[0]) / 100.0, med[w] / med[0]);
    else
      std::printf("  %-36s %9.1f %12s %13.2fx\n", names[w], med[w], "1", med[w] / med[0]);
  }
  std::printf("  chutedyn step / right-hand side: %.2f;  chutedyn / odeint ABM4: %.2f\n",
              med[0] / med[4], med[0] / med[1]);
  std::printf("  chutedyn step / chained right-hand side: %.2f\n", med[0] / med[5]);
  CHECK(sink == sink);
}

}  // namespace

TEST_CASE("integrators on the same right-hand side", "[.][benchmark][comparison]") {
  comparison_benchmarks<float>("float");
  comparison_benchmarks<double>("double");
}

TEST_CASE("ratios to the same-process baselines", "[.][ratios]") {
  ratio_table<float>("float");
  ratio_table<double>("double");
}
