// A drop in real time: one step per frame of a fixed-rate loop against the
// monotonic clock (100 Hz by default, 1 kHz with --rate 1000; the step is
// 1/rate, so simulated time is wall-clock time). The wind enters each step
// as a sample, as from a sensor or a trainer's weather model (here: the
// case's wind evaluated at the canopy). With --send the loop sends each
// frame's state, actuator positions and commands as a UDP datagram
// (trainer_frame.hpp) to a trainer; trainer_receiver prints them.
//
// A steerable case flies its controls.schedule; with --listen the
// trainee's command datagrams (trainer_stick sends them) fly it instead,
// through the actuator port's checking adapter (port/actuator_port.h):
// the latest valid datagram's commands hold from the next step's start (a
// datagram older than the last one taken is dropped, unless none was taken
// for --stale seconds: a trainer that restarts counts from 0 again); a
// NaN holds a channel's last valid command, a command outside [-1, 1] is
// clamped, and when no new datagram arrives for --stale seconds the
// --fallback takes over (neutral by default: the canopy flies straight),
// each flagged in the state frames. --record writes a case file of the
// flight as flown (the commands the simulator took, at their steps), which
// `chutedyn run` replays.
//
// With --dis it also puts the drop on a DIS network: an Entity State PDU
// (DIS 7, dis_entity_state.hpp) to [HOST:]PORT --dis-rate times a second
// (20; every frame when the loop's rate is lower), its position on the
// WGS84 Earth from the case's release point.
//
//   realtime_drop [--case FILE] [--rate HZ] [--duration S] [--send [HOST:]PORT]
//                 [--listen [HOST:]PORT] [--stale S] [--fallback neutral|hold]
//                 [--dis [HOST:]PORT] [--dis-id SITE:APP:ENTITY] [--dis-exercise N]
//                 [--dis-rate HZ] [--dis-marking TEXT] [--dis-force N]
//                 [--record FILE] [--realtime] [--quiet]
// Prints the state once per simulated second, and at the end the deadline
// misses, the step-time histogram, the datagram counts and the final
// state. Ctrl-C stops it cleanly (with the report). Exit 0; 2 on a bad
// option or case; 3 if a step fails; 4 if the record cannot be written.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/actuator_port.h"
#include "chutedyn/sim/command_source.hpp"
#include "command_line.hpp"
#include "dis_entity_state.hpp"
#include "fixed_rate_loop.hpp"
#include "issued_commands.hpp"
#include "limits.hpp"
#include "output_set.hpp"
#include "trainer_frame.hpp"

namespace {

using namespace chutedyn;
using S = double;

using chutedyn::realtime::Endpoint;
using chutedyn::realtime::parse_endpoint;

struct Options {
  std::string case_path =
      std::string(CHUTEDYN_SOURCE_DIR) + "/examples/cases/flat-circular-still-air.json";
  double rate_hz = 100;
  double duration_s = -1;  // default: the case's duration
  Endpoint send, listen, dis;
  dis::EntityIdentity dis_id;
  double dis_rate_hz = 20;
  double stale_s = 0.5;
  bool fallback_hold = false;
  std::string record_path;
  bool realtime = false;
  bool quiet = false;
};

const char* const kUsage =
    "usage: realtime_drop [--case FILE] [--rate HZ] [--duration S] [--send [HOST:]PORT]\n"
    "                     [--listen [HOST:]PORT] [--stale S] [--fallback neutral|hold]\n"
    "                     [--dis [HOST:]PORT] [--dis-id SITE:APP:ENTITY] [--dis-exercise N]\n"
    "                     [--dis-rate HZ] [--dis-marking TEXT] [--dis-force N]\n"
    "                     [--record FILE] [--realtime] [--quiet]\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "realtime_drop: %s\n%s", why.c_str(), kUsage);
  return 2;
}

bool parse_number(const char* text, double& v) {
  return chutedyn::realtime::parse_number(text, v);
}

