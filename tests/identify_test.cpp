// chutedyn identify (examples/cli/identify.hpp, lib/docs/identification.md)
// against synthetic drops made by the core with known parameters: noise of
// a known sigma, missing rows and cells, a few GNSS outliers. The estimates
// within 3 standard errors of the truth; over repeated noise draws the
// standard errors honest (the truth within 1 standard error in about 68 %
// of the fits); a parameter the data cannot see reported as such; bad data
// and bad options refused by name; FIT.json and the fitted case through the
// real CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "chutedyn/math/random.hpp"
#include "cli_support.hpp"
#include "formatted.hpp"
#include "identify.hpp"
#include "test_support.hpp"

namespace chutedyn {
namespace {

using host::IdentifyOptions;
using host::IdentifyResult;
using host::RecordedDrop;
using test::case_path;

host::Case load(const std::string& name) {
  host::Case c;
  std::string error;
  EXPECT_TRUE(host::load_case(case_path(name), c, error)) << error;
  return c;
}

// Applies name = value through the inputs identify fits.
void set(host::Case& c, const std::string& name, double value) {
  for (const host::IdentifyInput& i : host::identify_inputs(c))
    if (i.input.name == name) return i.input.set(c, value);
  ADD_FAILURE() << "no input " << name;
}

struct Noise {
  double position_m = 0.5, angle_deg = 0.5;
  double missing = 0.05;  // fraction of rows left out
  int outliers = 0;       // rows with z1 30 m off
  std::uint64_t seed = 1;
};

// The truth flown and recorded at every output row up to t_end: x1, y1,
// z1 and theta, phi with Gaussian noise; some rows missing, some cells
// empty, some outliers.
std::string recorded_drop_csv(host::Case truth, double t_end, const Noise& n) {
  truth.duration = t_end;
  host::RunOutput out;
  std::string error;
  EXPECT_EQ(host::run_case(truth, host::RunOptions{}, out, error), host::RunStatus::ok) << error;
  Xoshiro128StarStar g(n.seed);
  std::string csv = "t,x1,y1,z1,theta,phi\n";
  int outliers = 0;
  for (std::size_t i = 1; i < out.rows.size(); ++i) {
    const host::CsvRow& r = out.rows[i];
    if (uniform01<double>(g) < n.missing) continue;
    double z[6];
    normal_pair(g, z[0], z[1]);
    normal_pair(g, z[2], z[3]);
    normal_pair(g, z[4], z[5]);
    const double z1_off = outliers < n.outliers && i % 97 == 50 ? 30.0 : 0.0;
    if (z1_off != 0) ++outliers;
    const bool no_phi = i % 13 == 0;  // an empty cell now and then
    csv += host::formatted("%.6f,%.6f,%.6f,%.6f,%.6f,", r[0], r[1] + n.position_m * z[0],
                           r[2] + n.position_m * z[1], r[3] + n.position_m * z[2] + z1_off,
                           r[10] + n.angle_deg * z[3]);
    csv += no_phi ? "\n" : host::formatted("%.6f\n", r[11] + n.angle_deg * z[4]);
  }
  return csv;
}

RecordedDrop parse(const std::string& csv) {
  RecordedDrop d;
  std::string error;
  EXPECT_TRUE(host::parse_recorded_drop(csv, "drop.csv", d, error)) << error;
  return d;
}

IdentifyOptions sigma_of(const Noise& n) {
  IdentifyOptions o;
  o.sigma = {{"x1", n.position_m},
             {"y1", n.position_m},
             {"z1", n.position_m},
             {"theta", n.angle_deg},
             {"phi", n.angle_deg}};
  return o;
}

// The stable canopy, released at 15 deg: the truth has other drag, other
// moment slope, another release angle and a side wind.
host::Case truth_case() {
  host::Case t = load("aeroconical-still-air.json");
  set(t, "table.cd_scale", 1.08);
  set(t, "table.cm_scale", 0.85);
  set(t, "initial.theta_deg", 18);
  set(t, "wind.velocity.y", 1.5);
  return t;
}
host::Case start_case() {
  host::Case s = load("aeroconical-still-air.json");
  set(s, "initial.theta_deg", 15);
  return s;
}

TEST(Identify, FourParametersOfANoisyDropWithinThreeStandardErrors) {
  Noise n;
  n.outliers = 3;
  const RecordedDrop d = parse(recorded_drop_csv(truth_case(), 40, n));
  IdentifyOptions o = sigma_of(n);
  o.fit = {"table.cd_scale", "table.cm_scale", "initial.theta_deg", "wind.velocity.y"};
  IdentifyResult r;
  std::string error;
  ASSERT_TRUE(host::identify(start_case(), d, o, r, error)) << error;
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_TRUE(r.sigma_given);
  EXPECT_GE(r.outliers, 3u);  // the three 30 m glitches (60 sigma) are seen as such
  const double truth[4] = {1.08, 0.85, 18, 1.5};
  for (std::size_t j = 0; j < 4; ++j) {
    const host::FittedParameter& p = r.parameters[j];
    EXPECT_TRUE(p.identifiable) << p.name << ": " << p.reason;
    EXPECT_GT(p.standard_error, 0) << p.name;
    EXPECT_LE(std::fabs(p.estimate - truth[j]), 3 * p.standard_error)
        << p.name << " " << p.estimate << " +- " << p.standard_error;
    EXPECT_NEAR(r.correlation[j][j], 1.0, 1e-12);
  }
  // The residuals are the noise: about sigma in each column (the outliers
  // are in z1).
  for (std::size_t j = 0; j < r.columns.size(); ++j) {
    if (r.columns[j] == "z1") continue;
    EXPECT_NEAR(r.residual_rms[j], r.sigma[j], 0.15 * r.sigma[j]) << r.columns[j];
  }
}

// Over 24 noise draws of a 20 s drop, two parameters each: the truth is
// within one standard error in 68 % of the 48 cases if the errors are
// honest; binomial sd 6.7 %: the band [45 %, 90 %] is 3.4 sd wide each way.
TEST(Identify, StandardErrorsAreHonestOverRepeatedNoiseDraws) {
  const host::Case truth = truth_case();
  int within = 0, cases = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    Noise n;
    n.seed = seed;
    n.missing = 0;
    const RecordedDrop d = parse(recorded_drop_csv(truth, 20, n));
    IdentifyOptions o = sigma_of(n);
    o.fit = {"table.cd_scale", "wind.velocity.y"};
    host::Case start = start_case();
    set(start, "table.cm_scale", 0.85);
    set(start, "initial.theta_deg", 18);
    IdentifyResult r;
    std::string error;
    ASSERT_TRUE(host::identify(start, d, o, r, error)) << error;
    const double t[2] = {1.08, 1.5};
    for (std::size_t j = 0; j < 2; ++j) {
      ++cases;
      if (std::fabs(r.parameters[j].estimate - t[j]) <= r.parameters[j].standard_error) ++within;
    }
  }
  const double fraction = static_cast<double>(within) / cases;
  std::printf("the truth within 1 standard error in %d of %d fits (%.0f %%)\n", within, cases,
              100 * fraction);
  EXPECT_GE(fraction, 0.45);
  EXPECT_LE(fraction, 0.90);
}

TEST(Identify, WithoutSigmaTheErrorsAreScaledByTheResiduals) {
  Noise n;
  n.position_m = 2.0;  // twice the default sigmas (1 m, 1 deg)
  n.angle_deg = 2.0;
  const RecordedDrop d = parse(recorded_drop_csv(truth_case(), 20, n));
  IdentifyOptions o;  // default sigmas: 1 m, 1 deg
  o.fit = {"table.cd_scale", "wind.velocity.y"};
  host::Case start = start_case();
  set(start, "table.cm_scale", 0.85);
  set(start, "initial.theta_deg", 18);
  IdentifyResult r;
  std::string error;
  ASSERT_TRUE(host::identify(start, d, o, r, error)) << error;
  EXPECT_FALSE(r.sigma_given);
  EXPECT_NEAR(r.sigma_scale, 2.0, 0.2);  // the noise is twice the assumed sigma
}

TEST(Identify, AParameterTheDataCannotSeeIsNotIdentifiable) {
  // Only the attitude recorded: the initial north position changes nothing in it.
  host::Case truth = truth_case();
  truth.duration = 10;
  host::RunOutput out;
  std::string error;
  ASSERT_EQ(host::run_case(truth, host::RunOptions{}, out, error), host::RunStatus::ok);
  std::string csv = "t,theta\n";
  for (std::size_t i = 1; i < out.rows.size(); ++i)
    csv += host::formatted("%.3f,%.9f\n", out.rows[i][0], out.rows[i][10]);
  IdentifyOptions o;
  o.fit = {"initial.theta_deg", "initial.x1"};
  host::Case start = truth_case();  // all but the release angle right
  set(start, "initial.theta_deg", 15);
  IdentifyResult r;
  ASSERT_TRUE(host::identify(start, parse(csv), o, r, error)) << error;
  EXPECT_TRUE(r.parameters[0].identifiable);
  EXPECT_NEAR(r.parameters[0].estimate, 18, 1e-3);
  EXPECT_FALSE(r.parameters[1].identifiable);
  EXPECT_NE(r.parameters[1].reason.find("no recorded value depends on it"), std::string::npos)
      << r.parameters[1].reason;
  const std::string json = host::format_fit_json(r);
  const auto j = nlohmann::json::parse(json);
  EXPECT_FALSE(j["parameters"]["initial.x1"]["identifiable"].get<bool>());
  EXPECT_FALSE(j["parameters"]["initial.x1"].contains("standard_error"));
  EXPECT_TRUE(j["parameters"]["initial.x1"].contains("reason"));
  EXPECT_TRUE(j["correlation"][1][1].is_null());
}

// The unsteady term: a drop made with C_mq = -0.4 (a damped swing of the
// paper's flat canopy) gives it back, and the fit says it improves on the
// quasi-static model by more than the AIC's 2.
TEST(Identify, TheUnsteadyTermIsFittedAndItsWorthReported) {
  host::Case truth = load("flat-circular-still-air.json");
  set(truth, "initial.theta_deg", 15);
  set(truth, "canopy.pitch_damping", -0.4);
  Noise n;
  const RecordedDrop d = parse(recorded_drop_csv(truth, 30, n));
  IdentifyOptions o = sigma_of(n);
  o.fit = {"table.cm_scale", "canopy.pitch_damping"};
  host::Case start = load("flat-circular-still-air.json");
  set(start, "initial.theta_deg", 15);
  IdentifyResult r;
  std::string error;
  ASSERT_TRUE(host::identify(start, d, o, r, error)) << error;
  const host::FittedParameter& p = r.parameters[1];
  ASSERT_TRUE(p.identifiable) << p.reason;
  EXPECT_LE(std::fabs(p.estimate + 0.4), 3 * p.standard_error)
      << p.estimate << " +- " << p.standard_error;
  EXPECT_LE(std::fabs(r.parameters[0].estimate - 1), 3 * r.parameters[0].standard_error);
  EXPECT_TRUE(r.unsteady_compared);
  EXPECT_TRUE(r.unsteady_improves) << r.aic << " " << r.aic_without_unsteady;
  EXPECT_LT(r.aic, r.aic_without_unsteady - 2);
  const auto j = nlohmann::json::parse(host::format_fit_json(r));
  EXPECT_TRUE(j["unsteady"]["improves"].get<bool>());
}

TEST(Identify, BadRecordedDropsAreRefusedByName) {
  const struct {
    const char* csv;
    const char* words;
  } bad[] = {
      {"t,z1\n0.1,1\n0.3,2\n0.2,3\n", "is before the row before"},
      {"t,z1\n0.1,1\n0.1,2\n", "repeats the row before"},
      {"t,z1,heading\n0.1,1,2\n", "column 'heading' is not one of MODEL.md section 7's"},
      {"t,z1,z1\n0.1,1,2\n", "column 'z1' is given twice"},
      {"z1,x1\n1,2\n", "no column t"},
      {"t\n0.1\n", "no recorded column besides t"},
      {"t,z1\n0.1,nan\n", "'nan' is not a finite number"},
      {"t,z1\n0.1,inf\n", "'inf' is not a finite number"},
      {"t,z1\n0.1,1e400\n", "'1e400' is not a finite number"},
      {"t,z1\n0.1,1,2\n", "3 cells, the header has 2"},
      {"t,z1\n,1\n", "t is empty"},
      {"t,z1\n-0.1,1\n", "before the drop's start"},
      {"t,z1\n0.1,\n0.2,\n", "no recorded value"},
      {"", "no header"},
  };
  for (const auto& b : bad) {
    RecordedDrop d;
    std::string error;
    EXPECT_FALSE(host::parse_recorded_drop(b.csv, "drop.csv", d, error)) << b.csv;
    EXPECT_NE(error.find(b.words), std::string::npos) << b.csv << " -> " << error;
    EXPECT_EQ(error.rfind("drop.csv", 0), 0u) << error;
  }
}

TEST(Identify, BadOptionsAreRefusedByName) {
  const RecordedDrop d = parse("t,z1,theta\n0.5,3.4,1\n1.0,6.9,1\n1.5,10.3,0.5\n");
  const host::Case c = start_case();
  const struct {
    std::vector<std::string> fit;
    std::map<std::string, double> sigma;
    std::map<std::string, std::array<double, 2>> bounds;
    const char* words;
  } bad[] = {
      {{"table.cd_scale", "canopy.colour"}, {}, {}, "canopy.colour is not an input of this case"},
      {{"table.cd_scale", "table.cd_scale"}, {}, {}, "table.cd_scale is given twice"},
      {{}, {}, {}, "no parameter to fit"},
      {{"table.cd_scale"}, {{"x1", 1.0}}, {}, "--sigma: x1 is not a column of the recorded drop"},
      {{"table.cd_scale"}, {{"z1", -1.0}}, {}, "must be a positive number"},
      {{"table.cd_scale"}, {}, {{"payload.mass", {0, 1}}}, "payload.mass is not fitted"},
      {{"table.cd_scale"}, {}, {{"table.cd_scale", {2, 3}}}, "is outside [2, 3]"},
      {{"table.cd_scale"}, {}, {{"table.cd_scale", {3, 2}}}, "lower bound must be below"},
      {{"table.cd_scale", "table.cm_scale", "table.cl_scale", "initial.theta_deg", "initial.w",
        "initial.u"},
       {},
       {},
       "too few for 6 parameters"},
  };
  for (const auto& b : bad) {
    IdentifyOptions o;
    o.fit = b.fit;
    o.sigma = b.sigma;
    o.bounds = b.bounds;
    IdentifyResult r;
    std::string error;
    EXPECT_FALSE(host::identify(c, d, o, r, error));
    EXPECT_NE(error.find(b.words), std::string::npos) << error;
  }
}

// The real CLI: FIT.json and FIT.case.json, which `chutedyn run` flies as
// the fit's own flight.
TEST(Identify, TheCliWritesTheFitAndAFittedCaseThatRunFlies) {
  const std::string dir = test::scratch_dir("cli");
  Noise n;
  n.missing = 0.02;
  std::ofstream(dir + "/drop.csv") << recorded_drop_csv(truth_case(), 20, n);
  // The start: the still-air case released at 15 deg (a case file of its own).
  std::string text = test::read_text(case_path("aeroconical-still-air.json"));
  auto j = nlohmann::json::parse(text);
  j["initial"]["theta_deg"] = 15;
  j["canopy"]["aero_table"] = case_path("aeroconical.csv");
  std::ofstream(dir + "/start.json") << j.dump(2);
  const test::CliResult r = test::run_cli(
      "identify '" + dir + "/start.json' '" + dir +
          "/drop.csv' --fit table.cd_scale,wind.velocity.y --sigma x1=0.5,y1=0.5,z1=0.5,theta=0.5,"
          "phi=0.5 -o '" +
          dir + "/fit.json' --plot '" + dir + "/fit'",
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("table.cd_scale"), std::string::npos) << r.out;
  const auto fit = nlohmann::json::parse(test::read_text(dir + "/fit.json"));
  EXPECT_TRUE(fit["converged"].get<bool>());
  const double cd = fit["parameters"]["table.cd_scale"]["estimate"].get<double>();
  const double se = fit["parameters"]["table.cd_scale"]["standard_error"].get<double>();
  EXPECT_LE(std::fabs(cd - 1.08), 3 * se + 0.02);  // (cm and theta not fitted: a small bias)
  for (const char* f : {"/fit.case.json", "/fit.table.csv", "/fit-fit.png", "/fit-residuals.png"})
    EXPECT_TRUE(test::exists(dir + f)) << f;
  const test::CliResult run =
      test::run_cli("run '" + dir + "/fit.case.json' -o '" + dir + "/fitted.csv'", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The fitted case's drift: the fitted side wind carries it east.
  const std::string csv = test::read_text(dir + "/fitted.csv");
  const std::size_t last = csv.rfind('\n', csv.size() - 2);
  const std::string row = csv.substr(last + 1);
  double t = 0, x1 = 0, y1 = 0;
  ASSERT_EQ(std::sscanf(row.c_str(), "%lf,%lf,%lf", &t, &x1, &y1), 3);
  const double wind = fit["parameters"]["wind.velocity.y"]["estimate"].get<double>();
  EXPECT_NEAR(y1, wind * t, 0.05 * std::fabs(wind * t) + 1.0);
  // A NAME that does not exist, by the CLI: exit 2 and the message.
  const test::CliResult bad = test::run_cli(
      "identify '" + dir + "/start.json' '" + dir + "/drop.csv' --fit table.cd_scale,nothing", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("nothing is not an input of this case"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace chutedyn
