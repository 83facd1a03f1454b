// The three reference cases of examples/cases run through the real CLI, and
// checked against what the paper reports (MODEL.md, examples/cases/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

Csv run_case_csv(const std::string& file, const std::string& scalar,
                 const std::string& extra = "") {
  const std::string dir = scratch_dir("ref-" + file + "-" + scalar);
  const std::string out = dir + "/out.csv";
  const CliResult r = run_cli(
      "run '" + case_path(file) + "' -o '" + out + "' --scalar " + scalar + " " + extra, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return parse_csv(read_text(out));
}

// Times of upward zero crossings of a column, linearly interpolated.
std::vector<double> upward_crossings(const Csv& csv, std::size_t col, double from_s) {
  std::vector<double> times;
  for (size_t i = 1; i < csv.rows.size(); ++i) {
    const auto& a = csv.rows[i - 1];
    const auto& b = csv.rows[i];
    if (a[Csv::t] >= from_s && a[col] < 0 && b[col] >= 0)
      times.push_back(a[0] + (b[0] - a[0]) * (-a[col]) / (b[col] - a[col]));
  }
  return times;
}

double max_abs_after(const Csv& csv, std::size_t col, double from_s) {
  double m = 0;
  for (const auto& r : csv.rows)
    if (r[Csv::t] >= from_s) m = std::max(m, std::abs(r[col]));
  return m;
}

class ReferenceCaseTest : public ::testing::TestWithParam<const char*> {};
INSTANTIATE_TEST_SUITE_P(Scalars, ReferenceCaseTest, ::testing::Values("float", "double"));

TEST_P(ReferenceCaseTest, FlatCircularSettlesIntoThePapersOscillation) {
  const Csv csv = run_case_csv("flat-circular-still-air.json", GetParam());
  ASSERT_EQ(csv.header, "t,x1,y1,z1,u,v,w,p,q,r,theta,phi,psi,attitude,alpha_c,airspeed_c");
  ASSERT_EQ(csv.rows.size(), 401u);  // 0 to 40 s every 0.1 s
  EXPECT_EQ(csv.rows.front()[Csv::t], 0.0);
  EXPECT_NEAR(csv.rows.back()[Csv::t], 40.0, 1e-9);
  // First row: the initial conditions, converted to the output's units.
  EXPECT_NEAR(csv.rows[0][Csv::theta], 30.0, 1e-5);
  EXPECT_NEAR(csv.rows[0][Csv::w], 30.0, 1e-6);
  // The paper: oscillations "of the order +-30 deg with a period of 5 s" in
  // the plane of the trajectory. After the first swings (t >= 20 s):
  const double amplitude = max_abs_after(csv, Csv::theta, 20);
  EXPECT_GT(amplitude, 25.0);
  EXPECT_LT(amplitude, 35.0);
  const auto up = upward_crossings(csv, Csv::theta, 15);
  ASSERT_GE(up.size(), 4u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_GT(period, 4.5);
  EXPECT_LT(period, 5.5);
  // In the plane of the trajectory: no roll, no sideways drift.
  EXPECT_EQ(max_abs_after(csv, Csv::phi, 0), 0.0);
  EXPECT_EQ(max_abs_after(csv, Csv::y1, 0), 0.0);
  // Descending at about the terminal speed (7.1 m/s axially, a little more
  // while swinging).
  const double dz = csv.rows.back()[Csv::z1] - csv.rows[300][Csv::z1];
  EXPECT_NEAR(dz / 10.0, 7.5, 0.5);
}

TEST_P(ReferenceCaseTest, StableCanopysOscillationDiesOut) {
  const Csv csv = run_case_csv("aeroconical-still-air.json", GetParam());
  ASSERT_EQ(csv.rows.size(), 401u);
  EXPECT_LT(max_abs_after(csv, Csv::attitude, 30), 2.0);
  EXPECT_GT(max_abs_after(csv, Csv::attitude, 0), 25.0);  // it did swing first
}

TEST_P(ReferenceCaseTest, GustDrivesTheMotionOutOfTheTrajectoryPlane) {
  const Csv csv = run_case_csv("flat-circular-gust.json", GetParam());
  ASSERT_EQ(csv.rows.size(), 401u);
  // Nothing out of plane before the gust starts at 10 s...
  double before = 0;
  for (const auto& r : csv.rows)
    if (r[Csv::t] < 10) before = std::max({before, std::abs(r[Csv::phi]), std::abs(r[Csv::y1])});
  EXPECT_EQ(before, 0.0);
  // ...then roll and sideways drift along the gust (+y1).
  EXPECT_GT(max_abs_after(csv, Csv::phi, 10), 20.0);
  EXPECT_GT(csv.rows.back()[Csv::y1], 10.0);
  // The 4 s half-sine of 12.192 m/s moves the air by 2 A T / pi = 31 m; the
  // canopy follows most of it.
  EXPECT_LT(csv.rows.back()[Csv::y1], 40.0);
}

// How far float and double runs of the same case may drift apart.
//
// Float rounds every operation to 6e-8 relative; over 4000 steps these
// errors accumulate (random-walk like, ~4e-6 relative) and the dynamics carry
// them as small shifts of amplitude and phase of the swing. Measured (x86-64,
// this commit): max |d angle| 0.0025 deg (flat circular), 0.013 deg
// (aeroconical, where the swing's phase is least damped), 0.0013 deg (gust);
// max |d position| 0.1 mm, 0.04 mm, 0.2 mm. The bounds are 7x (angle) and
// 50x (position) the worst measured, to leave room for other libms (glibc
// picks FMA variants at run time), and still 100x below what the paper
// resolves (its figures are read to ~1 deg and ~1 m).
TEST(ReferenceCasePrecisionTest, FloatAndDoubleAgree) {
  for (const char* file :
       {"flat-circular-still-air.json", "aeroconical-still-air.json", "flat-circular-gust.json"}) {
    const Csv f = run_case_csv(file, "float");
    const Csv d = run_case_csv(file, "double");
    ASSERT_EQ(f.rows.size(), d.rows.size());
    double angle = 0, position = 0;
    for (size_t i = 0; i < f.rows.size(); ++i) {
      for (std::size_t c : {Csv::theta, Csv::phi, Csv::attitude})
        angle = std::max(angle, std::abs(f.rows[i][c] - d.rows[i][c]));
      for (std::size_t c : {Csv::x1, Csv::y1, Csv::z1})
        position = std::max(position, std::abs(f.rows[i][c] - d.rows[i][c]));
    }
    EXPECT_LT(angle, 0.1) << file;
    EXPECT_LT(position, 0.01) << file;
    RecordProperty(std::string(file) + "_max_angle_deg", std::to_string(angle));
    RecordProperty(std::string(file) + "_max_position_m", std::to_string(position));
  }
}

TEST(ReferenceCaseModesTest, HalvingTheStepAndTheVariableStepModeAgree) {
  const Csv base = run_case_csv("flat-circular-still-air.json", "double");
  const Csv fine = run_case_csv("flat-circular-still-air.json", "double", "--step 0.005");
  const Csv adaptive = run_case_csv("flat-circular-still-air.json", "double", "--adaptive 1e-8");
  ASSERT_EQ(fine.rows.size(), base.rows.size());
  ASSERT_EQ(adaptive.rows.size(), base.rows.size());
  double fine_diff = 0, adaptive_diff = 0;
  for (size_t i = 0; i < base.rows.size(); ++i) {
    fine_diff = std::max(fine_diff, std::abs(fine.rows[i][Csv::theta] - base.rows[i][Csv::theta]));
    adaptive_diff =
        std::max(adaptive_diff, std::abs(adaptive.rows[i][Csv::theta] - base.rows[i][Csv::theta]));
    EXPECT_NEAR(adaptive.rows[i][Csv::t], base.rows[i][Csv::t], 1e-9);
  }
  // h = 0.01 s is converged far below the paper's resolution: halving it
  // changes theta by 1.6e-3 deg over 40 s (measured); the variable-step run
  // with a 1e-8 tolerance per step lands as close. (The convergence is of
  // order 2-3 here, not 4: the piecewise-linear table has a kink every 5 deg;
  // see lib/docs/numerics.md.)
  EXPECT_LT(fine_diff, 5e-3);
  EXPECT_LT(adaptive_diff, 5e-3);
}

TEST(ReferenceCaseOutputTest, OutTableAndPlots) {
  const std::string dir = scratch_dir("out-table");
  const CliResult r = run_cli("run '" + case_path("flat-circular-still-air.json") + "' -o '" + dir +
                                  "/drop.csv' --table 5 --plot '" + dir + "/drop'",
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The OUT table: a title, two header lines, rows at 0, 5, ..., 40 s.
  std::istringstream in(r.out);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line))
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u + 9u);
  EXPECT_NE(lines[1].find("attitude"), std::string::npos);
  EXPECT_NE(lines[3].find("30.000"), std::string::npos);  // theta = attitude = 30 at t = 0
  double t = -1;
  std::sscanf(lines.back().c_str(), "%lf", &t);
  EXPECT_NEAR(t, 40.0, 1e-9);
  for (const char* png : {"/drop-trajectory.png", "/drop-attitude.png"}) {
    const std::string data = read_text(dir + png);
    ASSERT_GT(data.size(), 1000u) << png;
    EXPECT_EQ(data.substr(1, 3), "PNG") << png;
  }
  EXPECT_EQ(parse_csv(read_text(dir + "/drop.csv")).rows.size(), 401u);
}

}  // namespace
}  // namespace chutedyn::test
