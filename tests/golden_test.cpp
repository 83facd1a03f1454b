// Regression guard: the reference cases' CSVs must match the golden files
// of tests/golden/ (see its README for the tolerance and how to regenerate).
#include <gtest/gtest.h>

#include <cmath>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

class GoldenTest : public ::testing::TestWithParam<const char*> {};
INSTANTIATE_TEST_SUITE_P(Cases, GoldenTest,
                         ::testing::Values("flat-circular-still-air", "aeroconical-still-air",
                                           "flat-circular-gust", "aeroconical-drive-slots",
                                           "aeroconical-steerable"));

TEST_P(GoldenTest, CsvMatchesTheGoldenFile) {
  const std::string name = GetParam();
  const std::string dir = scratch_dir("golden");
  const CliResult r = run_cli(
      "run '" + case_path(name + ".json") + "' --scalar double -o '" + dir + "/out.csv'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv now = parse_csv(read_text(dir + "/out.csv"));
  const Csv golden =
      parse_csv(read_text(std::string(CHUTEDYN_SOURCE_DIR) + "/tests/golden/" + name + ".csv"));
  ASSERT_EQ(now.header, golden.header);
  ASSERT_EQ(now.rows.size(), golden.rows.size());
  ASSERT_GT(golden.rows.size(), 100u);
  double worst = 0;
  std::size_t worst_row = 0, worst_col = 0;
  for (std::size_t i = 0; i < now.rows.size(); ++i) {
    for (std::size_t c = 0; c < 16; ++c) {
      const double diff = std::abs(now.rows[i][c] - golden.rows[i][c]);
      if (diff > worst) {
        worst = diff;
        worst_row = i;
        worst_col = c;
      }
    }
  }
  EXPECT_LT(worst, 1e-6) << "row " << worst_row << " (t = " << golden.rows[worst_row][0]
                         << " s), column " << worst_col;
}

}  // namespace
}  // namespace chutedyn::test
