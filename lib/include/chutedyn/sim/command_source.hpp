// A C command source (chutedyn_command_source, c_api.h: an actuator
// adapter's, port/actuator_port.h, or the caller's own) as the command
// source of Simulator::step(source), for C++ callers and the C API.
#ifndef CHUTEDYN_SIM_COMMAND_SOURCE_HPP
#define CHUTEDYN_SIM_COMMAND_SOURCE_HPP

#include <cstdint>

#include "chutedyn/c_api.h"

namespace chutedyn {

// The simulation time t_s in microseconds, rounded (as precise as t_s
// itself); 0 before t = 0. What a port hook is given as now_us.
template <typename Scalar>
std::uint64_t simulation_time_us(Scalar t_s) {
  const Scalar us = t_s * Scalar(1e6);
  return us > Scalar(0) ? static_cast<std::uint64_t>(us + Scalar(0.5)) : 0u;
}

template <typename Scalar>
class CommandSourceC {
 public:
  // The source's functions must not be null (the C API checks; here it is
  // the caller's contract). Viewed, not copied: it must outlive this.
  explicit CommandSourceC(const chutedyn_command_source& source) : source_(&source) {}

  // Commands cross the C boundary as float: positions in [-1, 1] need no
  // more (2^-24 apart), and a source written in C does not depend on the
  // library's scalar.
  std::uint32_t begin_step(Scalar t_s, Scalar /*step_s*/, int count, Scalar* commands) {
    constexpr int kRoom = 16;
    float c[kRoom];
    const int n = count < kRoom ? count : kRoom;
    for (int i = 0; i < n; ++i)
      c[i] = static_cast<float>(commands[i]);
    const std::uint32_t flags = source_->begin_step(source_->context, simulation_time_us(t_s),
                                                    static_cast<std::uint32_t>(n), c);
    for (int i = 0; i < n; ++i)
      commands[i] = static_cast<Scalar>(c[i]);
    return flags;
  }
  void end_step(bool kept) { source_->end_step(source_->context, kept ? 1 : 0); }

 private:
  const chutedyn_command_source* source_;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_COMMAND_SOURCE_HPP
