// What one step() gives: its status, and the bits its evaluations reported
// (core/step_flags.hpp: the core's, its wind models', and the port
// adapters' bits 16..31, which the core only passes on).
#ifndef CHUTEDYN_SIM_STEP_RESULT_HPP
#define CHUTEDYN_SIM_STEP_RESULT_HPP

#include <cstdint>

#include "chutedyn/core/status.hpp"

namespace chutedyn {

template <typename Scalar>
struct [[nodiscard]] StepResult {
  Status status = Status::not_initialised;
  std::uint32_t flags = 0;  // step_flag bits of the step (all evaluations)

  bool ok() const { return status == Status::ok; }
};

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_STEP_RESULT_HPP
