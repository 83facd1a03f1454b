// The reference drop's inputs as a C caller of the C API fills them
// (lib/include/chutedyn/c_api.h), for the tests that call it.
#ifndef CHUTEDYN_TESTS_C_API_SUPPORT_HPP
#define CHUTEDYN_TESTS_C_API_SUPPORT_HPP

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "chutedyn/c_api.h"
#include "test_support.hpp"

namespace chutedyn::test {

struct Inputs {
  chutedyn_params params{};
  std::vector<chutedyn_real> alpha, cl, cd, cm;
  chutedyn_table table{};
  chutedyn_config config{chutedyn_real(0.01), 0, CHUTEDYN_WIND_RAMP, {0, 0, 0}};
  chutedyn_real y[CHUTEDYN_STATE_SIZE]{};
};

// The reference drop's inputs, as a C caller fills them.
inline const Inputs& reference_inputs() {
  static const Inputs inputs = [] {
    Inputs in;
    const auto ref = load_reference<chutedyn_real>("flat-circular-still-air.json");
    const auto put = [](auto& out, const auto& value) {
      out = static_cast<std::remove_reference_t<decltype(out)>>(value);
    };
#define CHUTEDYN_TEST_TO_C(path, c_type, c_name, key, check, status, presence) \
  put(in.params.c_name, ref.params.path);
    CHUTEDYN_PARAMETER_LIST(CHUTEDYN_TEST_TO_C)
#undef CHUTEDYN_TEST_TO_C
    for (std::size_t i = 0; i < ref.table.count; ++i) {
      in.alpha.push_back(ref.table.alpha_rad[i]);
      in.cl.push_back(ref.table.cl[i]);
      in.cd.push_back(ref.table.cd[i]);
      in.cm.push_back(ref.table.cm_apex[i]);
    }
    in.table = {in.alpha.size(), in.alpha.data(), in.cl.data(), in.cd.data(), in.cm.data()};
    for (int i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
      in.y[i] = ref.initial.to_vector()(i);
    return in;
  }();
  return inputs;
}

// A command source that commands nothing.
inline std::uint32_t no_commands(void*, std::uint64_t, std::uint32_t, float*) {
  return 0u;
}
inline void ignore_step_end(void*, int) {}

// Every call that takes a simulator, but init and fini, each with valid
// other arguments, returns `expected`: for a NULL simulator
// (CHUTEDYN_STATUS_NULL_ARGUMENT) or storage that holds no live one
// (CHUTEDYN_STATUS_NOT_INITIALISED). A snapshot's `written` is cleared first.
inline void expect_every_call_returns(chutedyn_sim* sim, chutedyn_status expected) {
  const chutedyn_real calm[3] = {0, 0, 0};
  chutedyn_real state[CHUTEDYN_STATE_SIZE]{};
  chutedyn_real positions[CHUTEDYN_MAX_CONTROL_CHANNELS]{};
  chutedyn_real largest = 0;
  chutedyn_telemetry frame{};
  chutedyn_step_result result{};
  std::size_t size = 7;
  std::vector<unsigned char> buffer(CHUTEDYN_SNAPSHOT_MAX_BYTES, 0);
  const chutedyn_command_source source{nullptr, no_commands, ignore_step_end};
  EXPECT_EQ(chutedyn_step(sim, calm, &result), expected);
  EXPECT_EQ(chutedyn_step_commanded(sim, calm, &source, &result), expected);
  EXPECT_EQ(chutedyn_reset(sim), expected);
  EXPECT_EQ(chutedyn_get_state(sim, state), expected);
  EXPECT_EQ(chutedyn_set_state(sim, reference_inputs().y), expected);
  EXPECT_EQ(chutedyn_get_telemetry(sim, &frame), expected);
  EXPECT_EQ(chutedyn_get_error_estimate(sim, state, &largest), expected);
  EXPECT_EQ(chutedyn_snapshot_size(sim, &size), expected);
  size = 7;
  EXPECT_EQ(chutedyn_snapshot(sim, buffer.data(), buffer.size(), &size), expected);
  EXPECT_EQ(size, 0u);
  EXPECT_EQ(chutedyn_restore(sim, buffer.data(), buffer.size()), expected);
  EXPECT_EQ(chutedyn_command(sim, 0, chutedyn_real(0.5)), expected);
  EXPECT_EQ(chutedyn_get_controls(sim, positions, nullptr, nullptr), expected);
}

}  // namespace chutedyn::test

#endif  // CHUTEDYN_TESTS_C_API_SUPPORT_HPP
