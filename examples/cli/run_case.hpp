// Running a case through the core and formatting what the paper's OUT
// printed: the CSV of MODEL.md section 7 and the OUT table.
#ifndef CHUTEDYN_EXAMPLES_RUN_CASE_HPP
#define CHUTEDYN_EXAMPLES_RUN_CASE_HPP

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "../firmware/csv_row.hpp"  // the values of a row, as the firmware prints them
#include "case_file.hpp"
#include "limits.hpp"

namespace chutedyn::host {

struct RunOptions {
  bool use_float = false;             // scalar of the run
  bool force_any_case_model = false;  // tests: the selectable, steerable simulator always
  double step_s = 0;                  // 0: the case's integration.step
  double adaptive_tolerance = 0;      // > 0: variable-step (ADSBH) mode with this tolerance
  double table_interval_s = 0;        // > 0: also collect the OUT table at this interval
  // The variable-step mode's steps (accepted and rejected) at most; its
  // count is not known before the run, so it is checked after each output
  // interval (README, "Input limits").
  double max_adaptive_steps = kMaxStepsPerRun;
};

// t,x1,y1,z1,u,v,w,p,q,r,theta,phi,psi,attitude,alpha_c,airspeed_c
using CsvRow = std::array<double, 16>;
// t, x1, y1, z1, theta, phi, psi, attitude (s, m, deg)
using TableRow8 = std::array<double, 8>;

struct RunOutput {
  std::vector<CsvRow> rows;
  // With control channels: their names and, for each row, their positions
  // (the CSV's a_<name> columns after the 16).
  std::vector<std::string> control_names;
  std::vector<std::vector<double>> control_positions;
  std::vector<TableRow8> table;
  std::uint64_t steps = 0;        // accepted steps
  std::uint64_t rejected = 0;     // variable-step mode
  bool table_range_left = false;  // some step had alpha beyond the table
  std::uint32_t wind_flags = 0;   // wind_flag bits seen in any step (fixed-step mode)
};

// The CSV's row at time t (s) of a state and its outputs: MODEL.md section
// 7's units (deg and deg/s for angles and rates).
template <typename Scalar>
CsvRow csv_row(double t, const StateVector<Scalar>& y, const Outputs<Scalar>& o) {
  double values[16];
  drop_case::csv_values<Scalar>(t, y, o, values);
  CsvRow row;
  for (std::size_t i = 0; i < row.size(); ++i)
    row[i] = values[i];
  return row;
}

inline constexpr const char* kCsvHeader =
    "t,x1,y1,z1,u,v,w,p,q,r,theta,phi,psi,attitude,alpha_c,airspeed_c";

enum class RunStatus { ok, bad_input, failed };

// Whether a case flies the paper's model alone (the table, the paper's
// equations, the constant density, no pitch damping, no controls, no
// guidance): run_case then flies a double, Euler-angle run with PaperModel.
bool flies_the_paper_model(const Case& c);

// Runs the case. On failure error names the option or the input the
// simulator's init() refused (bad_input), or the time and status of the
// step that failed (failed).
RunStatus run_case(const Case& c, const RunOptions& options, RunOutput& out, std::string& error);

std::string format_csv(const RunOutput& out, bool use_float);
std::string format_out_table(const Case& c, const RunOutput& out);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_RUN_CASE_HPP
