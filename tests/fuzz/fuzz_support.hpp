// What the libFuzzer targets share: the reference drop (the repository's
// flat circular case and its table, read once from the source tree), and
// a short flight of a case in both scalars with the invariants every run
// must keep, whatever its inputs.
#ifndef CHUTEDYN_TESTS_FUZZ_SUPPORT_HPP
#define CHUTEDYN_TESTS_FUZZ_SUPPORT_HPP

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "case_file.hpp"
#include "run_case.hpp"

namespace chutedyn::fuzz {

// Ends the run as a finding (libFuzzer keeps the input) with a reason.
[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

// A shipped case (examples/cases/NAME), read once; the fuzzer stops if it
// cannot be (not a finding: the build is broken).
inline host::Case load_shipped_case(const char* name) {
  host::Case r;
  std::string error;
  if (!host::load_case(std::string(CHUTEDYN_SOURCE_DIR "/examples/cases/") + name, r, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::abort();
  }
  return r;
}

inline const host::Case& reference_case() {
  static const host::Case c = load_shipped_case("flat-circular-still-air.json");
  return c;
}

// Flies at most kSteps steps of the case in float and in double. A run
// either fails with a message or gives rows of finite numbers only (the
// core refuses every step that would leave a non-finite state), and the
// CSV of a successful run has a line per row.
inline void fly_briefly(host::Case c) {
  constexpr double kSteps = 40;
  if (c.step > 0 && c.duration / c.step > kSteps) {
    c.duration = kSteps * c.step;
    c.output_interval = c.step;
  }
  for (bool use_float : {true, false}) {
    host::RunOptions options;
    options.use_float = use_float;
    host::RunOutput out;
    std::string error;
    const host::RunStatus s = host::run_case(c, options, out, error);
    if (s != host::RunStatus::ok) {
      if (error.empty()) fail("a failed run without a message");
      continue;
    }
    for (const host::CsvRow& row : out.rows)
      for (double v : row)
        if (!std::isfinite(v)) fail("a successful run with a non-finite value");
    const std::string csv = host::format_csv(out, use_float);
    std::size_t lines = 0;
    for (char ch : csv)
      lines += ch == '\n';
    if (lines != out.rows.size() + 1) fail("the CSV's lines are not its rows and the header");
  }
}

}  // namespace chutedyn::fuzz

#endif  // CHUTEDYN_TESTS_FUZZ_SUPPORT_HPP
