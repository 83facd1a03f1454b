#include "csv_diff.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "decimal.hpp"
#include "run_case.hpp"

namespace chutedyn::host {
namespace {

struct Table {
  std::string header;
  std::vector<std::vector<double>> rows;
  std::string error;
};

Table parse(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (t.header.empty()) {
      t.header = line;
      continue;
    }
    std::vector<double> row;
    const char* p = line.c_str();
    while (true) {
      double v = 0;
      const char* end = parse_decimal(p, v);
      if (end == nullptr) {
        t.error = "line " + std::to_string(number) + ": not a finite decimal number";
        return t;
      }
      row.push_back(v);
      if (*end == '\0') break;
      if (*end != ',') {
        t.error = "line " + std::to_string(number) + ": expected ','";
        return t;
      }
      p = end + 1;
    }
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace

CsvDiffResult diff_csv(const std::string& a_text, const std::string& b_text,
                       const CsvTolerances& tol) {
  CsvDiffResult r;
  const Table a = parse(a_text), b = parse(b_text);
  if (!a.error.empty() || !b.error.empty()) {
    r.report = !a.error.empty() ? "first file: " + a.error : "second file: " + b.error;
    return r;
  }
  // The 16 columns, then the control channels' a_<name> columns, if any.
  const std::string base = kCsvHeader;
  const auto has_base = [&](const std::string& h) {
    return h.compare(0, base.size(), base) == 0 &&
           (h.size() == base.size() || h.compare(base.size(), 3, ",a_") == 0);
  };
  if (!has_base(a.header) || !has_base(b.header)) {
    r.report = "both files need the header " + base + " (then any a_<channel> columns)";
    return r;
  }
  if (a.header != b.header) {
    r.report = "the files have different control columns: " + a.header.substr(base.size()) +
               " and " + b.header.substr(base.size());
    return r;
  }
  std::size_t columns = 16;
  for (std::size_t i = base.size(); i < a.header.size(); ++i)
    columns += a.header[i] == ',' ? 1 : 0;
  if (a.rows.size() != b.rows.size()) {
    r.report = "different numbers of rows: " + std::to_string(a.rows.size()) + " and " +
               std::to_string(b.rows.size());
    return r;
  }
  // Column order of kCsvHeader: t,x1,y1,z1,u,v,w,p,q,r,theta,phi,psi,attitude,alpha_c,airspeed_c
  const char* names[16] = {"t", "x1", "y1",    "z1",  "u",   "v",        "w",       "p",
                           "q", "r",  "theta", "phi", "psi", "attitude", "alpha_c", "airspeed_c"};
  const double limit[16] = {1e-9,
                            tol.position_m,
                            tol.position_m,
                            tol.position_m,
                            tol.velocity_m_s,
                            tol.velocity_m_s,
                            tol.velocity_m_s,
                            tol.rate_deg_s,
                            tol.rate_deg_s,
                            tol.rate_deg_s,
                            tol.angle_deg,
                            tol.angle_deg,
                            tol.angle_deg,
                            tol.angle_deg,
                            tol.angle_deg,
                            tol.velocity_m_s};
  double worst[16] = {};
  double worst_t[16] = {};
  double worst_control = 0, worst_control_t = 0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    if (a.rows[i].size() != columns || b.rows[i].size() != columns) {
      r.report =
          "row " + std::to_string(i + 1) + ": expected " + std::to_string(columns) + " values";
      return r;
    }
    for (std::size_t c = 16; c < columns; ++c) {
      const double d = std::abs(a.rows[i][c] - b.rows[i][c]);
      if (!(d <= worst_control)) {
        worst_control = std::isnan(d) ? HUGE_VAL : d;
        worst_control_t = a.rows[i][0];
      }
    }
    for (int c = 0; c < 16; ++c) {
      const double d =
          std::abs(a.rows[i][static_cast<std::size_t>(c)] - b.rows[i][static_cast<std::size_t>(c)]);
      if (!(d <= worst[c])) {  // also catches NaN
        worst[c] = std::isnan(d) ? HUGE_VAL : d;
        worst_t[c] = a.rows[i][0];
      }
    }
  }
  if (worst[0] > limit[0]) {
    r.report = "the rows are at different times";
    return r;
  }
  r.comparable = true;
  r.within = true;
  char buf[160];
  for (int c = 1; c < 16; ++c) {
    const bool ok = worst[c] <= limit[c];
    r.within = r.within && ok;
    std::snprintf(buf, sizeof buf, "%-10s worst %.3g (at t = %g s), tolerance %.3g%s\n", names[c],
                  worst[c], worst_t[c], limit[c], ok ? "" : "  EXCEEDED");
    r.report += buf;
  }
  if (columns > 16) {
    const bool ok = worst_control <= tol.control_position;
    r.within = r.within && ok;
    std::snprintf(buf, sizeof buf, "%-10s worst %.3g (at t = %g s), tolerance %.3g%s\n", "a_*",
                  worst_control, worst_control_t, tol.control_position, ok ? "" : "  EXCEEDED");
    r.report += buf;
  }
  return r;
}

}  // namespace chutedyn::host
