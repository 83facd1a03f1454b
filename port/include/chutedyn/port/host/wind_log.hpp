// Reading a recorded wind log (host backend; uses the heap and iostreams,
// once, at load time).
//
// Format: CSV with the header `t,vx,vy,vz` or `t,vx,vy,vz,valid`; t in s on
// the simulation's clock (0 to kMaxLogTime_s, increasing by at least the
// microsecond the samples are timestamped in), air velocity in Earth
// axes in m/s, valid 1 or 0 (default 1). Blank lines and lines starting with
// '#' are skipped; CRLF is accepted. nan and inf are accepted as values (a
// sensor can record them; the adapter rejects them in flight); hexadecimal
// numbers are not. Every other bad line is skipped and reported with its
// line number. load_wind_log reads the file through read_text_file
// (text_file.hpp): its size limit and checks.
#ifndef CHUTEDYN_PORT_HOST_WIND_LOG_HPP
#define CHUTEDYN_PORT_HOST_WIND_LOG_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "chutedyn/port/wind_sensor.h"

namespace chutedyn::port::host {

// The latest time a log may hold (32 years; the microsecond timestamps of
// 9.3e12 s would overflow their conversion).
inline constexpr double kMaxLogTime_s = 1e9;

struct WindLogProblem {
  std::size_t line = 0;  // 1-based
  std::string message;
};

struct WindLog {
  std::vector<chutedyn_wind_sample> samples;
  std::vector<WindLogProblem> problems;  // skipped lines
};

// Parses text; name is used in messages. Returns false (and one problem)
// only if there is no valid header; bad data lines are problems, skipped.
bool parse_wind_log(const std::string& text, WindLog& out);

// Reads and parses a file; error is set if it cannot be read or has no header.
bool load_wind_log(const std::string& path, WindLog& out, std::string& error);

}  // namespace chutedyn::port::host

#endif  // CHUTEDYN_PORT_HOST_WIND_LOG_HPP
