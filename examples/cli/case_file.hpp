// Reading a drop case (examples/cases/README.md) into plain host values,
// and turning them into the core's parameter structs for either scalar.
// Host tools only: this uses the heap, std::string and nlohmann::json.
#ifndef CHUTEDYN_EXAMPLES_CASE_FILE_HPP
#define CHUTEDYN_EXAMPLES_CASE_FILE_HPP

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "chutedyn/chutedyn.hpp"

namespace chutedyn::host {

struct TableRow {
  double alpha_deg, cl, cd, cm_apex;
};

// One row of a two-angle grid CSV (aero_grid.hpp's coefficients).
struct GridRow {
  double alpha_deg, azimuth_deg, cx, cy, cz, cl_apex, cm_apex, cn_apex;
};
inline constexpr const char* kAeroGridHeader =
    "alpha_deg,azimuth_deg,cx,cy,cz,cl_apex,cm_apex,cn_apex";

enum class WindType { still, steady, half_sine_gust, one_minus_cosine_gust, profile, dryden };

// One wind source of the case (a "sum" is a list of these).
struct WindSourceSpec {
  WindType type = WindType::still;
  std::array<double, 3> velocity{};                 // steady
  double amplitude = 0, duration = 0, start = 0;    // half_sine_gust (and start for 1-cos)
  std::array<double, 3> direction{};                // both gusts
  std::array<double, 3> steady{};                   // half_sine_gust
  double rise_time = 0;                             // one_minus_cosine_gust
  bool pulse = false;                               // one_minus_cosine_gust shape
  std::vector<std::array<double, 4>> points;        // profile: altitude, vx, vy, vz
  std::uint64_t seed = 1;                           // dryden
  double w20 = 0, heading = 0, airspeed_floor = 1;  // dryden (heading in rad)
  // A sounding (wind.type "sounding"): a profile read from a file in the
  // meteorologists' convention (lib/docs/earth.md). The file as resolved;
  // its rows as height above the ground (m), the direction the wind blows
  // from (deg, clockwise from north) and the speed (m/s); and the Monte
  // Carlo's dispersion of it. `points` are made from them (apply_sounding).
  std::string sounding_path;
  std::vector<std::array<double, 3>> sounding;
  double sounding_speed_scale = 1, sounding_direction_offset_deg = 0;
};

// The profile points of a sounding, [height, north, east, 0], from its
// rows with its speed scale and direction offset: wind from d at speed s
// moves the air toward d + 180 deg: north -s cos d, east -s sin d.
void apply_sounding(WindSourceSpec& w);

struct CaseWindSpec {
  std::vector<WindSourceSpec> sources;  // empty: still air
};

// The control channels of a case (MODEL.md section 8; controls.* keys).
// At most kMaxCaseControlChannels: the tools' simulators have that room.
inline constexpr int kMaxCaseControlChannels = 8;
struct ControlChannelSpec {
  std::string name;  // [a-z0-9_]+, unique: the CSV's column a_<name>
  double time_constant = 0, cx = 0, cy = 0, cz = 0, cl_apex = 0, cm_apex = 0, cn_apex = 0;
};
struct ControlScheduleRow {
  std::int64_t step = 0;         // t / integration.step: the row holds from this step's start
  double t = 0;                  // s, as the file gives it
  std::vector<double> commands;  // one per channel, in [-1, 1]
};
struct ControlsSpec {
  std::vector<ControlChannelSpec> channels;  // empty: no controls
  std::vector<ControlScheduleRow> schedule;  // first at t = 0, t strictly increasing
  std::vector<double> initial;               // positions at t = 0, one per channel
};

// Guidance in the loop (guidance.* keys, examples/guidance/): the slip
// guidance flies the case's slip channels toward a target on the ground
// (environment.origin_altitude > 0) from a simulated GNSS receiver.
struct GuidanceSpec {
  bool enabled = false;                    // the case has a guidance block
  std::array<double, 2> target{};          // x1, y1 of the aim point, m
  std::array<int, 2> slip_channels{0, 1};  // indices of the slips along body x and body y
  std::array<double, 2> authority{};       // horizontal speed of each at +1, m/s
  double gain = 0.8, wind_time_constant = 4, min_time_to_go = 2;
  double predict_interval = 1, scratch_step = 0.1;
  double gnss_interval = 0.2, gnss_sigma_position = 1.5, gnss_sigma_velocity = 0.1;
  std::uint64_t gnss_seed = 1;
  // montecarlo: each run's steady wind, speed |N(mean, sigma)| from a
  // direction uniform in [0, 360) deg, in place of the case's wind.
  double wind_speed_mean = 2, wind_speed_sigma = 1;
};

// Where the drop is on the Earth (release.* keys; lib/docs/earth.md): the
// WGS84 position of the canopy centroid at t = 0, where the model's Earth
// axes (x1 north, y1 east, z1 down) touch the Earth's tangent plane.
struct ReleaseSpec {
  bool given = false;
  double latitude_deg = 0, longitude_deg = 0;
  double height_m = 0;  // above the WGS84 ellipsoid
};

struct Case {
  std::string path;  // the case file as given
  std::string name, description;
  // Every physical parameter, read by its key (model/parameter_list.h), in
  // double; make_parameters<S>() gives them in another scalar.
  Parameters<double> params{};
  double origin_altitude = 0;      // altitude above ground of the Earth origin, m
  std::string attitude = "euler";  // or "quaternion" (lib/docs/quaternion.md)
  std::string aero_table_path;     // resolved against the case file's folder
  std::vector<TableRow> table;     // empty when the grid is given
  std::string aero_grid_path;      // canopy.aero_grid (lib/docs/plane_symmetry.md), or empty
  std::vector<GridRow> grid;
  // Initial state, SI and radians (the file's _deg keys converted).
  std::array<double, 12> initial{};
  CaseWindSpec wind;
  ControlsSpec controls;
  GuidanceSpec guidance;
  ReleaseSpec release;
  double step = 0, duration = 0, output_interval = 0;
};

// Every file a case reads: itself, its table or grid, its soundings.
std::vector<std::string> case_input_files(const Case& c);

// A case's double in Scalar. A double beyond float's range becomes the
// infinity of its sign (a plain conversion would be undefined behaviour),
// which the core's checks then refuse by name as not finite.
template <typename Scalar>
Scalar narrow(double x) {
  static_assert(std::is_floating_point_v<Scalar>, "a floating-point scalar");
  if constexpr (!std::is_same_v<Scalar, double>) {
    constexpr double largest = static_cast<double>(std::numeric_limits<Scalar>::max());
    if (x > largest) return std::numeric_limits<Scalar>::infinity();
    if (x < -largest) return -std::numeric_limits<Scalar>::infinity();
  }
  return static_cast<Scalar>(x);
}

// k such that value = k * base, if there is one (within rounding): output
// intervals and durations must be whole numbers of steps.
bool whole_multiple(double value, double base, std::int64_t& k);

// Reads and checks a case file and its table. On failure returns false and
// sets error to a message naming the file, and the key or line.
bool load_case(const std::string& path, Case& out, std::string& error);

// The same from a case file's text: path names it in messages and is what
// the table's and grid's paths are resolved against. Reads no other file:
// the table or grid is left empty (load_case reads it).
bool parse_case(const std::string& text, const std::string& path, Case& out, std::string& error);

// Reads the table or the grid a parsed case names (c.path names the case
// in messages).
bool load_case_tables(Case& c, std::string& error);

// Reads an aerodynamic table CSV (alpha_deg,CL,CD,CM_apex).
bool load_aero_table(const std::string& path, std::vector<TableRow>& rows, std::string& error);
// Reads a two-angle grid CSV (kAeroGridHeader), alpha-major.
bool load_aero_grid(const std::string& path, std::vector<GridRow>& rows, std::string& error);
// The same from the file's text (path names it in messages).
bool parse_aero_table(const std::string& text, const std::string& path, std::vector<TableRow>& rows,
                      std::string& error);
bool parse_aero_grid(const std::string& text, const std::string& path, std::vector<GridRow>& rows,
                     std::string& error);

// The case's parameters in Scalar, field by field.
template <typename Scalar>
Parameters<Scalar> make_parameters(const Case& c) {
  Parameters<Scalar> p;
  for_each_parameter(
      [](const ParameterField& /*field*/, auto& to, const auto& from) {
        using T = std::remove_reference_t<decltype(to)>;
        if constexpr (std::is_floating_point_v<T>) {
          to = narrow<T>(from);
        } else {
          to = static_cast<T>(from);
        }
      },
      p, c.params);
  return p;
}

// An angle of a table's or a grid's row (degrees, as the file holds it) in
// radians, converted in Scalar: every user of the rows (the simulator's
// data, the C API's arrays of the FMU) converts them alike, so that they
// fly the same bits.
template <typename Scalar>
Scalar row_angle_rad(double degrees) {
  return deg_to_rad(narrow<Scalar>(degrees));
}

template <typename Scalar>
Status make_table(const Case& c, AeroTableData<Scalar>& table) {
  table = AeroTableData<Scalar>{};
  for (const TableRow& r : c.table) {
    const Status s = table.add_point(row_angle_rad<Scalar>(r.alpha_deg), narrow<Scalar>(r.cl),
                                     narrow<Scalar>(r.cd), narrow<Scalar>(r.cm_apex));
    if (s != Status::ok) return s;
  }
  return table.validate();
}

// The caller-owned arrays an AeroGrid views (aero_grid.hpp).
template <typename Scalar>
struct HostGrid {
  std::vector<Scalar> alpha, azimuth;
  std::vector<AeroGridPoint<Scalar>> points;
  AeroGrid<Scalar> view() const {
    return {alpha.data(), alpha.size(), azimuth.data(), azimuth.size(), points.data()};
  }
};

// Rows in the file's order (alpha-major, checked by load_aero_grid).
template <typename Scalar>
Status make_grid_from_rows(const std::vector<GridRow>& rows, HostGrid<Scalar>& g) {
  g = HostGrid<Scalar>{};
  const auto s = [](double x) { return narrow<Scalar>(x); };
  for (const GridRow& r : rows) {
    const Scalar alpha = row_angle_rad<Scalar>(r.alpha_deg);
    const Scalar azimuth = row_angle_rad<Scalar>(r.azimuth_deg);
    if (g.alpha.empty() || alpha != g.alpha.back()) g.alpha.push_back(alpha);
    if (g.alpha.size() == 1) g.azimuth.push_back(azimuth);
    g.points.push_back({s(r.cx), s(r.cy), s(r.cz), s(r.cl_apex), s(r.cm_apex), s(r.cn_apex)});
  }
  if (g.points.size() != g.alpha.size() * g.azimuth.size()) return Status::aero_grid_shape_invalid;
  return g.view().validate();
}

template <typename Scalar>
Status make_grid(const Case& c, HostGrid<Scalar>& g) {
  return make_grid_from_rows(c.grid, g);
}

// The case's aerodynamic data, whichever of the two it gives: with(f)
// calls f with the AeroTableData or the AeroGrid (an init, say).
template <typename Scalar>
struct CaseAero {
  AeroTableData<Scalar> table;
  HostGrid<Scalar> grid;
  bool two_angle = false;

