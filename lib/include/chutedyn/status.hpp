// Status codes and per-step flags.
//
// The core never throws: every operation that can fail returns a Status that
// names the problem, and status_name() turns it into text that names the
// field (the same dotted names as the case-file keys).
#ifndef CHUTEDYN_STATUS_HPP
#define CHUTEDYN_STATUS_HPP

#include <cstdint>

namespace chutedyn {

enum class Status : std::uint8_t {
  ok = 0,

  // Parameters::validate()
  canopy_nominal_diameter_invalid,
  canopy_inflated_diameter_invalid,
  canopy_apex_to_centroid_invalid,
  canopy_axis_ratio_invalid,
  canopy_mass_invalid,
  canopy_inertia_equatorial_invalid,
  canopy_inertia_axial_invalid,
  apparent_mass_override_invalid,
  payload_mass_invalid,
  payload_distance_invalid,
  payload_drag_coefficient_invalid,
  payload_reference_area_invalid,
  payload_inertia_equatorial_invalid,
  payload_inertia_axial_invalid,
  air_density_invalid,
  gravity_invalid,
  total_mass_not_positive,
  pitch_coupling_singular,
  axial_inertia_not_positive,

  // AeroTableData::validate()
  table_too_short,
  table_too_long,
  table_value_not_finite,
  table_start_not_zero,
  table_not_monotonic,
  table_end_below_90_deg,
  table_end_above_180_deg,

  // Wind sources with a validate()
  wind_parameter_invalid,
  wind_profile_too_short,
  wind_profile_too_long,
  wind_profile_value_not_finite,
  wind_profile_not_monotonic,
  turbulence_parameter_invalid,
  wind_sum_full,
  sensor_config_invalid,
  sensor_missing_read,

  // Initialisation and stepping
  not_initialised,
  initial_state_not_finite,
  step_size_invalid,
  euler_singularity,
  wind_not_finite,
  state_not_finite,

  // Variable-step (ADSBH) mode
  tolerance_invalid,
  step_size_underflow,
  time_not_on_grid,

  // Snapshots (snapshot.hpp)
  snapshot_buffer_too_small,
  snapshot_not_a_snapshot,
  snapshot_version_unsupported,
  snapshot_platform_mismatch,
  snapshot_config_mismatch,
  snapshot_corrupt,
  snapshot_value_invalid,

  // Inputs at run time
  wind_mode_invalid,

  // Atmosphere (atmosphere.hpp)
  atmosphere_invalid,
  altitude_outside_atmosphere,

  // Stability analysis (stability.hpp)
  trim_not_converged,
  eigenvalues_not_converged,

  // Plane symmetry (parameters.hpp)
  plane_symmetry_invalid,

  // Equations of motion (parameters.hpp)
  equations_of_motion_invalid,

