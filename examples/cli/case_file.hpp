// Reading a drop case (examples/cases/README.md) into plain host values,
// and turning them into the core's parameter structs for either scalar.
// Host tools only: this uses the heap, std::string and nlohmann::json.
#ifndef CHUTEDYN_EXAMPLES_CASE_FILE_HPP
#define CHUTEDYN_EXAMPLES_CASE_FILE_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "chutedyn/chutedyn.hpp"

namespace chutedyn::host {

struct TableRow {
  double alpha_deg, cl, cd, cm_apex;
};

enum class WindType { still, steady, half_sine_gust };

struct CaseWindSpec {
  WindType type = WindType::still;
  std::array<double, 3> velocity{};               // steady
  double amplitude = 0, duration = 0, start = 0;  // half_sine_gust
  std::array<double, 3> direction{};
  std::array<double, 3> steady{};
};

struct Case {
  std::string path;  // the case file as given
  std::string name, description;
  double rho = 1.225, g = 9.80665;
  double nominal_diameter = 0, inflated_diameter = 0, apex_to_centroid = 0;
  double ellipsoid_axis_ratio = 0.5;
  double canopy_mass = 0, canopy_inertia_equatorial = 0, canopy_inertia_axial = 0;
  std::string aero_table_path;  // resolved against the case file's folder
  std::vector<TableRow> table;
  bool has_apparent_mass = false;
  double k1 = 0, k3 = 0, k1p = 0, k3p = 0;
  double payload_mass = 0, payload_distance = 0, payload_cd = 0, payload_area = 0;
  double payload_inertia_equatorial = 0, payload_inertia_axial = 0;
  // Initial state, SI and radians (the file's _deg keys converted).
  std::array<double, 12> initial{};
  CaseWindSpec wind;
  double step = 0, duration = 0, output_interval = 0;
};

// k such that value = k * base, if there is one (within rounding): output
// intervals and durations must be whole numbers of steps.
bool whole_multiple(double value, double base, std::int64_t& k);

// Reads and checks a case file and its table. On failure returns false and
// sets error to a message naming the file, and the key or line.
bool load_case(const std::string& path, Case& out, std::string& error);

// Reads an aerodynamic table CSV (alpha_deg,CL,CD,CM_apex).
bool load_aero_table(const std::string& path, std::vector<TableRow>& rows, std::string& error);

template <typename Scalar>
Parameters<Scalar> make_parameters(const Case& c) {
  const auto s = [](double x) { return static_cast<Scalar>(x); };
  Parameters<Scalar> p;
  p.environment.air_density_kg_m3 = s(c.rho);
  p.environment.gravity_m_s2 = s(c.g);
  p.canopy.nominal_diameter_m = s(c.nominal_diameter);
  p.canopy.inflated_diameter_m = s(c.inflated_diameter);
  p.canopy.apex_to_centroid_m = s(c.apex_to_centroid);
  p.canopy.ellipsoid_axis_ratio = s(c.ellipsoid_axis_ratio);
  p.canopy.mass_kg = s(c.canopy_mass);
  p.canopy.inertia_equatorial_kg_m2 = s(c.canopy_inertia_equatorial);
  p.canopy.inertia_axial_kg_m2 = s(c.canopy_inertia_axial);
  p.canopy.override_apparent_mass = c.has_apparent_mass;
  p.canopy.apparent_mass = {s(c.k1), s(c.k3), s(c.k1p), s(c.k3p)};
  p.payload.mass_kg = s(c.payload_mass);
  p.payload.distance_m = s(c.payload_distance);
  p.payload.drag_coefficient = s(c.payload_cd);
  p.payload.reference_area_m2 = s(c.payload_area);
  p.payload.inertia_equatorial_kg_m2 = s(c.payload_inertia_equatorial);
  p.payload.inertia_axial_kg_m2 = s(c.payload_inertia_axial);
  return p;
}

template <typename Scalar>
Status make_table(const Case& c, AeroTableData<Scalar>& table) {
  table = AeroTableData<Scalar>{};
  for (const TableRow& r : c.table) {
    const Status s =
        table.add_point(deg_to_rad(static_cast<Scalar>(r.alpha_deg)), static_cast<Scalar>(r.cl),
                        static_cast<Scalar>(r.cd), static_cast<Scalar>(r.cm_apex));
    if (s != Status::ok) return s;
  }
  return table.validate();
}

template <typename Scalar>
InitialState<Scalar> make_initial_state(const Case& c) {
  const auto s = [&](int i) { return static_cast<Scalar>(c.initial[static_cast<size_t>(i)]); };
  InitialState<Scalar> x;
  x.u_m_s = s(state::u);
  x.v_m_s = s(state::v);
  x.w_m_s = s(state::w);
  x.p_rad_s = s(state::p);
  x.q_rad_s = s(state::q);
  x.r_rad_s = s(state::r);
  x.theta_rad = s(state::theta);
  x.phi_rad = s(state::phi);
  x.psi_rad = s(state::psi);
  x.x1_m = s(state::x1);
  x.y1_m = s(state::y1);
  x.z1_m = s(state::z1);
  return x;
}

// The case's wind as one source type (host side; the choice is made once,
// at construction, and the call is a switch on it).
template <typename Scalar>
class CaseWind {
 public:
  CaseWind() = default;
  explicit CaseWind(const CaseWindSpec& w) : type_(w.type) {
    const auto v = [](const std::array<double, 3>& a) {
      return Vector3<Scalar>(static_cast<Scalar>(a[0]), static_cast<Scalar>(a[1]),
                             static_cast<Scalar>(a[2]));
    };
    steady_.velocity_earth_m_s = v(w.velocity);
    gust_ = HalfSineGust<Scalar>::make(static_cast<Scalar>(w.amplitude),
                                       static_cast<Scalar>(w.duration),
                                       static_cast<Scalar>(w.start), v(w.direction), v(w.steady));
  }
  Vector3<Scalar> operator()(Scalar t, const Vector3<Scalar>& x) const {
    switch (type_) {
      case WindType::steady:
        return steady_(t, x);
      case WindType::half_sine_gust:
        return gust_(t, x);
      case WindType::still:
        break;
    }
    return Vector3<Scalar>::Zero();
  }
  Status validate() const {
    switch (type_) {
      case WindType::steady:
        return steady_.validate();
      case WindType::half_sine_gust:
        return gust_.validate();
      case WindType::still:
        break;
    }
    return Status::ok;
  }

 private:
  WindType type_ = WindType::still;
  SteadyWind<Scalar> steady_{};
  HalfSineGust<Scalar> gust_{};
};

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CASE_FILE_HPP
