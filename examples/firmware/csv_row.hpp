// One row of the host CLI's CSV (examples/cli/run_case.cpp: MODEL.md
// section 7's 16 columns, then each control channel's position) printed
// from a simulator, for the firmware examples: the host compares them with
// its own run.
#ifndef CHUTEDYN_EXAMPLES_FIRMWARE_CSV_ROW_HPP
#define CHUTEDYN_EXAMPLES_FIRMWARE_CSV_ROW_HPP

#include <cstdio>

#include "chutedyn/chutedyn.hpp"

namespace drop_case {

// MODEL.md section 7's 16 values at time t (s) of a state and its outputs,
// in the CSV's units (deg and deg/s for angles and rates). The host CLI's
// rows are these values too (examples/cli/run_case.hpp).
template <typename S>
void csv_values(double t, const chutedyn::StateVector<S>& y, const chutedyn::Outputs<S>& o,
                double (&row)[16]) {
  using namespace chutedyn;
  const auto d = [](S x) { return static_cast<double>(x); };
  const auto deg = [](S x) { return static_cast<double>(rad_to_deg(x)); };
  const double values[16] = {t,
                             d(y(state::x1)),
                             d(y(state::y1)),
                             d(y(state::z1)),
                             d(y(state::u)),
                             d(y(state::v)),
                             d(y(state::w)),
                             deg(y(state::p)),
                             deg(y(state::q)),
                             deg(y(state::r)),
                             deg(y(state::theta)),
                             deg(y(state::phi)),
                             deg(y(state::psi)),
                             deg(o.attitude_rad),
                             deg(o.air.alpha_c_rad),
                             d(o.air.airspeed_c_m_s())};
  for (int i = 0; i < 16; ++i)
    row[i] = values[i];
}

template <class Sim>
void print_csv_row(double t, const Sim& sim) {
  using namespace chutedyn;
  using S = typename Sim::State::Scalar;
  const auto d = [](S x) { return static_cast<double>(x); };
  double row[16];
  csv_values<S>(t, sim.state(), sim.outputs(), row);
  const char* fmt = sizeof(S) == 4 ? "%.9g" : "%.12g";
  for (int i = 0; i < 16; ++i) {
    if (i > 0) std::fputc(',', stdout);
    std::printf(i == 0 ? "%.10g" : fmt, row[i]);
  }
  for (int i = 0; i < sim.control_count(); ++i) {
    std::fputc(',', stdout);
    std::printf(fmt, d(sim.control_position(i)));
  }
  std::fputc('\n', stdout);
}

}  // namespace drop_case

#endif  // CHUTEDYN_EXAMPLES_FIRMWARE_CSV_ROW_HPP
