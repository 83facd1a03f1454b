// A fixed-rate loop against the monotonic clock, as a flight computer or a
// trainer runs one: frame k is due at start + k * period (absolute
// deadlines, clock_nanosleep with TIMER_ABSTIME), so a late frame does not
// shift the ones after it. Per frame it records how late the loop woke up
// and how long the work took; a frame whose work ends after the next
// deadline is a deadline miss. If the loop falls more than
// kMaxBehindFrames behind, it skips the missed deadlines (counted) instead
// of running a burst to catch up. SIGINT (Ctrl-C) and SIGTERM stop it
// cleanly after the current frame. Linux/POSIX host code.
#ifndef CHUTEDYN_EXAMPLES_FIXED_RATE_LOOP_HPP
#define CHUTEDYN_EXAMPLES_FIXED_RATE_LOOP_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace chutedyn::realtime {

struct LoopOptions {
  double rate_hz = 100;
  double duration_s = 40;     // wall-clock run time (the loop also stops when work returns false)
  bool try_realtime = false;  // SCHED_FIFO priority and mlockall, if permitted
};

struct LoopReport {
  std::uint64_t frames = 0;
  std::uint64_t deadline_misses = 0;   // work finished after the next deadline
  std::uint64_t skipped_frames = 0;    // deadlines dropped after falling far behind
  bool interrupted = false;            // stopped by SIGINT/SIGTERM
  std::string realtime_note;           // what --realtime achieved
  std::vector<std::uint32_t> work_ns;  // per frame: time of the work
  std::vector<std::uint32_t> late_ns;  // per frame: wake-up after the deadline
};

inline constexpr std::uint64_t kMaxBehindFrames = 10;

// Runs work(frame) once per period until the duration is over, work returns
// false or a signal arrives. The vectors are reserved before the first
// frame (no allocation in the loop).
LoopReport run_fixed_rate(const LoopOptions& options,
                          const std::function<bool(std::uint64_t frame)>& work);

// The report as text: counts, min/median/p99/p99.9/max of both series, and
// a histogram of the work time (log-spaced bins).
std::string format_report(const LoopReport& r, double rate_hz);

}  // namespace chutedyn::realtime

#endif  // CHUTEDYN_EXAMPLES_FIXED_RATE_LOOP_HPP
