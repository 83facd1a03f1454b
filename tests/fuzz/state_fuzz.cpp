// libFuzzer: any bytes as a snapshot, three ways: as they are; as the
// reference drop's own snapshot with the bytes written over its payload
// and the CRC recomputed (so that the checks behind the CRC, of every
// value, are what is attacked); and through the C API, as a snapshot for
// chutedyn_restore and as the contents of a chutedyn_sim's storage. A
// restore either succeeds (the simulator then steps to finite states or
// fails by status) or fails and changes nothing; storage that init did
// not make answers every call with a status.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "chutedyn/c_api.h"
#include "fuzz_support.hpp"

namespace {
using namespace chutedyn;

template <typename Scalar>
struct Drop {
  AeroTableData<Scalar> table;
  Simulator<Scalar> sim;
  std::vector<unsigned char> snapshot;  // taken after a few steps
  Drop() {
    const host::Case& c = fuzz::reference_case();
    if (host::make_table(c, table) != Status::ok ||
        sim.init(host::make_parameters<Scalar>(c), table, host::make_initial_state<Scalar>(c),
                 host::narrow<Scalar>(c.step)) != Status::ok)
      fuzz::fail("the reference drop does not start");
    for (int i = 0; i < 6; ++i)
      if (!sim.step().ok()) fuzz::fail("the reference drop does not step");
    snapshot.resize(sim.snapshot_size());
    if (sim.snapshot(snapshot.data(), snapshot.size()) != Status::ok)
      fuzz::fail("no snapshot of the reference drop");
  }
};

template <typename Scalar>
void restore_into(Drop<Scalar>& d, const std::vector<unsigned char>& bytes) {
  Simulator<Scalar> sim = d.sim;
  const auto before = sim.state();
  const Scalar t = sim.time_s();
  if (sim.restore(bytes.data(), bytes.size()) != Status::ok) {
    if (!(sim.state() == before) || sim.time_s() != t) fuzz::fail("a failed restore changed it");
    return;
  }
  for (int i = 0; i < 4; ++i) {
    if (!sim.step().ok()) return;
    if (!sim.state().allFinite()) fuzz::fail("a restored simulator stepped to a non-finite state");
  }
}

template <typename Scalar>
void attack(const std::uint8_t* data, std::size_t size) {
  static Drop<Scalar> d;
  restore_into(d, std::vector<unsigned char>(data, data + size));
  // Over the payload, CRC made right: only the value checks stand.
  std::vector<unsigned char> s = d.snapshot;
  const std::size_t header = snapshot_format::kHeaderBytes;
  for (std::size_t i = 0; i < size && header + i < s.size(); ++i)
    s[header + i] = data[i];
  const std::uint32_t crc = snapshot_format::crc32(s.data() + header, s.size() - header);
  std::memcpy(s.data() + 12, &crc, sizeof crc);  // the header's crc32 (little-endian host)
  restore_into(d, s);
}

void attack_c_api(const std::uint8_t* data, std::size_t size) {
  static chutedyn_sim live;
  static const bool started = [] {
    const host::Case& c = fuzz::reference_case();
    static AeroTableData<chutedyn_real> t;
    static std::vector<chutedyn_real> a, l, dr, m;
    if (host::make_table(c, t) != Status::ok) fuzz::fail("no table");
    for (std::size_t i = 0; i < t.count; ++i) {
      a.push_back(t.alpha_rad[i]);
      l.push_back(t.cl[i]);
      dr.push_back(t.cd[i]);
      m.push_back(t.cm_apex[i]);
    }
    // The reference case's parameters, field by field, as a C caller fills them.
    static chutedyn_params p{};
    const auto put = [](auto& out, const auto& value) {
      out = static_cast<std::remove_reference_t<decltype(out)>>(value);
    };
#define CHUTEDYN_FUZZ_TO_C(path, c_type, c_name, key, check, status, presence) \
  put(p.c_name, c.params.path);
    CHUTEDYN_PARAMETER_LIST(CHUTEDYN_FUZZ_TO_C)
#undef CHUTEDYN_FUZZ_TO_C
    static const chutedyn_table table{a.size(), a.data(), l.data(), dr.data(), m.data()};
    static chutedyn_real y[CHUTEDYN_STATE_SIZE]{};
    const auto x = host::make_initial_state<chutedyn_real>(c).to_vector();
    for (int i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
      y[i] = x(i);
    const chutedyn_config config{
        host::narrow<chutedyn_real>(c.step), 0, CHUTEDYN_WIND_RAMP, {0, 0, 0}};
    return chutedyn_init(&live, &p, &table, y, &config) == CHUTEDYN_STATUS_OK;
  }();
  if (!started) fuzz::fail("the C API's simulator does not start");
  const chutedyn_real calm[3] = {0, 0, 0};
  chutedyn_real y[CHUTEDYN_STATE_SIZE];
  if (chutedyn_restore(&live, data, size) == CHUTEDYN_STATUS_OK) {
    if (chutedyn_step(&live, calm, nullptr) == CHUTEDYN_STATUS_OK &&
        chutedyn_get_state(&live, y) == CHUTEDYN_STATUS_OK)
      for (chutedyn_real v : y)
        if (!std::isfinite(v)) fuzz::fail("a restored C simulator stepped to a non-finite state");
    if (chutedyn_reset(&live) != CHUTEDYN_STATUS_OK) fuzz::fail("reset after a restore failed");
  }
  // The bytes as the storage of a simulator that init never made.
  chutedyn_sim junk;
  std::memset(&junk, 0, sizeof junk);
  std::memcpy(&junk, data, size < sizeof junk ? size : sizeof junk);
  (void)chutedyn_step(&junk, calm, nullptr);
  (void)chutedyn_get_state(&junk, y);
  std::size_t bytes = 0;
  (void)chutedyn_snapshot_size(&junk, &bytes);
  (void)chutedyn_fini(&junk);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  attack<float>(data, size);
  attack<double>(data, size);
  attack_c_api(data, size);
  return 0;
}
