// Both scalars side by side, through the installed package.
#include <chutedyn/chutedyn.hpp>
#include <cstdio>

template <typename S>
int drop() {
  using namespace chutedyn;
  Parameters<S> p;
  p.canopy = {S(7.32), S(4.9776), S(1.2444), S(0.5), S(8), S(12), S(20)};
  p.payload = {S(100), S(4.5), S(0.9), S(0.25), S(8), S(2)};
  AeroTableData<S> table;
  table.add_point(S(0), S(0), S(0.8), S(0));
  table.add_point(deg_to_rad(S(90)), S(-0.08), S(0.31), S(0.2));
  InitialState<S> x0;
  x0.w_m_s = S(30);
  Simulator<S> sim;
  if (sim.init(p, table, x0, S(0.01)) != Status::ok) return 1;
  for (int i = 0; i < 1000; ++i)
    if (!sim.step().ok()) return 2;
  std::printf("%s: w = %.3f m/s after 10 s\n", sizeof(S) == 4 ? "float" : "double",
              static_cast<double>(sim.state()(state::w)));
  return sim.state()(state::w) > S(6) && sim.state()(state::w) < S(8) ? 0 : 3;
}

int main() {
  std::printf("chutedyn %s, default scalar %zu bytes\n", CHUTEDYN_VERSION_STRING,
              sizeof(chutedyn::Real));
  return drop<float>() + drop<double>();
}
