// The compiled part of the C API (lib/include/chutedyn/chutedyn.h): the
// fixed-step Simulator with an InputWind, placed in the caller's storage.
// Built with -fno-exceptions -fno-rtti; allocates nothing.
#include "chutedyn/chutedyn.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "chutedyn/chutedyn.hpp"

#ifndef CHUTEDYN_DEFAULT_SCALAR
#error "CHUTEDYN_DEFAULT_SCALAR (float or double) comes from the chutedyn target"
#endif

namespace {

using Scalar = CHUTEDYN_DEFAULT_SCALAR;
using chutedyn::Status;
using Wind = chutedyn::InputWind<Scalar>;
using Sim = chutedyn::Simulator<Scalar, Wind>;

constexpr std::uint32_t kMagic = 0x43445349u;  // "ISDC": storage holds a live simulator

struct Handle {
  std::uint32_t magic;
  Sim sim;
};

// What the header may assume, checked for the scalar this library is built
// for (a header of the other scalar is refused at run time by the ABI tag).
static_assert(sizeof(chutedyn_real) == sizeof(Scalar),
              "build the C API with CHUTEDYN_C_REAL_DOUBLE matching CHUTEDYN_SCALAR");
static_assert(sizeof(Handle) <= CHUTEDYN_SIM_STORAGE_BYTES, "CHUTEDYN_SIM_STORAGE_BYTES too small");
static_assert(alignof(Handle) <= CHUTEDYN_SIM_ALIGN, "CHUTEDYN_SIM_ALIGN too small");
static_assert(CHUTEDYN_TABLE_MAX_POINTS == chutedyn::kTableCapacity,
              "CHUTEDYN_TABLE_MAX_POINTS differs from CHUTEDYN_TABLE_CAPACITY");
static_assert(CHUTEDYN_STATE_SIZE == chutedyn::kStateSize, "state size");

// The telemetry struct has the C++ layout, field by field (when the header's
// scalar is the library's, which is the case in this translation unit).
#define CHUTEDYN_SAME_FIELD(field)                                                         \
  static_assert(                                                                           \
      offsetof(chutedyn_telemetry, field) == offsetof(chutedyn::Telemetry<Scalar>, field), \
      "chutedyn_telemetry." #field " is not where Telemetry has it")
CHUTEDYN_SAME_FIELD(step_count);
CHUTEDYN_SAME_FIELD(time_s);
CHUTEDYN_SAME_FIELD(state);
CHUTEDYN_SAME_FIELD(attitude_rad);
CHUTEDYN_SAME_FIELD(alpha_c_rad);
CHUTEDYN_SAME_FIELD(alpha_p_rad);
CHUTEDYN_SAME_FIELD(airspeed_c_m_s);
CHUTEDYN_SAME_FIELD(airspeed_p_m_s);
CHUTEDYN_SAME_FIELD(force_body_n);
CHUTEDYN_SAME_FIELD(moment_body_n_m);
CHUTEDYN_SAME_FIELD(max_error_estimate);
CHUTEDYN_SAME_FIELD(flags);
CHUTEDYN_SAME_FIELD(status);
#undef CHUTEDYN_SAME_FIELD
static_assert(sizeof(chutedyn_telemetry) == sizeof(chutedyn::Telemetry<Scalar>), "telemetry size");

// The shared status values are the C++ ones.
#define CHUTEDYN_SAME_STATUS(c_name, cpp_name) \
  static_assert(static_cast<int>(c_name) == static_cast<int>(Status::cpp_name), #cpp_name)
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_OK, ok);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_CANOPY_NOMINAL_DIAMETER_INVALID,
                     canopy_nominal_diameter_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_CANOPY_INFLATED_DIAMETER_INVALID,
                     canopy_inflated_diameter_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_CANOPY_APEX_TO_CENTROID_INVALID,
                     canopy_apex_to_centroid_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_CANOPY_AXIS_RATIO_INVALID, canopy_axis_ratio_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_CANOPY_MASS_INVALID, canopy_mass_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_CANOPY_INERTIA_EQUATORIAL_INVALID,
                     canopy_inertia_equatorial_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_CANOPY_INERTIA_AXIAL_INVALID, canopy_inertia_axial_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_APPARENT_MASS_OVERRIDE_INVALID,
                     apparent_mass_override_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PAYLOAD_MASS_INVALID, payload_mass_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PAYLOAD_DISTANCE_INVALID, payload_distance_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PAYLOAD_DRAG_COEFFICIENT_INVALID,
                     payload_drag_coefficient_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PAYLOAD_REFERENCE_AREA_INVALID,
                     payload_reference_area_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PAYLOAD_INERTIA_EQUATORIAL_INVALID,
                     payload_inertia_equatorial_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PAYLOAD_INERTIA_AXIAL_INVALID, payload_inertia_axial_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AIR_DENSITY_INVALID, air_density_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_GRAVITY_INVALID, gravity_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TOTAL_MASS_NOT_POSITIVE, total_mass_not_positive);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PITCH_COUPLING_SINGULAR, pitch_coupling_singular);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AXIAL_INERTIA_NOT_POSITIVE, axial_inertia_not_positive);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TABLE_TOO_SHORT, table_too_short);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TABLE_TOO_LONG, table_too_long);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TABLE_VALUE_NOT_FINITE, table_value_not_finite);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TABLE_START_NOT_ZERO, table_start_not_zero);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TABLE_NOT_MONOTONIC, table_not_monotonic);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TABLE_END_BELOW_90_DEG, table_end_below_90_deg);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TABLE_END_ABOVE_180_DEG, table_end_above_180_deg);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_PARAMETER_INVALID, wind_parameter_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_PROFILE_TOO_SHORT, wind_profile_too_short);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_PROFILE_TOO_LONG, wind_profile_too_long);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_PROFILE_VALUE_NOT_FINITE, wind_profile_value_not_finite);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_PROFILE_NOT_MONOTONIC, wind_profile_not_monotonic);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TURBULENCE_PARAMETER_INVALID, turbulence_parameter_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_SUM_FULL, wind_sum_full);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SENSOR_CONFIG_INVALID, sensor_config_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SENSOR_MISSING_READ, sensor_missing_read);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_NOT_INITIALISED, not_initialised);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_INITIAL_STATE_NOT_FINITE, initial_state_not_finite);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_STEP_SIZE_INVALID, step_size_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_EULER_SINGULARITY, euler_singularity);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_NOT_FINITE, wind_not_finite);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_STATE_NOT_FINITE, state_not_finite);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TOLERANCE_INVALID, tolerance_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_STEP_SIZE_UNDERFLOW, step_size_underflow);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TIME_NOT_ON_GRID, time_not_on_grid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SNAPSHOT_BUFFER_TOO_SMALL, snapshot_buffer_too_small);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SNAPSHOT_NOT_A_SNAPSHOT, snapshot_not_a_snapshot);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SNAPSHOT_VERSION_UNSUPPORTED, snapshot_version_unsupported);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SNAPSHOT_PLATFORM_MISMATCH, snapshot_platform_mismatch);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SNAPSHOT_CONFIG_MISMATCH, snapshot_config_mismatch);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SNAPSHOT_CORRUPT, snapshot_corrupt);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_SNAPSHOT_VALUE_INVALID, snapshot_value_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_WIND_MODE_INVALID, wind_mode_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_ATMOSPHERE_INVALID, atmosphere_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_ALTITUDE_OUTSIDE_ATMOSPHERE, altitude_outside_atmosphere);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_TRIM_NOT_CONVERGED, trim_not_converged);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_EIGENVALUES_NOT_CONVERGED, eigenvalues_not_converged);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_PLANE_SYMMETRY_INVALID, plane_symmetry_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_EQUATIONS_OF_MOTION_INVALID, equations_of_motion_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AERO_GRID_SHAPE_INVALID, aero_grid_shape_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AERO_GRID_VALUE_NOT_FINITE, aero_grid_value_not_finite);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AERO_GRID_ALPHA_INVALID, aero_grid_alpha_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AERO_GRID_AZIMUTH_INVALID, aero_grid_azimuth_invalid);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AERO_GRID_POLE_NOT_UNIQUE, aero_grid_pole_not_unique);
