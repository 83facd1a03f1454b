// The C API's storage in any state (issue 20, item 6): no byte pattern is
// taken for a live simulator unless chutedyn_init made it one and only the
// API's calls changed it since. Every call on such storage returns
// NOT_INITIALISED (the sanitizer build in CI runs this too: a pattern read
// as a simulator would show as UB there); chutedyn_init then works on it;
// chutedyn_fini ends a simulator and clears its marker.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "c_api_support.hpp"
#include "chutedyn/c_api.h"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

chutedyn_status init(chutedyn_sim* sim) {
  const Inputs& in = reference_inputs();
  return chutedyn_init(sim, &in.params, &in.table, in.y, &in.config);
}

// Every call but init and fini on the storage: each must say
// NOT_INITIALISED and write nothing into it.
void expect_not_live(chutedyn_sim* sim, const std::string& what) {
  SCOPED_TRACE(what);
  std::vector<unsigned char> before(sim->storage.bytes,
                                    sim->storage.bytes + sizeof(sim->storage.bytes));
  expect_every_call_returns(sim, CHUTEDYN_STATUS_NOT_INITIALISED);
  EXPECT_EQ(std::memcmp(before.data(), sim->storage.bytes, before.size()), 0)
      << "a refused call wrote into the storage";
}

// After a pattern: init takes the storage as it is and gives a simulator.
void expect_init_works(chutedyn_sim* sim, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(init(sim), CHUTEDYN_STATUS_OK);
  const chutedyn_real calm[3] = {0, 0, 0};
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(chutedyn_step(sim, calm, nullptr), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_fini(sim), CHUTEDYN_STATUS_OK);
  expect_not_live(sim, what + ", after fini");
  EXPECT_EQ(chutedyn_fini(sim), CHUTEDYN_STATUS_NOT_INITIALISED);
}

// How many bytes of the storage a simulator uses: up to the last that a
// fresh one changes both from a storage of zeros and from one of ones.
std::size_t used_bytes() {
  static chutedyn_sim zeros, ones;
  std::memset(&zeros, 0x00, sizeof zeros);
  std::memset(&ones, 0xFF, sizeof ones);
  EXPECT_EQ(init(&zeros), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(init(&ones), CHUTEDYN_STATUS_OK);
  std::size_t used = 0;
  for (std::size_t i = 0; i < sizeof(zeros.storage.bytes); ++i)
    if (zeros.storage.bytes[i] != 0x00 || ones.storage.bytes[i] != 0xFF) used = i + 1;
  EXPECT_EQ(chutedyn_fini(&zeros), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_fini(&ones), CHUTEDYN_STATUS_OK);
  return used;
}

void fill(chutedyn_sim* sim, const std::vector<unsigned char>& bytes) {
  std::memcpy(sim->storage.bytes, bytes.data(), sizeof(sim->storage.bytes));
}

TEST(CApiStorage, NoBytePatternIsALiveSimulator) {
  static chutedyn_sim sim;
  const std::size_t n = sizeof(sim.storage.bytes);
  // The header's first words as a live simulator writes them (the marker
  // and the storage's own address), read from one.
  ASSERT_EQ(init(&sim), CHUTEDYN_STATUS_OK);
  const std::vector<unsigned char> live(sim.storage.bytes, sim.storage.bytes + n);
  ASSERT_EQ(chutedyn_fini(&sim), CHUTEDYN_STATUS_OK);
  const std::size_t marker_bytes = 4 + 4 + sizeof(void*);  // magic, reserved, self

  std::vector<std::pair<std::string, std::vector<unsigned char>>> patterns;
  patterns.push_back({"zeros", std::vector<unsigned char>(n, 0x00)});
  patterns.push_back({"ones", std::vector<unsigned char>(n, 0xFF)});
  patterns.push_back({"0xA5", std::vector<unsigned char>(n, 0xA5)});
  std::mt19937_64 random(20);
  for (int k = 0; k < 8; ++k) {
    std::vector<unsigned char> bytes(n);
    for (unsigned char& b : bytes)
      b = static_cast<unsigned char>(random());
    patterns.push_back({"random " + std::to_string(k), bytes});
    // The same with the live marker in front (the stack reuse).
    std::memcpy(bytes.data(), live.data(), marker_bytes);
    patterns.push_back({"marker + random " + std::to_string(k), bytes});
  }
  // The marker repeated through the storage.
  {
    std::vector<unsigned char> bytes(n);
    for (std::size_t i = 0; i + 4 <= n; i += 4)
      std::memcpy(bytes.data() + i, live.data(), 4);
    patterns.push_back({"marker repeated", bytes});
  }
  // An abandoned simulator (never finished), part of it overwritten since,
  // as a reused stack frame would be: near its start, in the middle, at the
  // end of what it uses.
  const std::size_t used = used_bytes();
  ASSERT_GT(used, 1000u);
  for (const std::size_t at : {std::size_t(64), used / 2, used - 48}) {
    std::vector<unsigned char> bytes = live;
    for (std::size_t i = at; i < at + 48; ++i)
      bytes[i] = static_cast<unsigned char>(bytes[i] ^ 0xEE);
    patterns.push_back({"abandoned, 48 bytes overwritten at " + std::to_string(at), bytes});
  }
  for (const auto& [what, bytes] : patterns) {
    fill(&sim, bytes);
    expect_not_live(&sim, what);
    EXPECT_EQ(chutedyn_fini(&sim), CHUTEDYN_STATUS_NOT_INITIALISED) << what;
    fill(&sim, bytes);
    expect_init_works(&sim, what);
  }
}

// A live simulator with any one byte of its header, state or table changed
// is not live; changed back, it is the same simulator again.
TEST(CApiStorage, ALiveSimulatorWithAnyByteChangedIsNotLive) {
  static chutedyn_sim sim;
  ASSERT_EQ(init(&sim), CHUTEDYN_STATUS_OK);
  const chutedyn_real calm[3] = {0, 0, 0};
  for (int i = 0; i < 25; ++i)
    ASSERT_EQ(chutedyn_step(&sim, calm, nullptr), CHUTEDYN_STATUS_OK);
  chutedyn_real state[CHUTEDYN_STATE_SIZE]{};
  ASSERT_EQ(chutedyn_get_state(&sim, state), CHUTEDYN_STATUS_OK);
  const std::size_t used = used_bytes();
  ASSERT_GT(used, 1000u);
  int checked = 0;
  for (std::size_t i = 0; i < used; i += (i < 64 ? 1 : 37)) {
    unsigned char& b = sim.storage.bytes[i];
    const unsigned char kept = b;
    b = static_cast<unsigned char>(b ^ 0x10);
    expect_not_live(&sim, "byte " + std::to_string(i) + " changed");
    b = kept;
    chutedyn_real again[CHUTEDYN_STATE_SIZE]{};
    ASSERT_EQ(chutedyn_get_state(&sim, again), CHUTEDYN_STATUS_OK) << i;
    ASSERT_EQ(std::memcmp(state, again, sizeof state), 0) << i;
    ++checked;
  }
  EXPECT_GT(checked, 90);
  // A copy elsewhere would view the original's table: not live either.
  static chutedyn_sim copy;
  std::memcpy(&copy, &sim, sizeof sim);
  expect_not_live(&copy, "a memcpy of a live simulator");
  EXPECT_EQ(chutedyn_fini(&sim), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_fini(nullptr), CHUTEDYN_STATUS_NULL_ARGUMENT);
}

}  // namespace
}  // namespace chutedyn::test
