// Comparing two drop CSVs (MODEL.md section 7) within stated tolerances:
// how a firmware's output is checked against the host's, and how a run is
// checked against a recorded one.
#ifndef CHUTEDYN_EXAMPLES_CSV_DIFF_HPP
#define CHUTEDYN_EXAMPLES_CSV_DIFF_HPP

#include <string>

namespace chutedyn::host {

struct CsvTolerances {
  double position_m = 0;    // x1, y1, z1
  double velocity_m_s = 0;  // u, v, w, airspeed_c
  double rate_deg_s = 0;    // p, q, r
  double angle_deg = 0;     // theta, phi, psi, attitude, alpha_c
  // The control channels' a_<name> columns after the 16 (positions in
  // [-1, 1]): both files need the same ones.
  double control_position = 0;
};

struct CsvDiffResult {
  bool comparable = false;  // same header, rows and times
  bool within = false;      // every value within its tolerance
  std::string report;       // the worst difference per column, and the first problem
};

// Lines starting with '#' are comments (the firmware's report) and skipped.
CsvDiffResult diff_csv(const std::string& a_text, const std::string& b_text,
                       const CsvTolerances& tolerances);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CSV_DIFF_HPP
