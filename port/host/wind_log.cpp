#include "chutedyn/port/host/wind_log.hpp"

#include "chutedyn/port/host/text_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>

namespace chutedyn::port::host {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ','))
    cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// strtod's numbers but hexadecimal ("0x5"): nan and inf stay (a sensor can
// record them).
bool number(const std::string& cell, double& out) {
  if (cell.empty() || cell.find_first_of("xX") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(cell.c_str(), &end);
  return *end == '\0' && errno != ERANGE;
}

}  // namespace

bool parse_wind_log(const std::string& text, WindLog& out) {
  out = WindLog{};
  std::istringstream in(text);
  std::string line;
  std::size_t number_of_line = 0, columns = 0;
  std::uint64_t last_us = 0;
  bool have_last = false;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (columns == 0) {
      std::string compact;
      for (const std::string& c : cells)
        compact += (compact.empty() ? "" : ",") + c;
      if (compact == "t,vx,vy,vz") {
        columns = 4;
      } else if (compact == "t,vx,vy,vz,valid") {
        columns = 5;
      } else {
        out.problems.push_back({number_of_line, "expected the header t,vx,vy,vz[,valid]"});
        return false;
      }
      continue;
    }
    if (cells.size() != columns) {
      out.problems.push_back(
          {number_of_line, "expected " + std::to_string(columns) + " comma-separated values"});
      continue;
    }
    double v[5] = {0, 0, 0, 0, 1};
    bool ok = true;
    for (std::size_t i = 0; i < columns && ok; ++i)
      ok = number(cells[i], v[i]);
    if (!ok) {
      out.problems.push_back({number_of_line, "not a number"});
      continue;
    }
    if (!(std::isfinite(v[0]) && v[0] >= 0 && v[0] <= kMaxLogTime_s)) {
      out.problems.push_back({number_of_line, "time must be finite, >= 0 and <= 1e9 s"});
      continue;
    }
    // Samples are timestamped in whole microseconds: two times that round
    // to the same one (1e-7 and 2e-7 s) are not in order.
    const auto us = static_cast<std::uint64_t>(std::llround(v[0] * 1e6));
    if (have_last && !(us > last_us)) {
      out.problems.push_back(
          {number_of_line, "time must increase from line to line by at least 1 microsecond"});
      continue;
    }
    if (columns == 5 && v[4] != 0 && v[4] != 1) {
      out.problems.push_back({number_of_line, "valid must be 0 or 1"});
      continue;
    }
    last_us = us;
    have_last = true;
    chutedyn_wind_sample s{};
    s.timestamp_us = us;
    for (int k = 0; k < 3; ++k)
      s.velocity_earth_m_s[k] = static_cast<float>(v[k + 1]);
    s.valid = v[4] != 0 ? 1u : 0u;
    out.samples.push_back(s);
  }
  if (columns == 0) {
    out.problems.push_back({number_of_line, "empty log: expected the header t,vx,vy,vz[,valid]"});
    return false;
  }
  return true;
}

bool load_wind_log(const std::string& path, WindLog& out, std::string& error) {
  std::string text;
  if (!read_text_file(path, text, error)) return false;
  if (!parse_wind_log(text, out)) {
    error =
        path + ":" + std::to_string(out.problems.back().line) + ": " + out.problems.back().message;
    return false;
  }
  return true;
}

}  // namespace chutedyn::port::host
