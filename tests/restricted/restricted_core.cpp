// The core compiled as flight software compiles it: -fno-exceptions
// -fno-rtti -DEIGEN_NO_MALLOC (Eigen then asserts on any heap use). This file
// includes nothing but the core and the C library, so its object can be
// checked for references to malloc, operator new and the exception runtime.
#include <chutedyn/chutedyn.hpp>
#include <cmath>

namespace {

template <typename S>
int run_descent(double* w_final, double* attitude_final) {
  using namespace chutedyn;
  Parameters<S> p;
  p.canopy = {S(7.32), S(4.9776), S(1.2444), S(0.5), S(8), S(12), S(20)};
  p.payload = {S(100), S(4.5), S(0.9), S(0.25), S(8), S(2)};
  AeroTableData<S> table;
  table.add_point(S(0), S(0), S(0.80), S(0));
  table.add_point(deg_to_rad(S(45)), S(-0.32), S(0.53), S(0.10));
  table.add_point(deg_to_rad(S(90)), S(-0.08), S(0.31), S(0.20));
  InitialState<S> x0;
  x0.w_m_s = S(30);
  x0.theta_rad = deg_to_rad(S(2));
  Simulator<S, HalfSineGust<S>> sim;
  const auto gust = HalfSineGust<S>::make(S(3), S(4), S(10), Vector3<S>(S(0), S(1), S(0)));
  if (sim.init(p, table, x0, S(0.01), gust) != Status::ok) return 1;
  for (int i = 0; i < 6000; ++i)
    if (!sim.step().ok()) return 2;
  VariableStepSimulator<S> var;
  VariableStepOptions<S> o;
  o.absolute_tolerance = S(1e-5);
  if (var.init(p, table, x0, o) != Status::ok) return 3;
  if (var.advance_to(S(5)) != Status::ok) return 4;
  *w_final = static_cast<double>(sim.state()(state::w));
  *attitude_final = static_cast<double>(sim.outputs().attitude_rad);
  return 0;
}

}  // namespace

extern "C" int chutedyn_restricted_descent(int use_float, double* w_final, double* attitude_final) {
  return use_float != 0 ? run_descent<float>(w_final, attitude_final)
                        : run_descent<double>(w_final, attitude_final);
}
