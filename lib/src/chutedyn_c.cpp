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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "chutedyn/chutedyn.hpp"
#include "chutedyn/sim/command_source.hpp"

#ifndef CHUTEDYN_DEFAULT_SCALAR
#error "CHUTEDYN_DEFAULT_SCALAR (float or double) comes from the chutedyn target"
#endif

namespace {

using Scalar = CHUTEDYN_DEFAULT_SCALAR;
using chutedyn::Status;
using Wind = chutedyn::InputWind<Scalar>;
// Every option of the parameters, either kind of aerodynamic data, and
// room for the C API's control channels.
constexpr int kControls = static_cast<int>(CHUTEDYN_MAX_CONTROL_CHANNELS);
using Sim = chutedyn::Simulator<Scalar, Wind, chutedyn::AttitudeForm::euler, chutedyn::Abm4,
                                chutedyn::Steerable<chutedyn::SelectableModel, kControls>>;
static_assert(sizeof(chutedyn_control_channel) == sizeof(chutedyn::ControlChannel<Scalar>),
              "chutedyn_control_channel must have ControlChannel's fields");

constexpr std::uint32_t kMagic = 0x43445349u;  // "ISDC": storage holds a live simulator

// The storage holds a simulator only when its header says so: the magic,
// the storage's own address (a copy of the storage, which would view the
// original's table, is no simulator) and the seal, a 64-bit hash of every
// byte after the header, renewed by every call that changes the simulator.
// So no byte pattern in the caller's memory (storage never initialised, a
// stack frame reused where a simulator was abandoned without
// chutedyn_fini, a stray write into a live one) is taken for a simulator,
// short of a one-in-2^64 coincidence: such storage is NOT_INITIALISED.
struct Header {
  std::uint32_t magic;
  std::uint32_t reserved;
  const void* self;
  std::uint64_t seal;
};

// The simulator keeps a view of its table (aero/table_lookup.hpp): the
// handle holds the table it views.
struct Handle {
  Header header;
  Sim sim;
  chutedyn::AeroTableData<Scalar> table;
};

static_assert(std::is_trivially_destructible<Handle>::value,
              "storage is reused and abandoned without a destructor call");

// The seal of the bytes after the header: a Fletcher-style pair of sums
// (a += w, b += a) over 8-byte words in four interleaved lanes, so that it
// is position-sensitive and the compiler can run the lanes side by side,
// then a splitmix64 finish of the eight sums. Not cryptographic: it tells a
// simulator from anything else found in memory (a chance overwrite changes
// a lane's sum but with odds of 2^-64), not from a forger.
std::uint64_t seal_of(const unsigned char* storage) {
  const unsigned char* p = storage + sizeof(Header);
  const unsigned char* const end = storage + sizeof(Handle);
  std::uint64_t a[4] = {1, 2, 3, 4}, b[4] = {0, 0, 0, 0};
#if defined(__SSE2__)
  // The same sums, two lanes to a register.
  __m128i a01 = _mm_set_epi64x(2, 1), a23 = _mm_set_epi64x(4, 3);
  __m128i b01 = _mm_setzero_si128(), b23 = _mm_setzero_si128();
  for (; end - p >= 32; p += 32) {
    a01 = _mm_add_epi64(a01, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
    a23 = _mm_add_epi64(a23, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16)));
    b01 = _mm_add_epi64(b01, a01);
    b23 = _mm_add_epi64(b23, a23);
  }
  _mm_storeu_si128(reinterpret_cast<__m128i*>(a), a01);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(a + 2), a23);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(b), b01);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(b + 2), b23);
#else
  const auto word = [](const unsigned char* at) {
    std::uint64_t w = 0;
    std::memcpy(&w, at, sizeof w);
    return w;
  };
  for (; end - p >= 32; p += 32) {
    for (int k = 0; k < 4; ++k) {
      a[k] += word(p + 8 * k);
      b[k] += a[k];
    }
  }
#endif
  for (; p < end; ++p) {
    a[0] += *p;
    b[0] += a[0];
  }
  std::uint64_t x = 0;
  for (int k = 0; k < 4; ++k) {
    x = (x ^ a[k]) * 0xBF58476D1CE4E5B9u;
    x = (x ^ b[k] ^ (x >> 31)) * 0x94D049BB133111EBu;
  }
  return x ^ (x >> 29);
}

void seal(Handle* h) {
  h->header.seal = seal_of(reinterpret_cast<const unsigned char*>(h));
}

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

