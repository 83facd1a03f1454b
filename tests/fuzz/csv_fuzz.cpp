// libFuzzer: any bytes as a drop CSV for `chutedyn diff` and as a recorded
// wind log. A CSV compared with itself is either not comparable (with a
// report saying why) or within any tolerance; compared with the reference
// drop's CSV it gives a report either way. A wind log's samples are in
// time order, strictly increasing, within its documented range, and each
// skipped line has a message.
#include <cstddef>
#include <cstdint>
#include <string>

#include "chutedyn/port/host/wind_log.hpp"
#include "csv_diff.hpp"
#include "fuzz_support.hpp"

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
  return 0;
}