bool parse(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool flag = a == "--realtime" || a == "--quiet";
    if (!flag && i + 1 >= argc) {
      error = a.rfind("--", 0) == 0 ? a + " needs a value" : "unknown option " + a;
      return false;
    }
    const char* v = flag ? "" : argv[i + 1];
    double x = 0;
    if (a == "--case") {
      o.case_path = v;
    } else if (a == "--rate") {
      if (!parse_number(v, x) || !(x >= 1 && x <= 10000)) {
        error = "--rate must be 1..10000 Hz";
        return false;
      }
      o.rate_hz = x;
    } else if (a == "--duration") {
      if (!parse_number(v, x) || !(x > 0 && x <= 1e6)) {
        error = "--duration must be > 0 and at most 1e6 s";
        return false;
      }
      o.duration_s = x;
    } else if (a == "--send") {
      if (!parse_endpoint("--send", v, o.send, error)) return false;
    } else if (a == "--dis") {
      if (!parse_endpoint("--dis", v, o.dis, error)) return false;
    } else if (a == "--dis-id") {
      // SITE:APP:ENTITY, each 1..65534 (0 is "none" and 65535 "all" in DIS).
      unsigned long part[3] = {};
      int n = 0;
      std::string rest = std::string(v) + ":";
      for (std::size_t start = 0, colon;
           n < 4 && (colon = rest.find(':', start)) != std::string::npos; start = colon + 1, ++n) {
        double number = 0;
        if (n >= 3 || !parse_number(rest.substr(start, colon - start).c_str(), number) ||
            number != std::floor(number) || number < 1 || number > 65534) {
          n = -1;
          break;
        }
        part[n] = static_cast<unsigned long>(number);
      }
      if (n != 3) {
        error = "--dis-id: expected SITE:APP:ENTITY, each a whole number 1..65534";
        return false;
      }
      o.dis_id.site = static_cast<std::uint16_t>(part[0]);
      o.dis_id.application = static_cast<std::uint16_t>(part[1]);
      o.dis_id.entity = static_cast<std::uint16_t>(part[2]);
    } else if (a == "--dis-exercise") {
      if (!parse_number(v, x) || x != std::floor(x) || x < 1 || x > 255) {
        error = "--dis-exercise must be a whole number 1..255";
        return false;
      }
      o.dis_id.exercise = static_cast<std::uint8_t>(x);
    } else if (a == "--dis-rate") {
      if (!parse_number(v, x) || !(x >= 0.1 && x <= 1000)) {
        error = "--dis-rate must be 0.1..1000 PDUs a second";
        return false;
      }
      o.dis_rate_hz = x;
    } else if (a == "--dis-marking") {
      if (!dis::valid_marking(v)) {
        error = "--dis-marking must be 1 to 11 printable ASCII characters";
        return false;
      }
      o.dis_id.marking = v;
    } else if (a == "--dis-force") {
      // SISO-REF-010 force ID: 0 other, 1 friendly, 2 opposing, 3 neutral, ...
      if (!parse_number(v, x) || x != std::floor(x) || x < 0 || x > 255) {
        error = "--dis-force must be a whole number 0..255";
        return false;
      }
      o.dis_id.force = static_cast<std::uint8_t>(x);
    } else if (a == "--listen") {
      if (!parse_endpoint("--listen", v, o.listen, error)) return false;
    } else if (a == "--stale") {
      if (!parse_number(v, x) || !(x > 0 && x <= 3600)) {
        error = "--stale must be > 0 and at most 3600 s";
        return false;
      }
      o.stale_s = x;
    } else if (a == "--fallback") {
      const std::string f = v;
      if (f != "neutral" && f != "hold") {
        error = "--fallback must be neutral or hold";
        return false;
      }
      o.fallback_hold = f == "hold";
    } else if (a == "--record") {
      o.record_path = v;
    } else if (a == "--realtime") {
      o.realtime = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      error = "unknown option " + a;
      return false;
    }
    if (!flag) ++i;
  }
  return true;
}

