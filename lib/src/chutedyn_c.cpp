// The compiled part of the C API (lib/include/chutedyn/c_api.h): the
// fixed-step Simulator with an InputWind, placed in the caller's storage.
// Built with -fno-exceptions -fno-rtti; allocates nothing.
#include "chutedyn/c_api.h"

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
// Every option of the parameters and either kind of aerodynamic data.
using Sim = chutedyn::Simulator<Scalar, Wind, chutedyn::AttitudeForm::euler, chutedyn::Abm4,
                                chutedyn::SelectableModel>;

constexpr std::uint32_t kMagic = 0x43445349u;  // "ISDC": storage holds a live simulator

// The simulator keeps a view of its table (aero/table_lookup.hpp): the
// handle holds the table it views, and its own address, so that a copy of
// the storage (which would view the original's table) is no simulator.
struct Handle {
  std::uint32_t magic;
  const Handle* self;
  Sim sim;
  chutedyn::AeroTableData<Scalar> table;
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

// The telemetry struct and the parameters come from the same lists as the
// C++ ones (sim/telemetry_list.h, model/parameter_list.h), the statuses
// too (core/status_list.h): what is left to check is the scalar.
static_assert(sizeof(chutedyn_telemetry) == sizeof(chutedyn::Telemetry<Scalar>) &&
                  offsetof(chutedyn_telemetry, status) ==
                      offsetof(chutedyn::Telemetry<Scalar>, status),
              "chutedyn_telemetry must have Telemetry's layout");

chutedyn_status to_c(Status s) {
  return static_cast<chutedyn_status>(static_cast<int>(s));
}

// chutedyn_params to and from Parameters, field by field from the list. An
// enumeration comes as an int32 from C: only its values are taken (no
// cast of an arbitrary number to the enumeration), anything else is the
// field's status.
bool from_c(Scalar& out, const Scalar& in) {
  out = in;
  return true;
}
bool from_c(bool& out, const std::int32_t& in) {
  out = in != 0;
  return true;
}
template <typename E>
std::enable_if_t<std::is_enum_v<E>, bool> from_c(E& out, const std::int32_t& in) {
  if (in < 0 || static_cast<std::size_t>(in) >= chutedyn::EnumInfo<E>::count) return false;
  out = static_cast<E>(in);
  return true;
}
void to_c(const Scalar& in, Scalar& out) {
  out = in;
}
void to_c(const bool& in, std::int32_t& out) {
  out = in ? 1 : 0;
}
template <typename E>
std::enable_if_t<std::is_enum_v<E>> to_c(const E& in, std::int32_t& out) {
  out = static_cast<std::int32_t>(in);
}

chutedyn_status params_from_c(const chutedyn_params& c, chutedyn::Parameters<Scalar>& p) {
#define CHUTEDYN_DETAIL_FROM_C(path, c_type, c_name, key, check, status, presence) \
  if (!from_c(p.path, c.c_name)) return to_c(Status::status);
  CHUTEDYN_PARAMETER_LIST(CHUTEDYN_DETAIL_FROM_C)
#undef CHUTEDYN_DETAIL_FROM_C
  return CHUTEDYN_STATUS_OK;
}

void params_to_c(const chutedyn::Parameters<Scalar>& p, chutedyn_params& c) {
#define CHUTEDYN_DETAIL_TO_C(path, c_type, c_name, key, check, status, presence) \
  to_c(p.path, c.c_name);
  CHUTEDYN_PARAMETER_LIST(CHUTEDYN_DETAIL_TO_C)
#undef CHUTEDYN_DETAIL_TO_C
}

// The live simulator in the storage, or null if there is none.
Handle* live(chutedyn_sim* sim) {
  if (sim == nullptr) return nullptr;
  auto* h = reinterpret_cast<Handle*>(sim->storage.bytes);
  return h->magic == kMagic && h->self == h ? h : nullptr;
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
#define CHUTEDYN_DETAIL_C_ONLY_NAME(c_name, value, text) \
  case CHUTEDYN_STATUS_##c_name:                         \
    return text;
    CHUTEDYN_C_ONLY_STATUS_LIST(CHUTEDYN_DETAIL_C_ONLY_NAME)
#undef CHUTEDYN_DETAIL_C_ONLY_NAME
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
  params_to_c(chutedyn::Parameters<Scalar>{}, *params);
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
  const chutedyn_status mapped = params_from_c(*params, p);
  if (mapped != CHUTEDYN_STATUS_OK) return mapped;

  auto* h = ::new (static_cast<void*>(sim->storage.bytes)) Handle;  // constructed in place
  h->magic = 0u;
  h->self = h;
  chutedyn::AeroGrid<Scalar> view;
  if (table != nullptr) {
    if (table->count > 0u && (table->alpha_rad == nullptr || table->cl == nullptr ||
                              table->cd == nullptr || table->cm_apex == nullptr))
      return CHUTEDYN_STATUS_TABLE_POINTER_NULL;
    // Refused before the arrays are read: a count beyond the capacity says
    // nothing of how long the caller's arrays are.
    if (table->count > chutedyn::kTableCapacity) return CHUTEDYN_STATUS_TABLE_TOO_LONG;
    for (size_t i = 0; i < table->count; ++i) {
      const Status added =
          h->table.add_point(table->alpha_rad[i], table->cl[i], table->cd[i], table->cm_apex[i]);
      if (added != Status::ok) return to_c(added);
    }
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

  const Status s = table != nullptr
                       ? h->sim.init(p, h->table, x, config->step_s, wind, config->start_time_s)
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
