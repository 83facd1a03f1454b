// The wind cases of examples/cases (turbulence, shear plus gust) and the
// CLI's compare command, run through the real tool.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli_support.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

Csv run_to_csv(const std::string& file, const std::string& scalar, std::string* err = nullptr) {
  const std::string dir = scratch_dir("wind-" + file + "-" + scalar);
  const std::string out = dir + "/out.csv";
  const CliResult r =
      run_cli("run '" + case_path(file) + "' -o '" + out + "' --scalar " + scalar, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (err != nullptr) *err = r.err;
  return parse_csv(read_text(out));
}

double rms_after(const Csv& csv, std::size_t col, double from_s) {
  double s = 0;
  int n = 0;
  for (const auto& r : csv.rows)
    if (r[Csv::t] >= from_s) {
      s += r[col] * r[col];
      ++n;
    }
  return std::sqrt(s / n);
}

class WindCaseTest : public ::testing::TestWithParam<const char*> {};
INSTANTIATE_TEST_SUITE_P(Scalars, WindCaseTest, ::testing::Values("float", "double"));

// Stronger turbulence disturbs the canopy more out of its swing plane (phi
// is exactly zero in still air), and the same seed gives the same run.
TEST_P(WindCaseTest, TurbulenceDisturbsInProportionToItsIntensity) {
  const Csv light = run_to_csv("flat-circular-turbulence-light.json", GetParam());
  const Csv moderate = run_to_csv("flat-circular-turbulence-moderate.json", GetParam());
  const Csv severe = run_to_csv("flat-circular-turbulence-severe.json", GetParam());
  ASSERT_EQ(light.rows.size(), 401u);
  ASSERT_EQ(severe.rows.size(), 401u);
  // The same seed scales one air motion by W20 (15, 30, 45 kt); the canopy
  // roughly drifts with the air, so its displacement from the still-air
  // landing point (32.1 m along x) grows with the intensity.
  const auto moved = [](const Csv& c) {
    return std::hypot(c.rows.back()[Csv::x1] - 32.1, c.rows.back()[Csv::y1]);
  };
  EXPECT_GT(moved(light), 10.0);
  EXPECT_GT(moved(moderate), 1.4 * moved(light));
  EXPECT_GT(moved(severe), 1.2 * moved(moderate));
  for (const Csv* c : {&light, &moderate, &severe})
    EXPECT_GT(rms_after(*c, Csv::phi, 10), 0.5);  // out of the swing plane (0 in still air)
  // The same descent, roughly: vertical speed within 15 % of still air's 7.7 m/s.
  for (const Csv* c : {&light, &moderate, &severe})
    EXPECT_NEAR(c->rows.back()[Csv::z1] / 40.0, 7.7, 1.2);
  const Csv again = run_to_csv("flat-circular-turbulence-severe.json", GetParam());
  for (size_t i = 0; i < severe.rows.size(); ++i)
    ASSERT_EQ(again.rows[i], severe.rows[i]) << "row " << i;  // same seed, same bits
}

// A stable canopy drifts with the air: its lateral drift is the wind
// integrated along the altitudes it passed through. It lags the air by its
// response time (about 1 s here: drag ~ rho S CD V against the mass with
// included air); over a descent in which the wind changes by 12 m/s that
// bounds the difference by about 15 m. After the 1-cosine gust (6 m/s
// northward from 15 s, full at 17 s) the northward drift from 20 s on is
// the gust plus the profile's x component.
TEST_P(WindCaseTest, StableCanopyDriftsWithTheShearedWindAndTheGust) {
  std::string err;
  const Csv csv = run_to_csv("aeroconical-shear.json", GetParam(), &err);
  ASSERT_EQ(csv.rows.size(), 401u);
  EXPECT_EQ(err.find("profile"), std::string::npos) << "stays inside the profile: " << err;
  const double origin = 340;
  const double h[] = {0, 50, 150, 320, 600}, vx[] = {0, 1.5, 2.5, 3, 3}, vy[] = {0, 4, 8, 12, 14};
  const auto profile = [&](const double* v, double alt) {
    for (int i = 0; i < 4; ++i)
      if (alt <= h[i + 1]) return v[i] + (v[i + 1] - v[i]) * (alt - h[i]) / (h[i + 1] - h[i]);
    return v[4];
  };
  double carried_y = 0, carried_x_after_20 = 0;
  for (size_t i = 1; i < csv.rows.size(); ++i) {
    const double a0 = origin - csv.rows[i - 1][Csv::z1], a1 = origin - csv.rows[i][Csv::z1];
    const double dt = csv.rows[i][Csv::t] - csv.rows[i - 1][Csv::t];
    carried_y += 0.5 * (profile(vy, a0) + profile(vy, a1)) * dt;
    if (csv.rows[i - 1][Csv::t] >= 20 - 1e-9)
      carried_x_after_20 += (6.0 + 0.5 * (profile(vx, a0) + profile(vx, a1))) * dt;
  }
  EXPECT_NEAR(csv.rows.back()[Csv::y1], carried_y, 15.0);
  EXPECT_NEAR(csv.rows.back()[Csv::x1] - csv.rows[200][Csv::x1], carried_x_after_20, 8.0);
  this->RecordProperty("drift_y_m", std::to_string(csv.rows.back()[Csv::y1]));
  this->RecordProperty("carried_y_m", std::to_string(carried_y));
}

TEST(WindCaseCompareTest, CompareOverlaysTheGustAndTheStillAirRun) {
  const std::string dir = scratch_dir("compare");
  const CliResult r =
      run_cli("compare '" + case_path("flat-circular-still-air.json") + "' '" +
                  case_path("flat-circular-gust.json") + "' --plot '" + dir + "/fig7'",
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"/fig7-trajectory.png", "/fig7-attitude.png"}) {
    const std::string data = read_text(dir + png);
    ASSERT_GT(data.size(), 1000u) << png;
    EXPECT_EQ(data.substr(1, 3), "PNG") << png;
  }
  const Csv still = parse_csv(read_text(dir + "/fig7-flat-circular-still-air.csv"));
  const Csv gust = parse_csv(read_text(dir + "/fig7-flat-circular-gust.csv"));
  ASSERT_EQ(still.rows.size(), 401u);
  ASSERT_EQ(gust.rows.size(), 401u);
  // Identical until the gust starts at 10 s, then out of the plane.
  EXPECT_EQ(still.rows[99], gust.rows[99]);
  EXPECT_EQ(still.rows.back()[Csv::y1], 0.0);
  EXPECT_GT(std::abs(gust.rows.back()[Csv::y1]), 20.0);
  const CliResult one =
      run_cli("compare '" + case_path("flat-circular-gust.json") + "' --plot x", dir);
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_NE(one.err.find("at least two case files"), std::string::npos);
}

