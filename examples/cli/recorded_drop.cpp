#include "recorded_drop.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "chutedyn/port/host/text_file.hpp"
#include "formatted.hpp"
#include "limits.hpp"
#include "run_case.hpp"

namespace chutedyn::host {
namespace {

const char* const kColumns[16] = {"t",   "x1",       "y1",      "z1",        "u",     "v",
                                  "w",   "p",        "q",       "r",         "theta", "phi",
                                  "psi", "attitude", "alpha_c", "airspeed_c"};

std::string trimmed(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t'))
    ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r'))
    --b;
  return s.substr(a, b - a);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trimmed(line.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// A whole cell as a finite number (strtod's syntax, nothing after it).
bool finite_number(const std::string& cell, double& v) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && errno != ERANGE && std::isfinite(v);
}

}  // namespace

int section7_column(const std::string& name) {
  for (int i = 0; i < 16; ++i)
    if (name == kColumns[i]) return i;
  return -1;
}

bool is_wrapped_angle(int column) {
  return column >= 10 && column <= 12;
}

bool parse_recorded_drop(const std::string& text, const std::string& path, RecordedDrop& out,
                         std::string& error) {
  out = RecordedDrop{};
  std::size_t line_start = 0, line_number = 0;
  int t_index = -1;
  std::vector<int> place;  // for each CSV cell: its index in out.columns, or -1 for t
  std::size_t width = 0;
  while (line_start < text.size()) {
    std::size_t end = text.find('\n', line_start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(line_start, end - line_start);
    line_start = end + 1;
    ++line_number;
    const std::string where = path + ":" + std::to_string(line_number);
    if (trimmed(line).empty()) continue;
    const std::vector<std::string> row = cells(line);
    if (line_number == 1) {
      width = row.size();
      for (std::size_t i = 0; i < row.size(); ++i) {
        const int c = section7_column(row[i]);
        if (c < 0) {
          error = where + ": column '" + row[i] +
                  "' is not one of MODEL.md section 7's (t,x1,y1,z1,u,v,w,p,q,r,theta,phi,psi,"
                  "attitude,alpha_c,airspeed_c)";
          return false;
        }
        for (std::size_t j = 0; j < i; ++j)
          if (row[j] == row[i]) {
            error = where + ": column '" + row[i] + "' is given twice";
            return false;
          }
        if (c == 0) {
          t_index = static_cast<int>(i);
          place.push_back(-1);
        } else {
          place.push_back(static_cast<int>(out.columns.size()));
          out.columns.push_back(row[i]);
          out.column_index.push_back(c);
        }
      }
      if (t_index < 0) {
        error = where + ": no column t (the case's time, s)";
        return false;
      }
      if (out.columns.empty()) {
        error = where + ": no recorded column besides t";
        return false;
      }
      continue;
    }
    if (row.size() != width) {
      error = where + ": " + std::to_string(row.size()) + " cells, the header has " +
              std::to_string(width);
      return false;
    }
    if (static_cast<double>(out.t.size()) + 1 > kMaxOutputRows) {
      error = where + ": more than " + formatted("%.0f", kMaxOutputRows) + " rows";
      return false;
    }
    std::vector<double> values(out.columns.size(), std::numeric_limits<double>::quiet_NaN());
    double t = 0;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string name = place[i] < 0 ? "t" : out.columns[static_cast<std::size_t>(place[i])];
      double v = 0;
      if (row[i].empty()) {
        if (place[i] < 0) {
          error = where + ": t is empty (every row needs its time)";
          return false;
        }
        continue;  // a missing value
      }
      if (!finite_number(row[i], v)) {
        error = where + ": column " + name + ": '" + row[i] + "' is not a finite number";
        return false;
      }
      if (place[i] < 0)
        t = v;
      else
        values[static_cast<std::size_t>(place[i])] = v;
    }
    if (t < 0) {
      error = where + ": t = " + formatted("%g", t) + " s is before the drop's start (t = 0)";
      return false;
    }
    if (!out.t.empty() && !(t > out.t.back())) {
      error = where + ": t = " + formatted("%.17g", t) +
              (t == out.t.back() ? " s repeats the row before" : " s is before the row before") +
              " (rows must be sorted by time, each time once)";
      return false;
    }
    for (const double v : values)
      if (!std::isnan(v)) ++out.count;
    out.t.push_back(t);
    out.values.push_back(std::move(values));
  }
  if (out.columns.empty() && error.empty()) {
    error = path + ": no header";
    return false;
  }
  if (out.count == 0) {
    error = path + ": no recorded value";
    return false;
  }
  return true;
}

bool load_recorded_drop(const std::string& path, RecordedDrop& out, std::string& error) {
  std::string text;
  return port::host::read_text_file(path, text, error) &&
         parse_recorded_drop(text, path, out, error);
}

}  // namespace chutedyn::host