  // Two-angle aerodynamic grid (aero_grid.hpp)
  aero_grid_shape_invalid,
  aero_grid_value_not_finite,
  aero_grid_alpha_invalid,
  aero_grid_azimuth_invalid,
  aero_grid_pole_not_unique,
  aero_grid_not_plane_symmetric,
};

// One past the last Status value (for tables and the C API's checks).
inline constexpr unsigned kStatusCount =
    static_cast<unsigned>(Status::aero_grid_not_plane_symmetric) + 1u;

// Human-readable name of a status; never null.
constexpr const char* status_name(Status s) {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::canopy_nominal_diameter_invalid:
      return "canopy.nominal_diameter must be finite and > 0";
    case Status::canopy_inflated_diameter_invalid:
      return "canopy.inflated_diameter must be finite and > 0";
    case Status::canopy_apex_to_centroid_invalid:
      return "canopy.apex_to_centroid must be finite and >= 0";
    case Status::canopy_axis_ratio_invalid:
      return "canopy.ellipsoid_axis_ratio must be in (0, 1]";
    case Status::canopy_mass_invalid:
      return "canopy.mass must be finite and >= 0";
    case Status::canopy_inertia_equatorial_invalid:
      return "canopy.inertia_equatorial must be finite and >= 0";
    case Status::canopy_inertia_axial_invalid:
      return "canopy.inertia_axial must be finite and >= 0";
    case Status::apparent_mass_override_invalid:
      return "canopy.apparent_mass_coefficients must be finite and >= 0";
    case Status::payload_mass_invalid:
      return "payload.mass must be finite and >= 0";
    case Status::payload_distance_invalid:
      return "payload.distance must be finite and >= 0";
    case Status::payload_drag_coefficient_invalid:
      return "payload.drag_coefficient must be finite and >= 0";
    case Status::payload_reference_area_invalid:
      return "payload.reference_area must be finite and >= 0";
    case Status::payload_inertia_equatorial_invalid:
      return "payload.inertia_equatorial must be finite and >= 0";
    case Status::payload_inertia_axial_invalid:
      return "payload.inertia_axial must be finite and >= 0";
    case Status::air_density_invalid:
      return "environment.rho must be finite and >= 0";
    case Status::gravity_invalid:
      return "environment.g must be finite and >= 0";
    case Status::total_mass_not_positive:
      return "canopy.mass + payload.mass must be > 0";
    case Status::pitch_coupling_singular:
      return "mass matrix singular: M1*I2 <= A3^2 (or M2*I1 with plane symmetry; "
             "payload.mass * payload.distance too large for the inertias)";
    case Status::axial_inertia_not_positive:
      return "mass matrix singular: I3 <= 0 (canopy.inertia_axial + payload.inertia_axial + "
             "included air)";
    case Status::table_too_short:
      return "canopy.aero_table needs at least 2 points";
    case Status::table_too_long:
      return "canopy.aero_table has more points than CHUTEDYN_TABLE_CAPACITY";
    case Status::table_value_not_finite:
      return "canopy.aero_table holds a non-finite value";
    case Status::table_start_not_zero:
      return "canopy.aero_table must start at alpha = 0 deg";
    case Status::table_not_monotonic:
      return "canopy.aero_table angles must be strictly increasing";
    case Status::table_end_below_90_deg:
      return "canopy.aero_table must reach alpha = 90 deg (beyond it the table is mirrored)";
    case Status::table_end_above_180_deg:
      return "canopy.aero_table must end at or below alpha = 180 deg";
    case Status::wind_parameter_invalid:
      return "wind: a parameter is invalid (non-finite, non-positive duration or zero "
             "direction)";
    case Status::wind_profile_too_short:
      return "wind profile needs at least 2 points";
    case Status::wind_profile_too_long:
      return "wind profile has more points than CHUTEDYN_WIND_PROFILE_CAPACITY";
    case Status::wind_profile_value_not_finite:
      return "wind profile holds a non-finite value";
    case Status::wind_profile_not_monotonic:
      return "wind profile altitudes must be strictly increasing";
    case Status::turbulence_parameter_invalid:
      return "dryden: w20 must be finite and >= 0, airspeed_floor and the altitude limits "
             "finite and > 0";
    case Status::wind_sum_full:
      return "wind sum: no free slot of that kind (see WindMix capacities)";
    case Status::sensor_config_invalid:
      return "wind sensor: limits must be finite and > 0 (max_speed, max_rate, stale_timeout), "
             "hold_time >= 0";
    case Status::sensor_missing_read:
      return "wind sensor: the read function pointer is null";
    case Status::not_initialised:
      return "simulator not initialised (init() failed or not called)";
    case Status::initial_state_not_finite:
      return "initial state holds a non-finite value";
    case Status::step_size_invalid:
      return "integration.step must be finite and > 0";
    case Status::euler_singularity:
      return "Euler-angle singularity: |cos(theta)| fell below the limit (theta near +-90 deg); "
             "state before the step kept";
    case Status::wind_not_finite:
      return "wind source returned a non-finite air velocity; state before the step kept";
    case Status::state_not_finite:
      return "the step produced a non-finite state; state before the step kept";
    case Status::tolerance_invalid:
      return "tolerance must be finite and > 0";
    case Status::step_size_underflow:
      return "variable step: error above tolerance at the smallest allowed step; state kept";
    case Status::time_not_on_grid:
      return "variable step: target time is not a multiple of the maximum step";
    case Status::snapshot_buffer_too_small:
      return "snapshot: the buffer is smaller than snapshot_size()";
    case Status::snapshot_not_a_snapshot:
      return "snapshot: the buffer does not start with a snapshot header (magic)";
    case Status::snapshot_version_unsupported:
      return "snapshot: written by another snapshot format version";
    case Status::snapshot_platform_mismatch:
      return "snapshot: written with another scalar type or byte order";
    case Status::snapshot_config_mismatch:
      return "snapshot: written by a simulator with other parameters, table, step, start time "
             "or wind type; nothing restored";
    case Status::snapshot_corrupt:
      return "snapshot: size or CRC-32 does not match (damaged or truncated); nothing restored";
    case Status::snapshot_value_invalid:
      return "snapshot: holds a non-finite or out-of-range value; nothing restored";
    case Status::wind_mode_invalid:
      return "wind input mode must be hold or ramp";
    case Status::atmosphere_invalid:
      return "environment.atmosphere must be constant_density or us1976, with a finite "
             "origin altitude";
    case Status::altitude_outside_atmosphere:
      return "altitude outside the standard atmosphere's range (-5 km to 20 km above mean sea "
             "level); state before the step kept";
    case Status::trim_not_converged:
      return "stability: no steady descent found from this guess (Newton's iteration did not "
             "converge, or left the Euler range)";
    case Status::eigenvalues_not_converged:
      return "stability: the Jacobian is not finite or its eigenvalues did not converge";
    case Status::plane_symmetry_invalid:
      return "canopy.plane_symmetry: inertia_y, k2 and k2p must be finite and >= 0";
    case Status::equations_of_motion_invalid:
      return "equations_of_motion: neither paper nor kirchhoff (or table_includes_munk_moment "
             "without kirchhoff)";
    case Status::aero_grid_shape_invalid:
      return "canopy.aero_grid: an array missing, or fewer than 2 or more than 1024 angles on an "
             "axis";
    case Status::aero_grid_value_not_finite:
      return "canopy.aero_grid holds a non-finite angle or coefficient";
    case Status::aero_grid_alpha_invalid:
      return "canopy.aero_grid alpha must start at 0 deg, increase strictly and end in [90, 180] "
             "deg";
    case Status::aero_grid_azimuth_invalid:
      return "canopy.aero_grid azimuth must start at 0 deg, increase strictly and end at 180 deg";
    case Status::aero_grid_pole_not_unique:
      return "canopy.aero_grid: at alpha = 0 (and 180) deg the coefficients must not depend on "
             "the azimuth";
    case Status::aero_grid_not_plane_symmetric:
      return "canopy.aero_grid: cy, cl and cn must be zero at azimuth 0 and 180 deg (symmetry "
             "about the x-z plane)";
  }
  return "unknown status";
}

