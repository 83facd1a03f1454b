#include <chutedyn/chutedyn.hpp>
#include <cstdio>

int main() {
  using namespace chutedyn;
  Parameters<double> p;                                 // SI units throughout
  p.canopy = {7.32, 4.98, 1.24, 0.5, 8.0, 12.0, 20.0};  // D0, Dp, d, beta, mass, I_eq, I_ax
  p.payload = {100.0, 4.5, 0.9, 0.25, 8.0, 2.0};        // mass, l, CDp, Sp, I_eq, I_ax
  AeroTableData<double> table;                          // alpha, CL, CD, CM about the apex
  if (table.add_point(0.0, 0.0, 0.80, 0.0) != Status::ok ||
      table.add_point(deg_to_rad(90.0), -0.08, 0.31, 0.20) != Status::ok)
    return 1;
  InitialState<double> x0{0.0, 0.0, 30.0};  // u, v, w in m/s; the rest zero
  x0.theta_rad = deg_to_rad(30.0);
  Simulator<double> sim;  // still air; Simulator<double, MyWind> for your own wind
  if (sim.init(p, table, x0, 0.01) != Status::ok) return 1;
  for (int i = 0; i < 4000; ++i)
    if (!sim.step().ok()) return 2;
  std::printf("t = %.0f s: %.1f m below the start, attitude %.1f deg\n", sim.time_s(),
              sim.state()(state::z1), rad_to_deg(sim.outputs().attitude_rad));
}
