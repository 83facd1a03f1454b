// A wind sensor that replays recorded samples (a wind log), for
// sensor-in-the-loop runs and tests. The samples live in the caller's storage
// (an array, or a host vector loaded by chutedyn::port::host::load_wind_log);
// reading never allocates.
//
// read(now_us) returns the latest sample whose timestamp is at or before
// now_us (NO_DATA before the first one), so a gap in the log looks like a
// sensor that stopped sending: the adapter sees repeats and goes stale.
#ifndef CHUTEDYN_PORT_WIND_LOG_REPLAY_HPP
#define CHUTEDYN_PORT_WIND_LOG_REPLAY_HPP

#include <cstddef>
#include <cstdint>

#include "chutedyn/port/wind_sensor.h"

namespace chutedyn::port {

class WindLogReplay {
 public:
  // samples must be in increasing timestamp order and outlive the replay.
  WindLogReplay(const chutedyn_wind_sample* samples, std::size_t count)
      : samples_(samples), count_(count) {}

  // The hook for SensorWind; it points at this object, which must not move.
  chutedyn_wind_sensor hook() { return chutedyn_wind_sensor{this, &read, &rewind}; }

  std::size_t position() const { return next_; }

 private:
  static chutedyn_wind_read_result read(void* context, std::uint64_t now_us,
                                        chutedyn_wind_sample* sample) {
    WindLogReplay& self = *static_cast<WindLogReplay*>(context);
    // Forward only: the simulator's time only grows between rewinds.
    while (self.next_ < self.count_ && self.samples_[self.next_].timestamp_us <= now_us)
      ++self.next_;
    if (self.next_ == 0) return CHUTEDYN_WIND_READ_NO_DATA;
    *sample = self.samples_[self.next_ - 1];
    return CHUTEDYN_WIND_READ_OK;
  }
  static void rewind(void* context) { static_cast<WindLogReplay*>(context)->next_ = 0; }

  const chutedyn_wind_sample* samples_;
  std::size_t count_;
  std::size_t next_ = 0;
};

}  // namespace chutedyn::port

#endif  // CHUTEDYN_PORT_WIND_LOG_REPLAY_HPP
