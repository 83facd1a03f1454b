// Sensor in the loop: the flat circular drop fed by a wind sensor through the
// port layer, twice:
//   1. a recorded wind log replayed (examples/cases/wind-log-dropout.csv),
//   2. the same wind as a stream of NMEA 0183 MWV bytes at 4800 baud, as an
//      ultrasonic anemometer sends it, with a corrupt, a truncated and an
//      over-long sentence and a 3 s silence put in.
// It prints every change of the sensor's health as it happens and the
// counters at the end; with --plot PREFIX it draws the wind the simulator
// used against the sensor's readings.
//
//   sensor_in_the_loop [LOG.csv] [--plot PREFIX]
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "chutedyn/chutedyn.hpp"
#include "chutedyn/port/host/wind_log.hpp"
#include "chutedyn/port/nmea_mwv.h"
#include "chutedyn/port/sensor_wind.hpp"
#include "chutedyn/port/wind_log_replay.hpp"

namespace {

using namespace chutedyn;
using S = double;
using Wind = port::SensorWind<S, SteadyWind<S>>;

constexpr S kStep = 0.01;
constexpr int kSteps = 4000;  // 40 s

std::string flag_names(std::uint32_t flags) {
  std::string s;
  for (int b = 16; b < 32; ++b) {
    const std::uint32_t bit = 1u << b;
    if ((flags & bit) == 0u) continue;
    if (!s.empty()) s += ", ";
    s += port::sensor_flag::name(bit);
  }
  return s.empty() ? "healthy" : s;
}

struct Trace {
  std::vector<double> t, wind_east;
};

// Steps the drop; prints each change of the wind-sensor flags.
bool fly(Simulator<S, Wind>& sim, const char* label, Trace& trace,
         const std::function<void(int)>& before_step) {
  std::uint32_t shown = 0xffffffffu;
  for (int i = 0; i < kSteps; ++i) {
    before_step(i);
    const StepResult<S> r = sim.step();
    if (!r.ok()) {
      std::printf("%s: step %d failed: %s\n", label, i, status_name(r.status));
      return false;
    }
    const std::uint32_t f =
        r.flags & (port::sensor_flag::fault_mask | port::sensor_flag::degraded_mask);
    if (f != shown) {
      std::printf("  t = %6.2f s  %s\n", static_cast<double>(i) * kStep, flag_names(f).c_str());
      shown = f;
    }
    const S t = sim.time_s();
    trace.t.push_back(t);
    trace.wind_east.push_back(sim.wind()(t, Vector3<S>::Zero()).y());
  }
  return true;
}

void print_health(const port::SensorWindHealth& h) {
  std::printf(
      "  health: accepted %u, no sample %u, invalid %u, not finite %u, too large %u, rate %u, "
      "time regressed %u; stale %u steps, holding %u steps, fallback %u steps\n",
      h.samples_accepted, h.no_sample, h.invalid, h.not_finite, h.too_large, h.rate_exceeded,
      h.time_regressed, h.stale_steps, h.holding_steps, h.fallback_steps);
}

std::string sentence(const char* body) {
  unsigned x = 0;
  for (const char* p = body; *p != '\0'; ++p)
    x ^= static_cast<unsigned char>(*p);
  char out[96];
  std::snprintf(out, sizeof out, "$%s*%02X\r\n", body, x);
  return out;
}

// MWV (true wind, heading north) for an Earth-axes air velocity.
std::string mwv_for(double vx, double vy) {
  const double speed_kn = std::hypot(vx, vy) * 3600.0 / 1852.0;
  double from_deg = std::atan2(-vy, -vx) * 180.0 / kPi<double>;
  if (from_deg < 0) from_deg += 360.0;
  if (from_deg >= 359.95) from_deg = 0.0;
  char body[64];
  std::snprintf(body, sizeof body, "WIMWV,%05.1f,T,%05.2f,N,A", from_deg, speed_kn);
  return sentence(body);
}

bool plot(const std::string& prefix, const port::host::WindLog& log, const Trace& a,
          const Trace& b) {
  std::string script = "$log << EOD\n";
  char buf[96];
  for (const chutedyn_wind_sample& s : log.samples) {
    if (!std::isfinite(s.velocity_earth_m_s[1]) || std::abs(s.velocity_earth_m_s[1]) > 50) continue;
    std::snprintf(buf, sizeof buf, "%.3f %.4f\n", static_cast<double>(s.timestamp_us) * 1e-6,
                  static_cast<double>(s.velocity_earth_m_s[1]));
    script += buf;
  }
  script += "EOD\n";
  for (int k = 0; k < 2; ++k) {
    const Trace& t = k == 0 ? a : b;
    script += k == 0 ? "$replay << EOD\n" : "$nmea << EOD\n";
    for (size_t i = 0; i < t.t.size(); i += 5) {
      std::snprintf(buf, sizeof buf, "%.3f %.4f\n", t.t[i], t.wind_east[i]);
      script += buf;
    }
    script += "EOD\n";
  }
  script += "set terminal pngcairo size 960,540 font 'Sans,11'\nset grid\n";
  script += "set output '" + prefix + "-wind.png'\n";
  script +=
      "set title 'Sensor in the loop: east wind used by the simulator'\n"
      "set xlabel 'time (s)'\nset ylabel 'east wind (m/s)'\nset yrange [-1:9]\n"
      "plot $log using 1:2 with points pt 7 ps 0.4 title 'logged samples', "
      "$replay using 1:2 with lines lw 2 title 'log replay (fallback: 4 m/s forecast)', "
      "$nmea using 1:2 with lines lw 1 title 'NMEA stream'\nset output\n";
  FILE* gp = popen("gnuplot", "w");
  if (gp == nullptr) return false;
  std::fwrite(script.data(), 1, script.size(), gp);
  const int status = pclose(gp);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string log_path = CHUTEDYN_SOURCE_DIR "/examples/cases/wind-log-dropout.csv";
  std::string plot_prefix;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--plot") == 0 && i + 1 < argc) {
      plot_prefix = argv[++i];
    } else if (argv[i][0] != '-') {
      log_path = argv[i];
    } else {
      std::fprintf(stderr, "usage: sensor_in_the_loop [LOG.csv] [--plot PREFIX]\n");
      return 2;
    }
  }
  host::Case c;
  std::string error;
  if (!host::load_case(CHUTEDYN_SOURCE_DIR "/examples/cases/flat-circular-still-air.json", c,
                       error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  AeroTableData<S> table;
  if (host::make_table<S>(c, table) != Status::ok) return 2;
  const Parameters<S> params = host::make_parameters<S>(c);
  const InitialState<S> initial = host::make_initial_state<S>(c);

  port::SensorWindConfig<S> config;  // linear interpolation, 75 m/s, 100 m/s^2
  config.stale_timeout_s = 0.5;
  config.hold_time_s = 1.5;
  const SteadyWind<S> forecast{Vector3<S>(0, 4, 0)};  // the fallback: the forecast wind

  // 1. Recorded log.
  port::host::WindLog log;
  if (!port::host::load_wind_log(log_path, log, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  std::printf("1. wind log %s: %zu samples\n", log_path.c_str(), log.samples.size());
  for (const port::host::WindLogProblem& p : log.problems)
    std::printf("  line %zu skipped: %s\n", p.line, p.message.c_str());
  port::WindLogReplay replay(log.samples.data(), log.samples.size());
  Simulator<S, Wind> sim;
  Status s = sim.init(params, table, initial, kStep, Wind(replay.hook(), config, forecast));
  if (s != Status::ok) {
    std::fprintf(stderr, "init: %s\n", status_name(s));
    return 3;
  }
  Trace replayed, streamed;
  if (!fly(sim, "log replay", replayed, [](int) {})) return 3;
  print_health(sim.wind().health());
  std::printf("  landed 40 s later at x1 = %.1f m, y1 = %.1f m\n", sim.state()(state::x1),
              sim.state()(state::y1));

  // 2. The same wind as NMEA bytes through a 4800 baud UART (480 bytes/s).
  std::deque<std::uint8_t> uart;
  std::size_t next_sample = 0;
  const auto queue = [&](const std::string& text) {
    for (char ch : text)
      uart.push_back(static_cast<std::uint8_t>(ch));
  };
  chutedyn_nmea_wind_sensor nmea;
  chutedyn_nmea_wind_sensor_init(&nmea, 0.0f);
  s = sim.init(params, table, initial, kStep,
               Wind(chutedyn_nmea_wind_sensor_hook(&nmea), config, forecast));
  if (s != Status::ok) return 3;
  std::printf("2. NMEA 0183 MWV at 4800 baud, same wind\n");
  const auto before_step = [&](int i) {
    const double t = static_cast<double>(i) * kStep;
    const std::uint64_t now_us = static_cast<std::uint64_t>(i) * 10000u;
    // The anemometer sends each logged sample when it was taken.
    while (next_sample < log.samples.size() &&
           static_cast<double>(log.samples[next_sample].timestamp_us) * 1e-6 <= t) {
      const chutedyn_wind_sample& ls = log.samples[next_sample++];
      const double ts = static_cast<double>(ls.timestamp_us) * 1e-6;
      if (ts >= 30.0 && ts < 33.0) continue;  // the anemometer goes silent
      const double vx = static_cast<double>(ls.velocity_earth_m_s[0]);
      const double vy = static_cast<double>(ls.velocity_earth_m_s[1]);
      if (!std::isfinite(vx + vy) || ls.valid == 0 || std::abs(vy) > 50) continue;
      std::string line = mwv_for(vx, vy);
      if (std::abs(ts - 6.0) < 1e-6) line[9] = line[9] == '1' ? '2' : '1';  // corrupted on the wire
      if (std::abs(ts - 12.0) < 1e-6) line = line.substr(0, 14);            // cut short
      if (std::abs(ts - 20.0) < 1e-6) line = "$WIMWV," + std::string(90, '9') + "\r\n";
      queue(line);
    }
    // 4.8 bytes per 10 ms step.
    std::uint8_t chunk[8];
    std::size_t n = 0;
    const std::size_t budget = (i % 5 == 4) ? 4 : 5;
    while (n < budget && !uart.empty()) {
      chunk[n++] = uart.front();
      uart.pop_front();
    }
    chutedyn_nmea_wind_sensor_feed(&nmea, chunk, n, now_us);
  };
  if (!fly(sim, "NMEA stream", streamed, before_step)) return 3;
  print_health(sim.wind().health());
  const chutedyn_nmea_counters& pc = nmea.parser.counters;
  std::printf(
      "  parser: %u MWV, %u bad checksum, %u truncated, %u too long, %u malformed, %u other\n",
      pc.mwv, pc.bad_checksum, pc.truncated, pc.too_long, pc.malformed, pc.other);
  std::printf("  landed 40 s later at x1 = %.1f m, y1 = %.1f m\n", sim.state()(state::x1),
              sim.state()(state::y1));
  if (!plot_prefix.empty()) {
    if (!plot(plot_prefix, log, replayed, streamed)) {
      std::fprintf(stderr, "gnuplot failed\n");
      return 4;
    }
    std::printf("plot: %s-wind.png\n", plot_prefix.c_str());
  }
  return 0;
}