sockaddr_in address_of(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(e.port));
  inet_pton(AF_INET, e.host.c_str(), &a.sin_addr);  // checked by parse_endpoint
  return a;
}

// The commands the simulator took, one row where they changed.
struct FlownRow {
  std::uint64_t step;
  std::array<double, trainer::kMaxChannels> command;
};

// The case as flown: the original file with the loop's step, the flown
// duration, an output at every step, the flown commands as its schedule,
// no guidance, and its table's and soundings' paths absolute (the record
// may be written elsewhere). The wind stays the case's: the replay is exact where the
// loop's sampled wind is the model's (still air, steady wind).
bool recorded_case(const host::Case& c, S step_s, std::uint64_t steps,
                   const std::vector<FlownRow>& rows, int channels, std::string& text,
                   std::string& error) {
  std::ifstream in(c.path, std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  nlohmann::json j = nlohmann::json::parse(original, nullptr, false);
  if (!in || j.is_discarded() || !j.is_object()) {
    error = c.path + ": cannot read the case again to record it";
    return false;
  }
  const auto absolute = [](const std::string& p) {
    char buf[PATH_MAX];
    return realpath(p.c_str(), buf) != nullptr ? std::string(buf) : p;
  };
  nlohmann::json& canopy = j["canopy"];
  if (!c.aero_grid_path.empty()) {
    canopy["aero_grid"] = absolute(c.aero_grid_path);
  } else {
    canopy["aero_table"] = absolute(c.aero_table_path);
  }
  // A sounding's file, made absolute too (the sources in the case's order).
  nlohmann::json& wind = j["wind"];
  const bool sum = wind.is_object() && wind.value("type", "") == "sum";
  for (std::size_t i = 0; i < c.wind.sources.size(); ++i) {
    if (c.wind.sources[i].sounding_path.empty()) continue;
    nlohmann::json& source = sum ? wind["sources"][i] : wind;
    source["file"] = absolute(c.wind.sources[i].sounding_path);
  }
  j["name"] = c.name + "-recorded";
  j["description"] = "Recorded by realtime_drop from " + c.path +
                     ": the commands the simulator took, at their steps.";
  j["integration"] = {{"step", step_s},
                      {"duration", static_cast<double>(steps) * step_s},
                      {"output_interval", step_s}};
  j.erase("guidance");
  nlohmann::json schedule = nlohmann::json::array();
  for (const FlownRow& r : rows) {
    nlohmann::json row = nlohmann::json::array();
    row.push_back(static_cast<double>(r.step) * step_s);
    for (int i = 0; i < channels; ++i)
      row.push_back(r.command[static_cast<size_t>(i)]);
    schedule.push_back(row);
  }
  j["controls"]["schedule"] = schedule;
  text = j.dump(2) + "\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string error;
  if (!parse(argc, argv, o, error)) return usage(error);
  host::Case c;
  if (!host::load_case(o.case_path, c, error)) {
    std::fprintf(stderr, "realtime_drop: %s\n", error.c_str());
    return 2;
  }
  const double duration = o.duration_s > 0 ? o.duration_s : c.duration;
  dis::DropOnEarth on_earth;
  if (o.dis.given) {
    if (!c.release.given)
      return usage("--dis: the case " + o.case_path + " has no release point (release.*)");
    earth::Geodetic<double> g;
    g.latitude_rad = deg_to_rad(c.release.latitude_deg);
    g.longitude_rad = deg_to_rad(c.release.longitude_deg);
    g.height_m = c.release.height_m;
    if (on_earth.plane.init(g) != Status::ok)
      return usage("--dis: the case's release point is not a WGS84 position");
    on_earth.x0_m = c.initial[state::x1];
    on_earth.y0_m = c.initial[state::y1];
    on_earth.z0_m = c.initial[state::z1];
  }
  const S step_s = S(1) / S(o.rate_hz);
  const int channels = static_cast<int>(c.controls.channels.size());
  if (o.listen.given && channels == 0)
    return usage("--listen: the case " + o.case_path + " has no control channels to command");
  // The schedule's rows at this rate's steps (without --listen).
  std::vector<std::uint64_t> row_steps;
  if (!o.listen.given) {
    for (const host::ControlScheduleRow& row : c.controls.schedule) {
      std::int64_t k = 0;
      if (!host::whole_multiple(row.t, step_s, k) || k < 0)
        return usage("controls.schedule: t = " + std::to_string(row.t) +
                     " s is not a whole number of steps at --rate " + std::to_string(o.rate_hz));
      row_steps.push_back(static_cast<std::uint64_t>(k));
    }
  }
  const double planned_steps = std::ceil(duration * o.rate_hz);
  host::OutputSet outputs;
  std::string record_staged;
  if (!o.record_path.empty()) {
    // The replay's CSV has a row per step: the CLI's row limit.
    if (planned_steps + 1 > host::kMaxOutputRows)
      return usage("--record: " + host::beyond_limit("the flight", planned_steps + 1,
                                                     host::kMaxOutputRows, "steps"));
    for (const std::string& file : host::case_input_files(c))
      outputs.add_input(file);
    if (!outputs.add(o.record_path, record_staged, error)) return usage("--record: " + error);
  }

  // The weather: the case's wind, sampled once per frame.
  WindMix<S> weather;
  host::CaseAero<S> aero;  // the table or the grid (viewed by the simulator: outlives it)
  Status st = host::make_wind<S>(c, weather);
  if (st == Status::ok) st = aero.make(c);
  // Any case: the table or the grid, every option of the parameters, and
  // room for the case's controls.
  Simulator<S, InputWind<S>, AttitudeForm::euler, Abm4,
            Steerable<SelectableModel, host::kMaxCaseControlChannels>>
      sim;
  InputWind<S> input(WindInputMode::ramp);
  const InitialState<S> x0 = host::make_initial_state<S>(c);
  std::uint32_t ignored = 0;
  input.set_sample(weather(S(0), Vector3<S>(x0.x1_m, x0.y1_m, x0.z1_m), ignored));
  if (st == Status::ok)
    st = aero.with([&](const auto& data) {
      return sim.init(host::make_parameters<S>(c), data, x0, step_s, host::make_controls<S>(c),
                      input);
    });
  // The trainee's side of the port: the latest valid command datagram.
  guidance::IssuedCommands trainee;
  chutedyn_actuator_adapter adapter{};
  chutedyn_command_source source{};
  if (st == Status::ok && o.listen.given) {
    chutedyn_actuator_config port = chutedyn_actuator_config_defaults(
        static_cast<std::uint32_t>(channels), static_cast<float>(step_s));
    port.stale_timeout_s = static_cast<float>(o.stale_s);
    port.fallback =
        o.fallback_hold ? CHUTEDYN_ACTUATOR_FALLBACK_HOLD : CHUTEDYN_ACTUATOR_FALLBACK_NEUTRAL;
    for (int i = 0; i < channels; ++i)
      port.initial_command[i] =
          static_cast<float>(c.controls.schedule.front().commands[static_cast<size_t>(i)]);
    const chutedyn_actuator_hook hook{&trainee, guidance::read_issued_commands, nullptr};
    if (chutedyn_actuator_adapter_init(&adapter, &hook, &port) != CHUTEDYN_STATUS_OK) {
      std::fprintf(stderr, "realtime_drop: --stale: the actuator port refused %g s at %g Hz\n",
                   o.stale_s, o.rate_hz);
      return 2;
    }
    source = chutedyn_actuator_adapter_source(&adapter);
  }
  if (st != Status::ok) {
    std::fprintf(stderr, "realtime_drop: %s: %s\n", o.case_path.c_str(), status_name(st));
    return 2;
  }

  int send_sock = -1, listen_sock = -1, dis_sock = -1;
  sockaddr_in to{}, dis_to{};
  if (o.dis.given) {
    dis_sock = socket(AF_INET, SOCK_DGRAM, 0);
    dis_to = address_of(o.dis);
    if (dis_sock < 0) {
      std::fprintf(stderr, "realtime_drop: cannot open a UDP socket\n");
      return 2;
    }
  }
  if (o.send.given) {
    send_sock = socket(AF_INET, SOCK_DGRAM, 0);
    to = address_of(o.send);
    if (send_sock < 0) {
      std::fprintf(stderr, "realtime_drop: cannot open a UDP socket\n");
      return 2;
    }
  }
  if (o.listen.given) {
    listen_sock = socket(AF_INET, SOCK_DGRAM, 0);
    const sockaddr_in at = address_of(o.listen);
    if (listen_sock < 0 || bind(listen_sock, reinterpret_cast<const sockaddr*>(&at), sizeof at)) {
      std::fprintf(stderr, "realtime_drop: cannot listen on %s:%d\n", o.listen.host.c_str(),
                   o.listen.port);
      return 2;
    }
  }

  std::printf("%s at %.0f Hz, step %.4g s, %.1f s", c.name.c_str(), o.rate_hz, step_s, duration);
  if (o.send.given) std::printf(", sending to %s:%d", o.send.host.c_str(), o.send.port);
  if (o.dis.given) std::printf(", DIS to %s:%d", o.dis.host.c_str(), o.dis.port);
  if (o.listen.given)
    std::printf(", commands from %s:%d (stale after %g s: %s)", o.listen.host.c_str(),
                o.listen.port, o.stale_s, o.fallback_hold ? "hold" : "neutral");
  std::printf("\n");
  std::fflush(stdout);
  const auto frames_per_report = static_cast<std::uint64_t>(o.rate_hz + 0.5);
  StepResult<S> failed{};
  bool step_failed = false;
  // DIS: a PDU every dis_every frames, --dis-rate a second at most (every
  // frame when the loop is slower).
  const auto dis_every =
      static_cast<std::uint64_t>(std::max(1.0, std::floor(o.rate_hz / o.dis_rate_hz)));
  std::uint64_t dis_sent = 0, dis_errors = 0;
  std::uint64_t send_errors = 0, commands_taken = 0, commands_old = 0, commands_wrong_count = 0;
  std::uint64_t rejected[6] = {};  // per trainer::DecodeResult
  std::uint32_t last_sequence = 0;
  S last_taken_s = 0;  // after --stale without one, any sequence is taken (a restarted trainer)
  std::uint32_t port_flags_seen = 0;
  std::vector<FlownRow> flown;
  if (!o.record_path.empty()) flown.reserve(static_cast<size_t>(planned_steps) + 1);
  std::size_t next_row = 0;

  realtime::LoopOptions lo;
  lo.rate_hz = o.rate_hz;
  lo.duration_s = duration;
  lo.try_realtime = o.realtime;
  const realtime::LoopReport report = realtime::run_fixed_rate(lo, [&](std::uint64_t frame) {
    // The wind sample for this step: the weather at the end of the step, at
    // the canopy (ramp mode goes linearly from the last sample to it).
    const S t = sim.time_s();
    const WindStepContext<S> ctx{&sim.state(), sim.diagnostics().airspeed_c_m_s()};
    wind_begin_step(weather, t, step_s, ctx);
    wind_end_step(weather, true);  // the weather's own step: always kept
    const Vector3<S> p = sim.state().template tail<3>();
    std::uint32_t flags = 0;
    sim.wind().set_sample(weather(t + step_s, p, flags));
    StepResult<S> r{};
    if (o.listen.given) {
      // Every datagram that came since the last frame (at most 64: a flood
      // cannot hold the loop); the newest valid one is the trainee's.
      unsigned char buf[256];
      for (int k = 0; k < 64; ++k) {
        const ssize_t n = recv(listen_sock, buf, sizeof buf, MSG_DONTWAIT);
        if (n < 0) break;
        trainer::CommandFrame cf;
        const trainer::DecodeResult d = trainer::decode(buf, static_cast<std::size_t>(n), cf);
        if (d != trainer::DecodeResult::ok) {
          ++rejected[static_cast<int>(d)];
        } else if (cf.channels != static_cast<std::uint32_t>(channels)) {
          ++commands_wrong_count;
        } else if (commands_taken > 0 && !trainer::newer(cf.sequence, last_sequence) &&
                   t - last_taken_s <= S(o.stale_s)) {
          ++commands_old;
        } else {
          last_sequence = cf.sequence;
          last_taken_s = t;
          ++commands_taken;
          trainee.any = true;
          trainee.latest.timestamp_us = simulation_time_us(t);
          for (int i = 0; i < channels; ++i)
            trainee.latest.command[i] = cf.command[i];
        }
      }
      CommandSourceC<S> commands(source);
      r = sim.step(commands);
      port_flags_seen |= r.flags & step_flag::port_mask;
    } else {
      while (next_row < row_steps.size() && row_steps[next_row] <= sim.step_count()) {
        for (int i = 0; i < channels; ++i)
          (void)sim.command(i, S(c.controls.schedule[next_row].commands[static_cast<size_t>(i)]));
        ++next_row;
      }
      r = sim.step();
    }
    if (!r.ok()) {
      failed = r;
      step_failed = true;
      return false;
    }
    if (!o.record_path.empty()) {
      FlownRow row{sim.step_count() - 1, {}};
      for (int i = 0; i < channels; ++i)
        row.command[static_cast<size_t>(i)] = sim.control_command(i);
      if (flown.empty() || row.command != flown.back().command) flown.push_back(row);
    }
    const Telemetry<S> tm = sim.telemetry();
    if (o.send.given) {
      trainer::Frame f;
      f.sequence = static_cast<std::uint32_t>(frame);
      f.status = tm.status;
      f.flags = tm.flags;
      f.step_count = tm.step_count;
      f.time_s = tm.time_s;
      const EulerTrig<S> e = EulerTrig<S>::from_angles(tm.state[state::theta], tm.state[state::phi],
                                                       tm.state[state::psi]);
      const Vector3<S> v_earth =
          body_to_earth(e) * Vector3<S>(tm.state[state::u], tm.state[state::v], tm.state[state::w]);
      for (int i = 0; i < 3; ++i) {
        f.position_earth_m[i] = tm.state[state::x1 + i];
        f.euler_rad[i] = static_cast<float>(tm.state[state::theta + i]);
        f.velocity_body_m_s[i] = static_cast<float>(tm.state[state::u + i]);
        f.rates_body_rad_s[i] = static_cast<float>(tm.state[state::p + i]);
        f.velocity_earth_m_s[i] = static_cast<float>(v_earth(i));
      }
      f.attitude_rad = static_cast<float>(tm.attitude_rad);
      f.alpha_c_rad = static_cast<float>(tm.alpha_c_rad);
      f.airspeed_c_m_s = static_cast<float>(tm.airspeed_c_m_s);
      f.control_count = static_cast<std::uint32_t>(channels);
      for (int i = 0; i < channels; ++i) {
        f.control_position[i] = static_cast<float>(sim.control_position(i));
        f.control_command[i] = static_cast<float>(sim.control_command(i));
      }
      std::array<unsigned char, trainer::kFrameBytes> bytes{};
      // Never block the loop: a full socket buffer drops the frame.
      if (!trainer::encode(f, bytes) ||
          sendto(send_sock, bytes.data(), bytes.size(), MSG_DONTWAIT,
                 reinterpret_cast<const sockaddr*>(&to), sizeof to) < 0)
        ++send_errors;
    }
    if (o.dis.given && frame % dis_every == 0) {
      StateVector<double> y;
      for (int i = 0; i < kStateSize; ++i)
        y(i) = static_cast<double>(tm.state[i]);
      const auto pdu = dis::encode_entity_state(o.dis_id, on_earth, tm.time_s, y);
      if (sendto(dis_sock, pdu.data(), pdu.size(), MSG_DONTWAIT,
                 reinterpret_cast<const sockaddr*>(&dis_to), sizeof dis_to) < 0)
        ++dis_errors;
      else
        ++dis_sent;
    }
    if (!o.quiet && (frame + 1) % frames_per_report == 0) {
      std::printf("t %6.2f s  z1 %8.2f m  x1 %7.2f m  attitude %5.1f deg  airspeed %5.2f m/s",
                  tm.time_s, tm.state[state::z1], tm.state[state::x1],
                  tm.attitude_rad * 180.0 / kPi<double>, tm.airspeed_c_m_s);
      if (channels > 0) {
        std::printf("  a");
        for (int i = 0; i < channels; ++i)
          std::printf(" %+.3f", sim.control_position(i));
      }
      std::printf("\n");
      std::fflush(stdout);
    }
    return true;
  });
  if (send_sock >= 0) close(send_sock);
  if (listen_sock >= 0) close(listen_sock);
  if (dis_sock >= 0) close(dis_sock);

  std::printf("%s", realtime::format_report(report, o.rate_hz).c_str());
  if (o.send.given)
    std::printf("datagrams sent %llu, send errors %llu\n",
                static_cast<unsigned long long>(report.frames - send_errors),
                static_cast<unsigned long long>(send_errors));
  if (o.dis.given)
    std::printf("DIS entity state PDUs sent %llu, send errors %llu\n",
                static_cast<unsigned long long>(dis_sent),
                static_cast<unsigned long long>(dis_errors));
  if (o.listen.given) {
    unsigned long long bad = 0;
    for (const std::uint64_t n : rejected)
      bad += n;
    std::printf(
        "commands taken %llu, older than the last %llu, wrong channel count %llu, rejected %llu "
        "(size %llu, magic %llu, version %llu, CRC %llu, channels %llu)\n",
        static_cast<unsigned long long>(commands_taken),
        static_cast<unsigned long long>(commands_old),
        static_cast<unsigned long long>(commands_wrong_count), bad,
        static_cast<unsigned long long>(rejected[1]), static_cast<unsigned long long>(rejected[2]),
        static_cast<unsigned long long>(rejected[3]), static_cast<unsigned long long>(rejected[4]),
        static_cast<unsigned long long>(rejected[5]));
    const chutedyn_actuator_health& h = adapter.track.health;
    std::printf(
        "actuator port: steps with a new command %u, not finite %u, out of range %u, stale %u, "
        "fallback %u\n",
        h.new_commands, h.not_finite, h.out_of_range, h.stale, h.fallback);
  }
  // The state at the end, as `chutedyn run` prints its CSV (%.12g).
  const StateVector<S>& y = sim.state();
  std::printf("final t %.10g x1 %.12g y1 %.12g z1 %.12g psi %.12g", sim.time_s(), y(state::x1),
              y(state::y1), y(state::z1), rad_to_deg(y(state::psi)));
  for (int i = 0; i < channels; ++i)
    std::printf(" a_%s %.12g", c.controls.channels[static_cast<size_t>(i)].name.c_str(),
                sim.control_position(i));
  std::printf("\n");
  if (step_failed) {
    std::fprintf(stderr, "realtime_drop: step at t = %.4f s failed: %s\n", sim.time_s(),
                 status_name(failed.status));
    return 3;
  }
  if (!o.record_path.empty()) {
    std::string text;
    if (!recorded_case(c, step_s, sim.step_count(), flown, channels, text, error) ||
        !host::OutputSet::write(record_staged, text, error) || !outputs.commit(error)) {
      std::fprintf(stderr, "realtime_drop: --record: %s\n", error.c_str());
      return 4;
    }
    std::printf("recorded %llu steps, %zu command rows to %s\n",
                static_cast<unsigned long long>(sim.step_count()), flown.size(),
                o.record_path.c_str());
  }
  return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 4;
}
