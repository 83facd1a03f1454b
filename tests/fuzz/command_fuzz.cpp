// The trainer's command datagrams (examples/realtime/trainer_frame.hpp) as
// realtime_drop --listen takes them: the input is a sequence of datagrams,
// each [one length byte][that many bytes], one per simulator step, decoded,
// handed through the actuator port's adapter (port/actuator_port.h) into
// the steerable reference case (aeroconical-steerable, three channels).
// What must hold, whatever the bytes:
//   - decode() of a command frame and of a state frame never reads past
//     the datagram; a frame it takes re-encodes and decodes to the same
//     fields, bit for bit (a NaN's bits included), with 1..8 channels;
//   - a step that succeeds leaves a finite state, every actuator position
//     and command in [-1, 1], whatever the datagrams said;
//   - a step that is refused (a named status: the commands may steer the
//     plant into, say, the Euler singularity) changes nothing: state, time,
//     step count and the adapter's track are as before; that plant is not
//     flown further.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "case_file.hpp"
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/actuator_port.h"
#include "chutedyn/sim/command_source.hpp"
#include "fuzz_support.hpp"
#include "issued_commands.hpp"
#include "trainer_frame.hpp"

namespace {

using namespace chutedyn;
using S = double;
using Plant = Simulator<S, StillAir<S>, AttitudeForm::euler, Abm4,
                        Steerable<SelectableModel, host::kMaxCaseControlChannels>>;

const host::Case& steerable_case() {
  static const host::Case c = fuzz::load_shipped_case("aeroconical-steerable.json");
  return c;
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void check_command_decode(const unsigned char* p, std::size_t n, trainer::CommandFrame& f,
                          trainer::DecodeResult& d) {
  d = trainer::decode(p, n, f);
  if (d != trainer::DecodeResult::ok) return;
  if (f.channels < 1 || f.channels > 8)
    fuzz::fail("a command frame with 0 or more than 8 channels");
  std::array<unsigned char, trainer::kCommandBytes> again{};
  if (!trainer::encode(f, again)) fuzz::fail("a decoded command frame does not encode");
  trainer::CommandFrame g;
  if (trainer::decode(again.data(), again.size(), g) != trainer::DecodeResult::ok)
    fuzz::fail("a re-encoded command frame does not decode");
  if (g.sequence != f.sequence || g.channels != f.channels)
    fuzz::fail("a command frame's round trip changed its header");
  for (int i = 0; i < trainer::kMaxChannels; ++i)
    if (!same_bits(g.command[i], f.command[i]))
      fuzz::fail("a command frame's round trip changed a command");
}

void check_state_decode(const unsigned char* p, std::size_t n) {
  trainer::Frame f;
  if (trainer::decode(p, n, f) != trainer::DecodeResult::ok) return;
  if (f.control_count > 8) fuzz::fail("a state frame with more than 8 channels");
  std::array<unsigned char, trainer::kFrameBytes> again{};
  if (!trainer::encode(f, again)) fuzz::fail("a decoded state frame does not encode");
  trainer::Frame g;
  if (trainer::decode(again.data(), again.size(), g) != trainer::DecodeResult::ok ||
      g.sequence != f.sequence || g.step_count != f.step_count ||
      g.control_count != f.control_count)
    fuzz::fail("a state frame's round trip changed it");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const host::Case& c = steerable_case();
  static host::CaseAero<S> aero;
  static const bool aero_ok = aero.make(c) == Status::ok;
  if (!aero_ok) fuzz::fail("the steerable case's table");
  Plant plant;
  Status st = aero.with([&](const auto& table) {
    return plant.init(host::make_parameters<S>(c), table, host::make_initial_state<S>(c), S(0.01),
                      host::make_controls<S>(c), StillAir<S>{});
  });
  if (st != Status::ok) fuzz::fail("the steerable case does not start");
  const int channels = plant.control_count();
  guidance::IssuedCommands trainee;
  chutedyn_actuator_config config =
      chutedyn_actuator_config_defaults(static_cast<std::uint32_t>(channels), 0.01f);
  config.stale_timeout_s = 0.05f;  // five steps: the fuzzer reaches the fallback
  config.fallback = CHUTEDYN_ACTUATOR_FALLBACK_NEUTRAL;
  config.max_rate_per_s = data != nullptr && size > 0 && (data[0] & 1u) ? 20.0f : 0.0f;
  const chutedyn_actuator_hook hook{&trainee, guidance::read_issued_commands, nullptr};
  chutedyn_actuator_adapter adapter{};
  if (chutedyn_actuator_adapter_init(&adapter, &hook, &config) != CHUTEDYN_STATUS_OK)
    fuzz::fail("the adapter refused a good config");
  const chutedyn_command_source source = chutedyn_actuator_adapter_source(&adapter);

  std::size_t at = 0;
  std::uint32_t last_sequence = 0;
  bool any = false;
  for (int step = 0; step < 64 && at < size; ++step) {
    const std::size_t n = data[at] < size - at - 1 ? data[at] : size - at - 1;
    const unsigned char* p = data + at + 1;
    at += 1 + n;
    check_state_decode(p, n);
    trainer::CommandFrame f;
    trainer::DecodeResult d{};
    check_command_decode(p, n, f, d);
    if (d == trainer::DecodeResult::ok && f.channels == static_cast<std::uint32_t>(channels) &&
        (!any || trainer::newer(f.sequence, last_sequence))) {
      any = true;
      last_sequence = f.sequence;
      trainee.any = true;
      trainee.latest.timestamp_us = simulation_time_us(plant.time_s());
      for (int i = 0; i < channels; ++i)
        trainee.latest.command[i] = f.command[i];
    }
    const Plant::State before = plant.state();
    const double t_before = plant.time_s();
    const std::uint64_t steps_before = plant.step_count();
    const chutedyn_actuator_track track_before = adapter.track;
    CommandSourceC<S> commands(source);
    const StepResult<S> r = plant.step(commands);
    if (!r.ok()) {
      if (std::strlen(status_name(r.status)) == 0) fuzz::fail("a refusal without a name");
      for (int i = 0; i < before.size(); ++i)
        if (plant.state()(i) != before(i)) fuzz::fail("a refused step changed the state");
      if (plant.time_s() != t_before || plant.step_count() != steps_before)
        fuzz::fail("a refused step changed the time");
      if (std::memcmp(&adapter.track, &track_before, sizeof track_before) != 0)
        fuzz::fail("a refused step changed the adapter");
      return 0;
    }
    for (int i = 0; i < plant.state().size(); ++i)
      if (!std::isfinite(plant.state()(i))) fuzz::fail("a step kept a non-finite state");
    for (int i = 0; i < channels; ++i) {
      const S a = plant.control_position(i), u = plant.control_command(i);
      if (!(a >= -1 && a <= 1) || !(u >= -1 && u <= 1))
        fuzz::fail("a position or command outside [-1, 1]");
    }
  }
  return 0;
}
