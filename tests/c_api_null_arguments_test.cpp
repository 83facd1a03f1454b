// The C API's pointer arguments (lib/include/chutedyn/c_api.h): a NULL
// simulator, and a NULL for each required pointer of a live one, is
// CHUTEDYN_STATUS_NULL_ARGUMENT for every call, and changes nothing (the
// simulator's state and snapshot stay those of before); a table with a
// count and a NULL column, or a column that is not increasing, is refused
// and leaves no simulator; the optional pointers (a step's
// result, the error estimate's outputs) may be NULL.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "c_api_support.hpp"
#include "chutedyn/c_api.h"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

chutedyn_status init_reference(chutedyn_sim* sim) {
  const Inputs& in = reference_inputs();
  return chutedyn_init(sim, &in.params, &in.table, in.y, &in.config);
}

std::vector<unsigned char> snapshot_of(const chutedyn_sim* sim) {
  std::vector<unsigned char> bytes(CHUTEDYN_SNAPSHOT_MAX_BYTES, 0);
  std::size_t written = 0;
  EXPECT_EQ(chutedyn_snapshot(sim, bytes.data(), bytes.size(), &written), CHUTEDYN_STATUS_OK);
  bytes.resize(written);
  return bytes;
}

TEST(CApiNullArguments, EveryCallRefusesANullSimulator) {
  expect_every_call_returns(nullptr, CHUTEDYN_STATUS_NULL_ARGUMENT);
  EXPECT_EQ(chutedyn_fini(nullptr), CHUTEDYN_STATUS_NULL_ARGUMENT);
}

TEST(CApiNullArguments, ALiveSimulatorRefusesEachNullAndStaysAsItWas) {
  chutedyn_sim sim;
  ASSERT_EQ(init_reference(&sim), CHUTEDYN_STATUS_OK);
  const chutedyn_real calm[3] = {0, 0, 0};
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(chutedyn_step(&sim, calm, nullptr), CHUTEDYN_STATUS_OK);
  const std::vector<unsigned char> before = snapshot_of(&sim);
  ASSERT_FALSE(before.empty());
  const chutedyn_status null = CHUTEDYN_STATUS_NULL_ARGUMENT;
  chutedyn_step_result result{};
  EXPECT_EQ(chutedyn_step(&sim, nullptr, &result), null);
  const chutedyn_command_source source{nullptr, no_commands, ignore_step_end};
  EXPECT_EQ(chutedyn_step_commanded(&sim, nullptr, &source, &result), null);
  const chutedyn_command_source no_begin{nullptr, nullptr, ignore_step_end};
  EXPECT_EQ(chutedyn_step_commanded(&sim, calm, &no_begin, &result), null);
  EXPECT_EQ(chutedyn_get_state(&sim, nullptr), null);
  EXPECT_EQ(chutedyn_set_state(&sim, nullptr), null);
  EXPECT_EQ(chutedyn_get_telemetry(&sim, nullptr), null);
  EXPECT_EQ(chutedyn_snapshot_size(&sim, nullptr), null);
  std::size_t written = 99;
  EXPECT_EQ(chutedyn_snapshot(&sim, nullptr, 100, &written), null);
  EXPECT_EQ(written, 0u);
  EXPECT_EQ(chutedyn_restore(&sim, nullptr, before.size()), null);
  EXPECT_EQ(snapshot_of(&sim), before);  // nothing changed
  // The optional outputs: a step without a result, an estimate without
  // either output, a commanded step without a result.
  EXPECT_EQ(chutedyn_step(&sim, calm, nullptr), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_get_error_estimate(&sim, nullptr, nullptr), CHUTEDYN_STATUS_OK);
  chutedyn_real largest = -1;
  EXPECT_EQ(chutedyn_get_error_estimate(&sim, nullptr, &largest), CHUTEDYN_STATUS_OK);
  EXPECT_GT(largest, 0);
  EXPECT_EQ(chutedyn_step_commanded(&sim, calm, &source, nullptr), CHUTEDYN_STATUS_OK);
  EXPECT_EQ(chutedyn_fini(&sim), CHUTEDYN_STATUS_OK);
}

TEST(CApiNullArguments, ATableWithPointsNeedsEveryColumn) {
  const Inputs& in = reference_inputs();
  for (int column = 0; column < 4; ++column) {
    SCOPED_TRACE("column " + std::to_string(column));
    chutedyn_table table = in.table;
    ASSERT_GT(table.count, 0u);
    if (column == 0) table.alpha_rad = nullptr;
    if (column == 1) table.cl = nullptr;
    if (column == 2) table.cd = nullptr;
    if (column == 3) table.cm_apex = nullptr;
    chutedyn_sim sim;
    std::memset(&sim, 0, sizeof sim);
    EXPECT_EQ(chutedyn_init(&sim, &in.params, &table, in.y, &in.config),
              CHUTEDYN_STATUS_TABLE_POINTER_NULL);
    const chutedyn_real calm[3] = {0, 0, 0};
    EXPECT_EQ(chutedyn_step(&sim, calm, nullptr), CHUTEDYN_STATUS_NOT_INITIALISED);
  }
  // The incidences out of order: the table's own status, no simulator.
  std::vector<chutedyn_real> alpha(in.alpha);
  ASSERT_GT(alpha.size(), 3u);
  std::swap(alpha[1], alpha[2]);
  chutedyn_table table = in.table;
  table.alpha_rad = alpha.data();
  chutedyn_sim sim;
  std::memset(&sim, 0, sizeof sim);
  const chutedyn_status s = chutedyn_init(&sim, &in.params, &table, in.y, &in.config);
  EXPECT_NE(s, CHUTEDYN_STATUS_OK);
  EXPECT_STRNE(chutedyn_status_name(s), "unknown status");
  const chutedyn_real calm[3] = {0, 0, 0};
  EXPECT_EQ(chutedyn_step(&sim, calm, nullptr), CHUTEDYN_STATUS_NOT_INITIALISED);
}

}  // namespace
}  // namespace chutedyn::test