// Bits reported by one right-hand-side evaluation and OR-ed over a step.
// The error bits make a step fail (the state before it is kept); the others
// are information about a step that succeeded.
namespace step_flag {
inline constexpr std::uint32_t euler_singularity = 1u << 0;  // |cos theta| below limit
inline constexpr std::uint32_t wind_not_finite = 1u << 1;    // wind source gave NaN/inf
inline constexpr std::uint32_t state_not_finite = 1u << 2;   // derivative or state NaN/inf
inline constexpr std::uint32_t altitude_outside_atmosphere = 1u << 3;  // us1976 beyond its range
inline constexpr std::uint32_t table_range_left = 1u << 8;     // canopy alpha beyond last angle
inline constexpr std::uint32_t startup = 1u << 9;              // RK4 start-up step
inline constexpr std::uint32_t history_restarted = 1u << 10;   // history cleared before step
inline constexpr std::uint32_t wind_discontinuity = 1u << 11;  // wind source asked a restart
// Bits 16..31 are reserved for wind sources (sensor health, issue 3).
inline constexpr std::uint32_t wind_source_first = 1u << 16;

inline constexpr std::uint32_t error_mask =
    euler_singularity | wind_not_finite | state_not_finite | altitude_outside_atmosphere;
}  // namespace step_flag

// Maps the error bits of a failed step to the status that names the cause.
// The wind comes first: a bad wind is the cause of whatever follows from it.
constexpr Status status_from_flags(std::uint32_t flags) {
  if ((flags & step_flag::wind_not_finite) != 0u) return Status::wind_not_finite;
  if ((flags & step_flag::altitude_outside_atmosphere) != 0u)
    return Status::altitude_outside_atmosphere;
  if ((flags & step_flag::euler_singularity) != 0u) return Status::euler_singularity;
  if ((flags & step_flag::state_not_finite) != 0u) return Status::state_not_finite;
  return Status::ok;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_STATUS_HPP
