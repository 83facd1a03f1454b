// libFuzzer: any bytes as a drop CSV for `chutedyn diff` and as a recorded
// wind log. A CSV compared with itself is either not comparable (with a
// report saying why) or within any tolerance; compared with the reference
// drop's CSV it gives a report either way. A wind log's samples are in
// time order, strictly increasing, within its documented range, and each
// skipped line has a message. As a sounding (a case's wind.file): refused
// with a message naming wind.file, or read into a profile of finite,
// strictly increasing heights and speeds within the documented 200 m/s,
// which flies (fly_briefly's invariants). As identify's recorded drop:
// refused by name, or sorted times and section 7's columns.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "chutedyn/port/host/wind_log.hpp"
#include "csv_diff.hpp"
#include "fuzz_support.hpp"
#include "recorded_drop.hpp"

namespace {
const std::string& reference_csv() {
  static const std::string csv = [] {
    chutedyn::host::Case c = chutedyn::fuzz::reference_case();
    c.duration = 10 * c.output_interval;
    chutedyn::host::RunOutput out;
    std::string error;
    if (chutedyn::host::run_case(c, {}, out, error) != chutedyn::host::RunStatus::ok)
      chutedyn::fuzz::fail("the reference drop did not run");
    return chutedyn::host::format_csv(out, false);
  }();
  return csv;
}
// A folder with a case whose wind is the sounding s.csv beside it (the
// reference drop's table by its absolute path).
const std::string& sounding_folder() {
  static const std::string dir = [] {
    char name[] = "/tmp/csv_fuzz_XXXXXX";
    if (mkdtemp(name) == nullptr) chutedyn::fuzz::fail("cannot create a folder");
    const std::string d = name;
    const std::string json =
        R"({"name": "sounding", "canopy": {"nominal_diameter": 7.32, "inflated_diameter": 4.9776,)"
        R"( "apex_to_centroid": 1.2444, "mass": 8.0, "inertia_equatorial": 12.0,)"
        R"( "inertia_axial": 20.0, "aero_table": ")" CHUTEDYN_SOURCE_DIR
        R"(/examples/cases/aeroconical.csv"}, "payload": {"mass": 100.0, "distance": 4.5,)"
        R"( "drag_coefficient": 0.9, "reference_area": 0.25, "inertia_equatorial": 8.0,)"
        R"( "inertia_axial": 2.0}, "environment": {"origin_altitude": 300},)"
        R"( "initial": {"w": 7.0}, "wind": {"type": "sounding", "file": "s.csv",)"
        R"( "ground_elevation": 50}, "integration": {"step": 0.01, "duration": 0.4,)"
        R"( "output_interval": 0.01}})";
    std::FILE* f = std::fopen((d + "/case.json").c_str(), "wb");
    if (f == nullptr || std::fwrite(json.data(), 1, json.size(), f) != json.size())
      chutedyn::fuzz::fail("cannot write the case");
    std::fclose(f);
    return d;
  }();
  return dir;
}

void check_sounding(const std::string& text) {
  using namespace chutedyn;
  const std::string dir = sounding_folder();
  std::FILE* f = std::fopen((dir + "/s.csv").c_str(), "wb");
  if (f == nullptr || (!text.empty() && std::fwrite(text.data(), 1, text.size(), f) != text.size()))
    fuzz::fail("cannot write the sounding");
  std::fclose(f);
  host::Case c;
  std::string error;
  if (!host::load_case(dir + "/case.json", c, error)) {
    if (error.find("wind.file") == std::string::npos) fuzz::fail("a refusal not naming wind.file");
    return;
  }
  const auto& points = c.wind.sources.at(0).points;
  if (points.size() < 2 || points.size() > 64) fuzz::fail("a sounding of the wrong size");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    for (double v : p)
      if (!std::isfinite(v)) fuzz::fail("a sounding point not finite");
    if (i > 0 && !(p[0] > points[i - 1][0])) fuzz::fail("sounding heights not increasing");
    if (std::hypot(p[1], p[2]) > 200.0 * (1 + 1e-12)) fuzz::fail("a sounding wind beyond 200 m/s");
  }
  fuzz::fly_briefly(c);
}

// As identify's recorded drop: refused with a message naming the file, or
// read into sorted, finite times from 0, section 7's columns (each once, t
// apart) and values finite or missing, counted.
void check_recorded_drop(const std::string& text) {
  using namespace chutedyn;
  host::RecordedDrop d;
  std::string error;
  if (!host::parse_recorded_drop(text, "drop.csv", d, error)) {
    if (error.rfind("drop.csv", 0) != 0) chutedyn::fuzz::fail("a refused recorded drop not named");
    return;
  }
  if (d.columns.empty() || d.columns.size() != d.column_index.size())
    chutedyn::fuzz::fail("a recorded drop without its columns");
  for (std::size_t j = 0; j < d.columns.size(); ++j) {
    if (d.column_index[j] < 1 || d.column_index[j] > 15 ||
        host::section7_column(d.columns[j]) != d.column_index[j])
      chutedyn::fuzz::fail("a recorded column that is not section 7's");
    for (std::size_t k = 0; k < j; ++k)
      if (d.columns[k] == d.columns[j]) chutedyn::fuzz::fail("a recorded column twice");
  }
  std::size_t count = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    if (!(std::isfinite(d.t[i]) && d.t[i] >= 0 && (i == 0 || d.t[i] > d.t[i - 1])))
      chutedyn::fuzz::fail("recorded times not finite, from 0 and increasing");
    if (d.values[i].size() != d.columns.size()) chutedyn::fuzz::fail("a recorded row's width");
    for (const double v : d.values[i]) {
      if (std::isinf(v)) chutedyn::fuzz::fail("an infinite recorded value");
      if (!std::isnan(v)) ++count;
    }
  }
  if (count != d.count || count == 0) chutedyn::fuzz::fail("the recorded values miscounted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace chutedyn;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const host::CsvTolerances zero{};
  const host::CsvDiffResult self = host::diff_csv(text, text, zero);
  if (self.comparable && !self.within) fuzz::fail("a CSV differs from itself");
  if (!self.comparable && self.report.empty()) fuzz::fail("not comparable, without a reason");
  const host::CsvDiffResult other = host::diff_csv(text, reference_csv(), zero);
  if (other.report.empty()) fuzz::fail("a comparison without a report");

  port::host::WindLog log;
  if (port::host::parse_wind_log(text, log)) {
    double last = -1;
    for (const chutedyn_wind_sample& s : log.samples) {
      const double t = static_cast<double>(s.timestamp_us) * 1e-6;
      if (!(t > last && t <= port::host::kMaxLogTime_s)) fuzz::fail("wind log out of order");
      last = t;
    }
  } else if (log.problems.size() != 1) {
    fuzz::fail("a refused wind log without exactly one problem");
  }
  for (const port::host::WindLogProblem& p : log.problems)
    if (p.message.empty()) fuzz::fail("a skipped line without a message");
  check_sounding(text);
  check_recorded_drop(text);
  return 0;
}