// The live simulator in the storage, or null if there is none. The header
// is read as bytes (storage in any state holds no object to read it
// through), and the storage is a Handle only once all three checks hold.
Handle* live(chutedyn_sim* sim) {
  if (sim == nullptr) return nullptr;
  unsigned char* bytes = sim->storage.bytes;
  Header header;
  std::memcpy(&header, bytes, sizeof header);
  if (header.magic != kMagic || header.reserved != 0u || header.self != bytes ||
      header.seal != seal_of(bytes))
    return nullptr;
  return std::launder(reinterpret_cast<Handle*>(bytes));
}
const Handle* live(const chutedyn_sim* sim) {
  return live(const_cast<chutedyn_sim*>(sim));
}

// Marks the storage as holding no simulator.
void clear_header(chutedyn_sim* sim) {
  std::memset(sim->storage.bytes, 0, sizeof(Header));
}

}  // namespace

extern "C" {

const char* chutedyn_status_name(chutedyn_status status) {
  // A C caller may pass any value of C's enum type (an int): read its bytes
  // rather than the enum, since in C++ a value outside the enumeration's
  // range (here 0..127) is undefined behaviour to load (UBSan's "enum").
  std::underlying_type_t<chutedyn_status> raw;
  static_assert(sizeof raw == sizeof status, "the enum is its underlying type");
  std::memcpy(&raw, &status, sizeof raw);
  const long long v = static_cast<long long>(raw);
  if (v >= 0 && static_cast<unsigned long long>(v) < chutedyn::kStatusCount)
    return chutedyn::status_name(static_cast<Status>(v));
  switch (v) {
#define CHUTEDYN_DETAIL_C_ONLY_NAME(c_name, value, text) \
  case (value):                                          \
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
                            const chutedyn_config* config, const chutedyn_controls* controls) {
  // The tag first: with the wrong header not even the storage is touched,
  // the structs cannot be read the right way.
  if ((abi_tag >> 8) != CHUTEDYN_C_API_VERSION) return CHUTEDYN_STATUS_API_VERSION_MISMATCH;
  if ((abi_tag & 0xFFu) != sizeof(Scalar)) return CHUTEDYN_STATUS_SCALAR_MISMATCH;
  if (sim == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  if (storage_bytes < sizeof(Handle)) return CHUTEDYN_STATUS_STORAGE_TOO_SMALL;
  if (reinterpret_cast<std::uintptr_t>(sim) % alignof(Handle) != 0u)
    return CHUTEDYN_STATUS_STORAGE_MISALIGNED;
  // From here on a failure leaves the storage marked as not initialised.
  // Whatever it held is not read (a Handle is trivially destructible).
  clear_header(sim);
  if (params == nullptr || (table == nullptr) == (grid == nullptr) || initial_state == nullptr ||
      config == nullptr)
    return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Sim::ControlSetupType setup;
  if (controls != nullptr) {
    if (controls->count > CHUTEDYN_MAX_CONTROL_CHANNELS)
      return to_c(Status::control_channel_count_invalid);
    setup.count = static_cast<int>(controls->count);
    for (std::uint32_t i = 0; i < controls->count; ++i) {
      const chutedyn_control_channel& c = controls->channel[i];
      chutedyn::ControlChannel<Scalar>& k = setup.channel[i];
      k.time_constant_s = c.time_constant_s;
      k.cx = c.cx;
      k.cy = c.cy;
      k.cz = c.cz;
      k.cl_apex = c.cl_apex;
      k.cm_apex = c.cm_apex;
      k.cn_apex = c.cn_apex;
      k.initial_command = c.initial_command;
      k.initial_position = c.initial_position;
    }
  }

  chutedyn::Parameters<Scalar> p;
  const chutedyn_status mapped = params_from_c(*params, p);
  if (mapped != CHUTEDYN_STATUS_OK) return mapped;

  auto* h = ::new (static_cast<void*>(sim->storage.bytes)) Handle;  // constructed in place
  h->header = Header{0u, 0u, sim->storage.bytes, 0u};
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

  const Status s =
      table != nullptr
          ? h->sim.init(p, h->table, x, config->step_s, setup, wind, config->start_time_s)
          : h->sim.init(p, view, x, config->step_s, setup, wind, config->start_time_s);
  if (s != Status::ok) {
    clear_header(sim);
    return to_c(s);
  }
  h->header.magic = kMagic;
  seal(h);
  return CHUTEDYN_STATUS_OK;
}

}  // namespace

extern "C" {

chutedyn_status chutedyn_init_checked(uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes,
                                      const chutedyn_params* params, const chutedyn_table* table,
                                      const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                                      const chutedyn_config* config) {
  return init_either(abi_tag, sim, storage_bytes, params, table, nullptr, initial_state, config,
                     nullptr);
}

chutedyn_status chutedyn_init_grid_checked(uint32_t abi_tag, chutedyn_sim* sim,
                                           size_t storage_bytes, const chutedyn_params* params,
                                           const chutedyn_aero_grid* grid,
                                           const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE],
                                           const chutedyn_config* config) {
  return init_either(abi_tag, sim, storage_bytes, params, nullptr, grid, initial_state, config,
                     nullptr);
}

chutedyn_status chutedyn_init_controlled_checked(
    uint32_t abi_tag, chutedyn_sim* sim, size_t storage_bytes, const chutedyn_params* params,
    const chutedyn_table* table, const chutedyn_aero_grid* grid,
    const chutedyn_real initial_state[CHUTEDYN_STATE_SIZE], const chutedyn_config* config,
    const chutedyn_controls* controls) {
  return init_either(abi_tag, sim, storage_bytes, params, table, grid, initial_state, config,
                     controls);
}

chutedyn_status chutedyn_command(chutedyn_sim* sim, uint32_t channel, chutedyn_real command) {
  if (sim == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  if (channel >= CHUTEDYN_MAX_CONTROL_CHANNELS) return to_c(Status::control_channel_invalid);
  const Status s = h->sim.command(static_cast<int>(channel), command);
  seal(h);
  return to_c(s);
}

chutedyn_status chutedyn_get_controls(const chutedyn_sim* sim,
                                      chutedyn_real positions[CHUTEDYN_MAX_CONTROL_CHANNELS],
                                      chutedyn_real commands[CHUTEDYN_MAX_CONTROL_CHANNELS],
                                      uint32_t* count) {
  if (sim == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  const Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  for (int i = 0; i < kControls; ++i) {
    if (positions != nullptr) positions[i] = h->sim.control_position(i);
    if (commands != nullptr) commands[i] = h->sim.control_command(i);
  }
  if (count != nullptr) *count = static_cast<uint32_t>(h->sim.control_count());
  return CHUTEDYN_STATUS_OK;
}

chutedyn_status chutedyn_step(chutedyn_sim* sim, const chutedyn_real wind_earth_m_s[3],
                              chutedyn_step_result* result) {
  if (sim == nullptr || wind_earth_m_s == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  h->sim.wind().set_sample(
      chutedyn::Vector3<Scalar>(wind_earth_m_s[0], wind_earth_m_s[1], wind_earth_m_s[2]));
  const chutedyn::StepResult<Scalar> r = h->sim.step();
  seal(h);
  if (result != nullptr) {
    result->status = to_c(r.status);
    result->flags = r.flags;
  }
  return to_c(r.status);
}

chutedyn_status chutedyn_step_commanded(chutedyn_sim* sim, const chutedyn_real wind_earth_m_s[3],
                                        const chutedyn_command_source* source,
                                        chutedyn_step_result* result) {
  if (sim == nullptr || wind_earth_m_s == nullptr || source == nullptr ||
      source->begin_step == nullptr || source->end_step == nullptr)
    return CHUTEDYN_STATUS_NULL_ARGUMENT;
  Handle* h = live(sim);
  if (h == nullptr) return CHUTEDYN_STATUS_NOT_INITIALISED;
  h->sim.wind().set_sample(
      chutedyn::Vector3<Scalar>(wind_earth_m_s[0], wind_earth_m_s[1], wind_earth_m_s[2]));
  chutedyn::CommandSourceC<Scalar> commands(*source);
  const chutedyn::StepResult<Scalar> r = h->sim.step(commands);
  seal(h);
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
  const Status s = h->sim.reset();
  seal(h);
  return to_c(s);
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
  const Status s = h->sim.set_state(y);
  seal(h);
  return to_c(s);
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
  const Status s = h->sim.restore(buffer, size);
  seal(h);
  return to_c(s);
}

chutedyn_status chutedyn_fini(chutedyn_sim* sim) {
  if (sim == nullptr) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  const bool was_live = live(sim) != nullptr;
  clear_header(sim);
  return was_live ? CHUTEDYN_STATUS_OK : CHUTEDYN_STATUS_NOT_INITIALISED;
}

}  // extern "C"
