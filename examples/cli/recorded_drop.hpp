// A recorded drop (`chutedyn identify`'s DROP.csv, lib/docs/identification.md):
// a header with `t` and any of MODEL.md section 7's columns, in its units
// (s, m, m/s, deg/s, deg); rows at any times, sorted, the drop starting at
// the case's initial state at t = 0; an empty cell is a missing value.
#ifndef CHUTEDYN_EXAMPLES_CLI_RECORDED_DROP_HPP
#define CHUTEDYN_EXAMPLES_CLI_RECORDED_DROP_HPP

#include <cstddef>
#include <string>
#include <vector>

namespace chutedyn::host {

struct RecordedDrop {
  std::vector<std::string> columns;  // section 7's names but t, in the file's order
  std::vector<int> column_index;     // each one's place in the CSV row (run_case.hpp's CsvRow)
  std::vector<double> t;             // s, strictly increasing, >= 0
  std::vector<std::vector<double>> values;  // [row][column]; NaN: missing
  std::size_t count = 0;                    // values present
};

// The column's place in MODEL.md section 7's 16 (t is 0), or -1.
int section7_column(const std::string& name);
// Whether the column is an angle or a rate in degrees (wrapped residuals
// for the angles theta, phi, psi).
bool is_wrapped_angle(int column);

// Reads DROP.csv's text (path names it in messages). False with error
// naming the line and the column: no t, a column not in section 7 or
// given twice, a row with another number of cells, a cell that is not a
// finite number, an empty or negative t, times not strictly increasing, no
// value at all, more than kMaxOutputRows rows.
bool parse_recorded_drop(const std::string& text, const std::string& path, RecordedDrop& out,
                         std::string& error);
bool load_recorded_drop(const std::string& path, RecordedDrop& out, std::string& error);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_RECORDED_DROP_HPP
