#include "fixed_rate_loop.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

namespace chutedyn::realtime {
namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) {
  g_stop = 1;
}

constexpr std::int64_t kNsPerS = 1000000000;

std::int64_t to_ns(const timespec& t) {
  return static_cast<std::int64_t>(t.tv_sec) * kNsPerS + t.tv_nsec;
}
timespec from_ns(std::int64_t ns) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(ns / kNsPerS);
  t.tv_nsec = static_cast<long>(ns % kNsPerS);
  return t;
}
std::int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return to_ns(t);
}
std::uint32_t clamp_u32(std::int64_t ns) {
  if (ns < 0) return 0;
  return ns > 0xFFFFFFFFll ? 0xFFFFFFFFu : static_cast<std::uint32_t>(ns);
}

std::string try_realtime() {
  std::string note;
  sched_param sp{};
  sp.sched_priority = 50;
  if (sched_setscheduler(0, SCHED_FIFO, &sp) == 0) {
    note = "SCHED_FIFO priority 50";
  } else {
    note = std::string("SCHED_FIFO refused (") + std::strerror(errno) + ")";
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    note += ", memory locked";
  } else {
    note += std::string(", mlockall refused (") + std::strerror(errno) + ")";
  }
  return note;
}

double percentile(std::vector<std::uint32_t> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return static_cast<double>(v[std::min(i, v.size() - 1)]);
}

}  // namespace

LoopReport run_fixed_rate(const LoopOptions& options,
                          const std::function<bool(std::uint64_t frame)>& work) {
  LoopReport r;
  if (options.try_realtime) r.realtime_note = try_realtime();
  const auto period_ns = static_cast<std::int64_t>(1e9 / options.rate_hz + 0.5);
  const auto max_frames = static_cast<std::uint64_t>(options.duration_s * options.rate_hz + 0.5);
  r.work_ns.reserve(max_frames);
  r.late_ns.reserve(max_frames);

  g_stop = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the sleep returns EINTR at once
  struct sigaction old_int {
  }, old_term{};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  const std::int64_t start = now_ns() + period_ns;  // the first frame one period from now
  std::uint64_t slot = 0;                           // index of the deadline of the next frame
  while (r.frames < max_frames && g_stop == 0) {
    const std::int64_t deadline = start + static_cast<std::int64_t>(slot) * period_ns;
    const timespec due = from_ns(deadline);
    int rc = 0;
    do {
      rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &due, nullptr);
    } while (rc == EINTR && g_stop == 0);
    if (g_stop != 0) break;
    const std::int64_t woke = now_ns();
    const bool go_on = work(r.frames);
    const std::int64_t done = now_ns();
    r.late_ns.push_back(clamp_u32(woke - deadline));
    r.work_ns.push_back(clamp_u32(done - woke));
    ++r.frames;
    ++slot;
    const std::int64_t next = start + static_cast<std::int64_t>(slot) * period_ns;
    if (done > next) {
      ++r.deadline_misses;
      const auto behind = static_cast<std::uint64_t>((done - next) / period_ns);
      if (behind > kMaxBehindFrames) {
        slot += behind;
        r.skipped_frames += behind;
      }
    }
    if (!go_on) break;
  }
  r.interrupted = g_stop != 0;
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return r;
}

std::string format_report(const LoopReport& r, double rate_hz) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof line,
                "frames %llu at %.0f Hz (%.2f s)%s\ndeadline misses %llu, skipped frames %llu\n",
                static_cast<unsigned long long>(r.frames), rate_hz,
                static_cast<double>(r.frames) / rate_hz, r.interrupted ? ", stopped by signal" : "",
                static_cast<unsigned long long>(r.deadline_misses),
                static_cast<unsigned long long>(r.skipped_frames));
  out += line;
  if (!r.realtime_note.empty()) out += "scheduling: " + r.realtime_note + "\n";
  const auto series = [&](const char* name, const std::vector<std::uint32_t>& v) {
    std::snprintf(line, sizeof line,
                  "%-12s min %8.1f  median %8.1f  p99 %8.1f  p99.9 %8.1f  max %8.1f us\n", name,
                  percentile(v, 0) / 1e3, percentile(v, 0.5) / 1e3, percentile(v, 0.99) / 1e3,
                  percentile(v, 0.999) / 1e3, percentile(v, 1) / 1e3);
    out += line;
  };
  series("step time", r.work_ns);
  series("wake-up late", r.late_ns);
  // Histogram of the step (work) time.
  const double edges_us[] = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 1e30};
  std::uint64_t counts[11] = {};
  for (std::uint32_t ns : r.work_ns) {
    const double us = ns / 1e3;
    int b = 0;
    while (us >= edges_us[b])
      ++b;
    ++counts[b];
  }
  out += "step-time histogram (us):\n";
  double lower = 0;
  for (int b = 0; b < 11; ++b) {
    if (b < 10) {
      std::snprintf(line, sizeof line, "  [%6.0f, %6.0f) %10llu\n", lower, edges_us[b],
                    static_cast<unsigned long long>(counts[b]));
    } else {
      std::snprintf(line, sizeof line, "  [%6.0f,    inf) %10llu\n", lower,
                    static_cast<unsigned long long>(counts[b]));
    }
    out += line;
    lower = edges_us[b];
  }
  return out;
}

}  // namespace chutedyn::realtime