TEST(WindCaseCompareTest, AdaptiveModeRefusesTurbulence) {
  const std::string dir = scratch_dir("adaptive-dryden");
  const CliResult r = run_cli(
      "run '" + case_path("flat-circular-turbulence-light.json") + "' --adaptive 1e-6", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("dryden turbulence is advanced once per fixed step"), std::string::npos);
  // The deterministic sum is fine in the variable-step mode.
  const CliResult s = run_cli(
      "run '" + case_path("aeroconical-shear.json") + "' --adaptive 1e-6 -o '" + dir + "/s.csv'",
      dir);
  EXPECT_EQ(s.exit_code, 0) << s.err;
}

// The sensor-in-the-loop example: the recorded log's faults (a NaN, a
// dropout, an invalid and an absurd sample, an unreadable line) and the NMEA
// stream's (a corrupt, a truncated and an over-long sentence, a silence) are
// each caught when they happen, and the fallback takes over on time:
// stale 0.5 s after the last sample, fallback 1.5 s after the last good one.
TEST(SensorInTheLoopTest, ExampleCatchesEveryFaultOnTime) {
  const std::string dir = scratch_dir("sensor-in-the-loop");
  const std::string out = dir + "/out.txt";
  const std::string cmd =
      std::string("'") + CHUTEDYN_SENSOR_EXAMPLE + "' --plot '" + dir + "/sil' >'" + out + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(out);
  const std::string text = read_text(out);
  for (const char* expected : {
           "line 272 skipped: not a number",
           "t =   8.30 s  sensor_not_finite, sensor_holding_last_good",
           "t =  15.5",
           "s  sensor_stale, sensor_holding_last_good",
           "t =  16.5",
           "s  sensor_stale, sensor_using_fallback",
           "t =  18.50 s  healthy",
           "t =  22.00 s  sensor_invalid, sensor_holding_last_good",
           "t =  25.00 s  sensor_too_large, sensor_holding_last_good",
           "invalid 1, not finite 1, too large 1",
           "parser: 330 MWV, 1 bad checksum, 1 truncated, 1 too long, 0 malformed",
           "t =  31.4",
       }) {
    EXPECT_NE(text.find(expected), std::string::npos) << "missing '" << expected << "' in\n"
                                                      << text;
  }
  const std::string png = read_text(dir + "/sil-wind.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // Both runs saw the same wind (apart from the stream's silence): they land
  // within a few metres of each other.
  double x[2] = {0, 0}, y[2] = {0, 0};
  size_t at = 0;
  for (int k = 0; k < 2; ++k) {
    at = text.find("landed 40 s later at x1 = ", at);
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(
        std::sscanf(text.c_str() + at, "landed 40 s later at x1 = %lf m, y1 = %lf", &x[k], &y[k]),
        2);
    ++at;
  }
  EXPECT_NEAR(y[0], y[1], 5.0);
  EXPECT_NEAR(x[0], x[1], 2.0);
}

}  // namespace
}  // namespace chutedyn::test
