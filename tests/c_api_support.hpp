// The reference drop's inputs as a C caller of the C API fills them
// (lib/include/chutedyn/c_api.h), for the tests that call it.
#ifndef CHUTEDYN_TESTS_C_API_SUPPORT_HPP
#define CHUTEDYN_TESTS_C_API_SUPPORT_HPP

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

}  // namespace chutedyn::test

#endif  // CHUTEDYN_TESTS_C_API_SUPPORT_HPP
