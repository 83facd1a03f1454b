// The flat circular drop in real time: one step per frame of a fixed-rate
// loop against the monotonic clock (100 Hz by default, 1 kHz with
// --rate 1000; the step is 1/rate, so simulated time is wall-clock time).
// The wind enters each step as a sample, as from a sensor or a trainer's
// weather model (here: the case's wind evaluated at the canopy). With
// --send the same loop sends each frame's state as a UDP datagram
// (trainer_frame.hpp) to a trainer; trainer_receiver prints them.
//
//   realtime_drop [--case FILE] [--rate HZ] [--duration S] [--send [HOST:]PORT]
//                 [--realtime] [--quiet]
// Prints the state once per simulated second, and at the end the deadline
// misses and the step-time histogram. Ctrl-C stops it cleanly (with the
// report). Exit 0; 2 on a bad option or case; 3 if a step fails.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "case_file.hpp"
#include "chutedyn/chutedyn.hpp"
#include "fixed_rate_loop.hpp"
#include "trainer_frame.hpp"

namespace {

using namespace chutedyn;
using S = double;

struct Options {
  std::string case_path =
      std::string(CHUTEDYN_SOURCE_DIR) + "/examples/cases/flat-circular-still-air.json";
  double rate_hz = 100;
  double duration_s = -1;  // default: the case's duration
  bool send = false;
  std::string host = "127.0.0.1";
  int port = 49500;
  bool realtime = false;
  bool quiet = false;
};

int usage(const char* why) {
  std::fprintf(stderr,
               "realtime_drop: %s\nusage: realtime_drop [--case FILE] [--rate HZ] [--duration S] "
               "[--send [HOST:]PORT] [--realtime] [--quiet]\n",
               why);
  return 2;
}

bool parse(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        error = std::string(name) + " needs a value";
        return nullptr;
      }
      return argv[++i];
    };
    if (a == "--case") {
      const char* v = value("--case");
      if (v == nullptr) return false;
      o.case_path = v;
    } else if (a == "--rate") {
      const char* v = value("--rate");
      if (v == nullptr) return false;
      o.rate_hz = std::atof(v);
      if (!(o.rate_hz >= 1 && o.rate_hz <= 10000)) {
        error = "--rate must be 1..10000 Hz";
        return false;
      }
    } else if (a == "--duration") {
      const char* v = value("--duration");
      if (v == nullptr) return false;
      o.duration_s = std::atof(v);
      if (!(o.duration_s > 0)) {
        error = "--duration must be > 0";
        return false;
      }
    } else if (a == "--send") {
      const char* v = value("--send");
      if (v == nullptr) return false;
      o.send = true;
      std::string s = v;
      const auto colon = s.rfind(':');
      if (colon != std::string::npos) {
        o.host = s.substr(0, colon);
        s = s.substr(colon + 1);
      }
      o.port = std::atoi(s.c_str());
      if (o.port <= 0 || o.port > 65535) {
        error = "--send: port must be 1..65535";
        return false;
      }
    } else if (a == "--realtime") {
      o.realtime = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      error = "unknown option " + a;
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string error;
  if (!parse(argc, argv, o, error)) return usage(error.c_str());
  host::Case c;
  if (!host::load_case(o.case_path, c, error)) {
    std::fprintf(stderr, "realtime_drop: %s\n", error.c_str());
    return 2;
  }
  const double duration = o.duration_s > 0 ? o.duration_s : c.duration;
  const S step_s = S(1) / S(o.rate_hz);

  // The weather: the case's wind, sampled once per frame.
  WindMix<S> weather;
  host::CaseAero<S> aero;  // the table or the grid (viewed by the simulator: outlives it)
  Status st = host::make_wind<S>(c, weather);
  if (st == Status::ok) st = aero.make(c);
  // Any case: the table or the grid, every option of the parameters.
  Simulator<S, InputWind<S>, AttitudeForm::euler, Abm4, SelectableModel> sim;
  InputWind<S> input(WindInputMode::ramp);
  const InitialState<S> x0 = host::make_initial_state<S>(c);
  std::uint32_t ignored = 0;
  input.set_sample(weather(S(0), Vector3<S>(x0.x1_m, x0.y1_m, x0.z1_m), ignored));
  if (st == Status::ok)
    st = aero.with([&](const auto& data) {
      return sim.init(host::make_parameters<S>(c), data, x0, step_s, input);
    });
  if (st != Status::ok) {
    std::fprintf(stderr, "realtime_drop: %s: %s\n", o.case_path.c_str(), status_name(st));
    return 2;
  }

  int sock = -1;
  sockaddr_in to{};
  if (o.send) {
    sock = socket(AF_INET, SOCK_DGRAM, 0);
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(o.port));
    if (sock < 0 || inet_pton(AF_INET, o.host.c_str(), &to.sin_addr) != 1) {
      std::fprintf(stderr, "realtime_drop: cannot send to %s:%d (IPv4 address expected)\n",
                   o.host.c_str(), o.port);
      return 2;
    }
  }

  std::printf("%s at %.0f Hz, step %.4g s, %.1f s%s\n", c.name.c_str(), o.rate_hz, step_s, duration,
              o.send ? (", sending to " + o.host + ":" + std::to_string(o.port)).c_str() : "");
  std::fflush(stdout);
  const auto frames_per_report = static_cast<std::uint64_t>(o.rate_hz + 0.5);
  StepResult<S> failed{};
  bool step_failed = false;
  std::uint64_t send_errors = 0;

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
    const StepResult<S> r = sim.step();
    if (!r.ok()) {
      failed = r;
      step_failed = true;
      return false;
    }
    const Telemetry<S> tm = sim.telemetry();
    if (o.send) {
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
      const auto bytes = trainer::encode(f);
      // Never block the loop: a full socket buffer drops the frame.
      if (sendto(sock, bytes.data(), bytes.size(), MSG_DONTWAIT,
                 reinterpret_cast<const sockaddr*>(&to), sizeof to) < 0)
        ++send_errors;
    }
    if (!o.quiet && (frame + 1) % frames_per_report == 0) {
      std::printf("t %6.2f s  z1 %8.2f m  x1 %7.2f m  attitude %5.1f deg  airspeed %5.2f m/s\n",
                  tm.time_s, tm.state[state::z1], tm.state[state::x1],
                  tm.attitude_rad * 180.0 / kPi<double>, tm.airspeed_c_m_s);
      std::fflush(stdout);
    }
    return true;
  });
  if (sock >= 0) close(sock);

  std::printf("%s", realtime::format_report(report, o.rate_hz).c_str());
  if (o.send)
    std::printf("datagrams sent %llu, send errors %llu\n",
                static_cast<unsigned long long>(report.frames - send_errors),
                static_cast<unsigned long long>(send_errors));
  if (step_failed) {
    std::fprintf(stderr, "realtime_drop: step at t = %.4f s failed: %s\n", sim.time_s(),
                 status_name(failed.status));
    return 3;
  }
  return 0;
}
