// The core's structs from the constants that generate_case_header.cmake
// wrote from the case file (drop_case.hpp, included first): parameters,
// initial state, table and control channels, for the firmware and the
// target benchmarks.
#ifndef CHUTEDYN_EXAMPLES_FIRMWARE_CASE_STRUCTS_HPP
#define CHUTEDYN_EXAMPLES_FIRMWARE_CASE_STRUCTS_HPP

#include "chutedyn/chutedyn.hpp"
#include "drop_case.hpp"

namespace drop_case {

template <typename S>
chutedyn::Parameters<S> parameters() {
  const auto c = [](double x) { return static_cast<S>(x); };
  chutedyn::Parameters<S> p;
  p.environment.air_density_kg_m3 = c(rho);
  p.environment.gravity_m_s2 = c(g);
  p.canopy.nominal_diameter_m = c(nominal_diameter);
  p.canopy.inflated_diameter_m = c(inflated_diameter);
  p.canopy.apex_to_centroid_m = c(apex_to_centroid);
  p.canopy.ellipsoid_axis_ratio = c(ellipsoid_axis_ratio);
  p.canopy.mass_kg = c(canopy_mass);
  p.canopy.inertia_equatorial_kg_m2 = c(canopy_inertia_equatorial);
  p.canopy.inertia_axial_kg_m2 = c(canopy_inertia_axial);
  p.payload.mass_kg = c(payload_mass);
  p.payload.distance_m = c(payload_distance);
  p.payload.drag_coefficient = c(payload_drag_coefficient);
  p.payload.reference_area_m2 = c(payload_reference_area);
  p.payload.inertia_equatorial_kg_m2 = c(payload_inertia_equatorial);
  p.payload.inertia_axial_kg_m2 = c(payload_inertia_axial);
  return p;
}

template <typename S>
chutedyn::InitialState<S> initial_state() {
  const auto c = [](double x) { return static_cast<S>(x); };
  const auto rad = [&](double deg) { return chutedyn::deg_to_rad(c(deg)); };
  chutedyn::InitialState<S> x;
  x.u_m_s = c(initial_u);
  x.v_m_s = c(initial_v);
  x.w_m_s = c(initial_w);
  x.p_rad_s = rad(initial_p_deg_s);
  x.q_rad_s = rad(initial_q_deg_s);
  x.r_rad_s = rad(initial_r_deg_s);
  x.theta_rad = rad(initial_theta_deg);
  x.phi_rad = rad(initial_phi_deg);
  x.psi_rad = rad(initial_psi_deg);
  x.x1_m = c(initial_x1);
  x.y1_m = c(initial_y1);
  x.z1_m = c(initial_z1);
  return x;
}

template <typename S>
chutedyn::Status aero_table(chutedyn::AeroTableData<S>& out) {
  const auto c = [](double x) { return static_cast<S>(x); };
  out = chutedyn::AeroTableData<S>{};
  for (int i = 0; i < table_rows; ++i) {
    const double* r = table[i];
    const chutedyn::Status s =
        out.add_point(chutedyn::deg_to_rad(c(r[0])), c(r[1]), c(r[2]), c(r[3]));
    if (s != chutedyn::Status::ok) return s;
  }
  return out.validate();
}

// The case's control channels for a simulator with room for N (the
// count is the case's; more than N is refused by the simulator's init).
template <typename S, int N>
chutedyn::ControlSetup<S, N> controls() {
  const auto c = [](double x) { return static_cast<S>(x); };
  chutedyn::ControlSetup<S, N> k;
  k.count = control_channels;
  for (int i = 0; i < control_channels && i < N; ++i) {
    const double* r = control[i];
    chutedyn::ControlChannel<S>& ch = k.channel[i];
    ch.time_constant_s = c(r[0]);
    ch.cx = c(r[1]);
    ch.cy = c(r[2]);
    ch.cz = c(r[3]);
    ch.cl_apex = c(r[4]);
    ch.cm_apex = c(r[5]);
    ch.cn_apex = c(r[6]);
    ch.initial_command = c(r[7]);
    ch.initial_position = c(r[8]);
  }
  return k;
}

}  // namespace drop_case

#endif  // CHUTEDYN_EXAMPLES_FIRMWARE_CASE_STRUCTS_HPP
