// `chutedyn diff`: how firmware output is checked against the host's.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

TEST(CsvDiffTest, ToleranceDecidesAndCommentsAreSkipped) {
  const std::string dir = scratch_dir("diff");
  const std::string a = dir + "/a.csv", b = dir + "/b.csv", c = dir + "/c.csv";
  ASSERT_EQ(run_cli("run '" + case_path("flat-circular-still-air.json") + "' -o '" + a + "'", dir)
                .exit_code,
            0);
  // The same run with a firmware-style report appended, and one value moved
  // by 2 mm in z1 at t = 0.1 s.
  std::string text = read_text(a);
  { std::ofstream(b) << text << "# a firmware's report line\n"; }
  const std::size_t row = text.find('\n', text.find('\n') + 1) + 1;  // the t = 0.1 s row
  std::size_t z1 = row;
  for (int k = 0; k < 3; ++k)
    z1 = text.find(',', z1) + 1;
  const std::size_t end = text.find(',', z1);
  const double value = std::stod(text.substr(z1, end - z1)) + 0.002;
  text.replace(z1, end - z1, std::to_string(value));
  { std::ofstream(c) << text; }

  CliResult r = run_cli("diff '" + a + "' '" + b + "'", dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_cli("diff '" + a + "' '" + c + "' --position-m 1e-3", dir);
  EXPECT_EQ(r.exit_code, 5);
  EXPECT_NE(r.out.find("z1         worst 0.002 (at t = 0.1 s), tolerance 0.001  EXCEEDED"),
            std::string::npos)
      << r.out;
  r = run_cli("diff '" + a + "' '" + c + "' --position-m 3e-3", dir);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // Not comparable: a different header, or a bad option.
  { std::ofstream(c) << "time,x\n0,1\n"; }
  r = run_cli("diff '" + a + "' '" + c + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("diff '" + a + "' '" + b + "' --angle-deg -1", dir);
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace chutedyn::test