  Status make(const Case& c) {
    two_angle = !c.grid.empty();
    return two_angle ? make_grid(c, grid) : make_table(c, table);
  }
  template <class F>
  Status with(F f) const {
    return two_angle ? f(grid.view()) : f(table);
  }
};

template <typename Scalar>
InitialState<Scalar> make_initial_state(const Case& c) {
  const auto s = [&](int i) { return narrow<Scalar>(c.initial[static_cast<size_t>(i)]); };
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

// The case's wind as a WindMix (a fixed-slot sum, no heap).
// The control setup of the case in Scalar: the schedule's first row gives
// the commands at t = 0.
template <typename Scalar>
ControlSetup<Scalar, kMaxCaseControlChannels> make_controls(const Case& c) {
  ControlSetup<Scalar, kMaxCaseControlChannels> setup;
  const ControlsSpec& k = c.controls;
  setup.count = static_cast<int>(k.channels.size());
  for (size_t i = 0; i < k.channels.size() && i < kMaxCaseControlChannels; ++i) {
    const ControlChannelSpec& ch = k.channels[i];
    ControlChannel<Scalar>& out = setup.channel[i];
    out.time_constant_s = narrow<Scalar>(ch.time_constant);
    out.cx = narrow<Scalar>(ch.cx);
    out.cy = narrow<Scalar>(ch.cy);
    out.cz = narrow<Scalar>(ch.cz);
    out.cl_apex = narrow<Scalar>(ch.cl_apex);
    out.cm_apex = narrow<Scalar>(ch.cm_apex);
    out.cn_apex = narrow<Scalar>(ch.cn_apex);
    if (!k.schedule.empty() && i < k.schedule[0].commands.size())
      out.initial_command = narrow<Scalar>(k.schedule[0].commands[i]);
    if (i < k.initial.size()) out.initial_position = narrow<Scalar>(k.initial[i]);
  }
  return setup;
}

template <typename Scalar>
Status make_wind(const Case& c, WindMix<Scalar>& mix) {
  mix = WindMix<Scalar>{};
  const auto s = [](double x) { return narrow<Scalar>(x); };
  const auto v = [&](const std::array<double, 3>& a) {
    return Vector3<Scalar>(s(a[0]), s(a[1]), s(a[2]));
  };
  for (const WindSourceSpec& w : c.wind.sources) {
    Status st = Status::ok;
    switch (w.type) {
      case WindType::still:
        break;
      case WindType::steady:
        mix.add_steady(v(w.velocity));
        break;
      case WindType::half_sine_gust:
        st = mix.add_half_sine_gust(HalfSineGust<Scalar>::make(
            s(w.amplitude), s(w.duration), s(w.start), v(w.direction), v(w.steady)));
        break;
      case WindType::one_minus_cosine_gust:
        st = mix.add_one_minus_cosine_gust(OneMinusCosineGust<Scalar>::make(
            s(w.amplitude), s(w.rise_time), s(w.start), v(w.direction),
            w.pulse ? GustShape::pulse : GustShape::ramp));
        break;
      case WindType::profile: {
        WindProfile<Scalar> p;
        p.set_origin_altitude_m(s(c.origin_altitude));
        for (const auto& pt : w.points) {
          st = p.add_point(s(pt[0]), Vector3<Scalar>(s(pt[1]), s(pt[2]), s(pt[3])));
          if (st != Status::ok) return st;
        }
        st = mix.set_profile(p);
        break;
      }
      case WindType::dryden: {
        DrydenConfig<Scalar> d;
        d.seed = w.seed;
        d.w20_m_s = s(w.w20);
        d.origin_altitude_m = s(c.origin_altitude);
        d.mean_wind_heading_rad = s(w.heading);
        d.airspeed_floor_m_s = s(w.airspeed_floor);
        st = mix.set_dryden(DrydenTurbulence<Scalar>(d));
        break;
      }
    }
    if (st != Status::ok) return st;
  }
  return mix.validate();
}

// The same sum without the per-step hook, for the variable-step mode (which
// repeats steps and so needs a wind that is a pure function of time and
// place): a case with Dryden turbulence is refused there.
template <typename Scalar>
struct StaticWind {
  WindMix<Scalar> mix;
  Vector3<Scalar> operator()(Scalar t, const Vector3<Scalar>& x, std::uint32_t& flags) const {
    return mix(t, x, flags);
  }
  Status validate() const { return mix.validate(); }
};

inline bool case_has_turbulence(const Case& c) {
  for (const WindSourceSpec& w : c.wind.sources)
    if (w.type == WindType::dryden) return true;
  return false;
}

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CASE_FILE_HPP