CHUTEDYN_SAME_STATUS(CHUTEDYN_STATUS_AERO_GRID_NOT_PLANE_SYMMETRIC, aero_grid_not_plane_symmetric);
#undef CHUTEDYN_SAME_STATUS
static_assert(chutedyn::kStatusCount == 65u, "a Status was added: add it to chutedyn.h");

chutedyn_status to_c(Status s) {
  return static_cast<chutedyn_status>(static_cast<int>(s));
}

// The live simulator in the storage, or null if there is none.
Handle* live(chutedyn_sim* sim) {
  if (sim == nullptr) return nullptr;
  auto* h = reinterpret_cast<Handle*>(sim->storage.bytes);
  return h->magic == kMagic ? h : nullptr;
}
const Handle* live(const chutedyn_sim* sim) {
  return live(const_cast<chutedyn_sim*>(sim));
}

}  // namespace

extern "C" {

const char* chutedyn_status_name(chutedyn_status status) {
  const int v = static_cast<int>(status);
  if (v >= 0 && static_cast<unsigned>(v) < chutedyn::kStatusCount)
    return chutedyn::status_name(static_cast<Status>(v));
  switch (status) {
    case CHUTEDYN_STATUS_NULL_ARGUMENT:
      return "C API: a required pointer argument is NULL";
    case CHUTEDYN_STATUS_SCALAR_MISMATCH:
      return "C API: chutedyn_real of the header is not the library's scalar (set "
             "CHUTEDYN_C_REAL_DOUBLE to match CHUTEDYN_SCALAR)";
    case CHUTEDYN_STATUS_API_VERSION_MISMATCH:
      return "C API: the header's CHUTEDYN_C_API_VERSION is not the library's";
    case CHUTEDYN_STATUS_STORAGE_TOO_SMALL:
      return "C API: the storage is smaller than the library's simulator";
    case CHUTEDYN_STATUS_STORAGE_MISALIGNED:
      return "C API: the storage is not aligned to CHUTEDYN_SIM_ALIGN";
    case CHUTEDYN_STATUS_TABLE_POINTER_NULL:
      return "C API: a table array (alpha_rad, cl, cd, cm_apex) is NULL";
    default:
      return "unknown status";
  }
}

uint32_t chutedyn_library_scalar_bytes(void) {
  return static_cast<uint32_t>(sizeof(Scalar));
}

chutedyn_status chutedyn_params_defaults(chutedyn_params* params) {
  if (params == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  std::memset(params, 0, sizeof(*params));
  params->ellipsoid_axis_ratio = Scalar(0.5);
  params->air_density_kg_m3 = Scalar(1.225);
  params->gravity_m_s2 = Scalar(9.80665);
  return CHUTEDYN_STATUS_OK;
}

}  // extern "C"

namespace {

// The C grid is read in place as the core's grid points: the same six
// scalars in the same order (checked here), and the library only reads them.
static_assert(std::is_standard_layout<chutedyn_grid_point>::value &&
                  std::is_standard_layout<chutedyn::AeroGridPoint<Scalar>>::value,
              "grid points are plain structs");
static_assert(sizeof(chutedyn_grid_point) == sizeof(chutedyn::AeroGridPoint<Scalar>) &&
                  offsetof(chutedyn_grid_point, cn_apex) ==
                      offsetof(chutedyn::AeroGridPoint<Scalar>, cn_apex) &&
                  offsetof(chutedyn_grid_point, cl_apex) ==
                      offsetof(chutedyn::AeroGridPoint<Scalar>, cl_apex),
              "chutedyn_grid_point must have AeroGridPoint's layout");

// chutedyn_init and chutedyn_init_grid: exactly one of table and grid.
chutedyn_status init_either(uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes,
                            const chutedyn_params* params, const chutedyn_table* table,
                            const chutedyn_aero_grid* grid,
                            const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                            const chutedyn_config* config) {
  // The tag first: with the wrong header not even the storage is touched,
  // the structs cannot be read the right way.
  if ((abi_tag >> 8) != CHUTEDYN_C_API_VERSION) return CHUTEDYN_STATUS_API_VERSION_MISMATCH;
  if ((abi_tag & 0xFFu) != sizeof(Scalar)) return CHUTEDYN_STATUS_SCALAR_MISMATCH;
  if (sim == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  if (storage_bytes < sizeof(Handle)) return CHUTEDYN_STATUS_STORAGE_TOO_SMALL;
  if (reinterpret_cast<std::uintptr_t>(sim) % alignof(Handle) != 0u)
    return CHUTEDYN_STATUS_STORAGE_MISALIGNED;
  // From here on a failure leaves the storage marked as not initialised.
  auto* mark = reinterpret_cast<std::uint32_t*>(sim->storage.bytes);
  if (live(sim) != nullptr) live(sim)->sim.~Sim();
  *mark = 0u;
  if (params == nullptr || (table == nullptr && grid == nullptr) || initial_state == nullptr ||
      config == nullptr)
    return CHUTEDYN_STATUS_NULL_ARGUMENT;

  chutedyn::Parameters<Scalar> p;
  p.canopy.nominal_diameter_m = params->nominal_diameter_m;
  p.canopy.inflated_diameter_m = params->inflated_diameter_m;
  p.canopy.apex_to_centroid_m = params->apex_to_centroid_m;
  p.canopy.ellipsoid_axis_ratio = params->ellipsoid_axis_ratio;
  p.canopy.mass_kg = params->canopy_mass_kg;
  p.canopy.inertia_equatorial_kg_m2 = params->canopy_inertia_equatorial_kg_m2;
  p.canopy.inertia_axial_kg_m2 = params->canopy_inertia_axial_kg_m2;
  p.canopy.override_apparent_mass = params->override_apparent_mass != 0;
  p.canopy.apparent_mass = {params->k1, params->k3, params->k1p, params->k3p};
  p.payload.mass_kg = params->payload_mass_kg;
  p.payload.distance_m = params->payload_distance_m;
  p.payload.drag_coefficient = params->payload_drag_coefficient;
  p.payload.reference_area_m2 = params->payload_reference_area_m2;
  p.payload.inertia_equatorial_kg_m2 = params->payload_inertia_equatorial_kg_m2;
  p.payload.inertia_axial_kg_m2 = params->payload_inertia_axial_kg_m2;
  p.environment.air_density_kg_m3 = params->air_density_kg_m3;
  p.environment.gravity_m_s2 = params->gravity_m_s2;
  // An int from C: only the two named values are models (no cast of an
  // arbitrary number to the enum).
  if (params->atmosphere != CHUTEDYN_ATMOSPHERE_CONSTANT_DENSITY &&
      params->atmosphere != CHUTEDYN_ATMOSPHERE_US1976)
    return CHUTEDYN_STATUS_ATMOSPHERE_INVALID;
  p.environment.atmosphere = params->atmosphere == CHUTEDYN_ATMOSPHERE_US1976
                                 ? chutedyn::AtmosphereModel::us1976
                                 : chutedyn::AtmosphereModel::constant_density;
  p.environment.origin_altitude_msl_m = params->origin_altitude_msl_m;
  if (params->equations_of_motion != CHUTEDYN_EQUATIONS_PAPER &&
      params->equations_of_motion != CHUTEDYN_EQUATIONS_KIRCHHOFF)
    return CHUTEDYN_STATUS_EQUATIONS_OF_MOTION_INVALID;
  p.equations_of_motion = params->equations_of_motion == CHUTEDYN_EQUATIONS_KIRCHHOFF
                              ? chutedyn::EquationsOfMotion::kirchhoff
                              : chutedyn::EquationsOfMotion::paper;
  p.table_includes_munk_moment = params->table_includes_munk_moment != 0;
  p.canopy.plane_symmetry = {params->plane_symmetric != 0, params->canopy_inertia_y_kg_m2,
                             params->k2, params->k2p};

  chutedyn::AeroTableData<Scalar> t;
  chutedyn::AeroGrid<Scalar> view;
  if (table != nullptr) {
    if (table->count > 0u && (table->alpha_rad == nullptr || table->cl == nullptr ||
                              table->cd == nullptr || table->cm_apex == nullptr))
      return CHUTEDYN_STATUS_TABLE_POINTER_NULL;
    if (table->count > chutedyn::kTableCapacity) return CHUTEDYN_STATUS_TABLE_TOO_LONG;
    for (size_t i = 0; i < table->count; ++i)
      t.add_point(table->alpha_rad[i], table->cl[i], table->cd[i], table->cm_apex[i]);
  } else {
    view = {grid->alpha_rad, grid->alpha_count, grid->azimuth_rad, grid->azimuth_count,
            reinterpret_cast<const chutedyn::AeroGridPoint<Scalar>*>(grid->points)};
  }

  chutedyn::InitialState<Scalar> x;
  const chutedyn_real* y = initial_state;
  x.u_m_s = y[0];
  x.v_m_s = y[1];
  x.w_m_s = y[2];
  x.p_rad_s = y[3];
  x.q_rad_s = y[4];
  x.r_rad_s = y[5];
  x.theta_rad = y[6];
  x.phi_rad = y[7];
  x.psi_rad = y[8];
  x.x1_m = y[9];
  x.y1_m = y[10];
  x.z1_m = y[11];

  if (config->wind_mode != CHUTEDYN_WIND_HOLD && config->wind_mode != CHUTEDYN_WIND_RAMP)
    return CHUTEDYN_STATUS_WIND_MODE_INVALID;
  Wind wind(config->wind_mode == CHUTEDYN_WIND_HOLD ? chutedyn::WindInputMode::hold
                                                    : chutedyn::WindInputMode::ramp);
  const chutedyn_real* w0 = config->initial_wind_earth_m_s;
  wind.set_sample(chutedyn::Vector3<Scalar>(w0[0], w0[1], w0[2]));

  auto* h = ::new (static_cast<void*>(sim->storage.bytes)) Handle;  // constructed in place
  h->magic = 0u;
  const Status s = table != nullptr
                       ? h->sim.init(p, t, x, config->step_s, wind, config->start_time_s)
                       : h->sim.init(p, view, x, config->step_s, wind, config->start_time_s);
  if (s != Status::ok) {
    h->sim.~Sim();
    *mark = 0u;
    return to_c(s);
  }
  h->magic = kMagic;
  return CHUTEDYN_STATUS_OK;
}

}  // namespace

extern "C" {

chutedyn_status chutedyn_init_checked(uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes,
                                      const chutedyn_params* params, const chutedyn_table* table,
                                      const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                                      const chutedyn_config* config) {
  return init_either(abi_tag, sim, storage_bytes, params, table, nullptr, initial_state, config);
}

chutedyn_status chutedyn_init_grid_checked(uint32_t abi_tag, chutedyn_sim* sim,
                                           size_t storage_bytes, const chutedyn_params* params,
                                           const chutedyn_aero_grid* grid,
                                           const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                                           const chutedyn_config* config) {
  return init_either(abi_tag, sim, storage_bytes, params, nullptr, grid, initial_state, config);
}

chutedyn_status chutedyn_step(chutedyn_sim* sim, const chutedyn_real wind_earth_m_s[3],
                              chutedyn_step_result* result) {
  if (sim == nullptr || wind_earth_m_s == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  h->sim.wind().set_sample(
      chutedyn::Vector3<Scalar>(wind_earth_m_s[0], wind_earth_m_s[1], wind_earth_m_s[2]));
  const chutedyn::StepResult<Scalar> r = h->sim.step();
  if (result != nullptr) {
    result->status = to_c(r.status);
    result->flags = r.flags;
  }
  return to_c(r.status);
}

chutedyn_status chutedyn_reset(chutedyn_sim* sim) {
  if (sim == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  return to_c(h->sim.reset());
}

chutedyn_status chutedyn_get_state(const chutedyn_sim* sim,
                                   chutedyn_real state[CHUTEDYN_STATE_SIZE]) {
  if (sim == nullptr || state == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  const Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  for (int i = 0; i < chutedyn::kStateSize; ++i)
    state[i] = h->sim.state()(i);
  return CHUTEDYN_STATUS_OK;
}

chutedyn_status chutedyn_get_error_estimate(const chutedyn_sim* sim,
                                            chutedyn_real estimate[CHUTEDYN_STATE_SIZE],
                                            chutedyn_real* largest) {
  if (sim == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  const Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  const chutedyn::StateVector<Scalar> e = h->sim.error_estimate();
  if (estimate != nullptr)
    for (int i = 0; i < chutedyn::kStateSize; ++i)
      estimate[i] = e(i);
  if (largest != nullptr) *largest = e.maxCoeff();
  return CHUTEDYN_STATUS_OK;
}

chutedyn_status chutedyn_set_state(chutedyn_sim* sim,
                                   const chutedyn_real state[CHUTEDYN_STATE_SIZE]) {
  if (sim == nullptr || state == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  chutedyn::StateVector<Scalar> y;
  for (int i = 0; i < chutedyn::kStateSize; ++i)
    y(i) = state[i];
  return to_c(h->sim.set_state(y));
}

chutedyn_status chutedyn_get_telemetry(const chutedyn_sim* sim, chutedyn_telemetry* telemetry) {
  if (sim == nullptr || telemetry == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  const Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  const chutedyn::Telemetry<Scalar> frame = h->sim.telemetry();
  std::memcpy(telemetry, &frame, sizeof(frame));  // same layout (checked above)
  return CHUTEDYN_STATUS_OK;
}

chutedyn_status chutedyn_snapshot_size(const chutedyn_sim* sim, size_t* bytes) {
  if (sim == nullptr || bytes == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  const Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  *bytes = h->sim.snapshot_size();
  return CHUTEDYN_STATUS_OK;
}

chutedyn_status chutedyn_snapshot(const chutedyn_sim* sim, void* buffer, size_t capacity,
                                  size_t* written) {
  if (written != nullptr) *written = 0;
  if (sim == nullptr || buffer == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  const Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  return to_c(h->sim.snapshot(buffer, capacity, written));
}

chutedyn_status chutedyn_restore(chutedyn_sim* sim, const void* buffer, size_t size) {
  if (sim == nullptr || buffer == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  return to_c(h->sim.restore(buffer, size));
}

}  // extern "C"
