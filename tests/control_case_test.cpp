// Control channels in a case file and through `chutedyn run`: every
// problem of the controls keys named by its key, the CSV's a_<name>
// columns, and the schedule held from each row's step.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "run_case.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

using nlohmann::json;

json steerable_json() {
  return json::parse(read_text(case_path("aeroconical-steerable.json")));
}

std::string write_steerable(const std::string& dir, const json& j) {
  std::ofstream(dir + "/aeroconical.csv") << read_text(case_path("aeroconical.csv"));
  std::ofstream(dir + "/case.json") << j.dump(2);
  return dir + "/case.json";
}

struct BadControls {
  const char* name;
  std::function<void(json&)> edit;
  const char* expected;  // substring of the error
};

TEST(ControlCaseTest, EachControlsProblemNamesItsKey) {
  const std::vector<BadControls> cases = {
      {"unknown key", [](json& j) { j["controls"]["gain"] = 1; }, "controls.gain: unknown key"},
      {"unknown channel key", [](json& j) { j["controls"]["channels"][0]["cd"] = 0.1; },
       "controls.channels[0].cd: unknown key"},
      {"no channels", [](json& j) { j["controls"].erase("channels"); },
       "controls.channels: missing required key"},
      {"empty channels", [](json& j) { j["controls"]["channels"] = json::array(); },
       "controls.channels: expected a non-empty array"},
      {"missing name", [](json& j) { j["controls"]["channels"][1].erase("name"); },
       "controls.channels[1].name: missing required key"},
      {"bad name", [](json& j) { j["controls"]["channels"][1]["name"] = "Slip Y"; },
       "controls.channels[1].name: \"Slip Y\" is not a name of [a-z0-9_]+"},
      {"empty name", [](json& j) { j["controls"]["channels"][1]["name"] = ""; },
       "controls.channels[1].name"},
      {"repeated name", [](json& j) { j["controls"]["channels"][2]["name"] = "slip_x"; },
       "controls.channels[2].name: \"slip_x\" names another channel too"},
      {"missing time constant",
       [](json& j) { j["controls"]["channels"][0].erase("time_constant"); },
       "controls.channels[0].time_constant: missing required key"},
      {"negative time constant",
       [](json& j) { j["controls"]["channels"][0]["time_constant"] = -1; },
       "controls.channels[0].time_constant: must be >= 0"},
      {"coefficient not a number", [](json& j) { j["controls"]["channels"][0]["cx"] = "big"; },
       "controls.channels[0].cx: expected a number, got a string"},
      {"too many channels",
       [](json& j) {
         json channels = json::array(), row = json::array({0.0});
         for (int i = 0; i < 9; ++i) {
           channels.push_back({{"name", "c" + std::to_string(i)}, {"time_constant", 0}});
           row.push_back(0);
         }
         j["controls"] = {{"channels", channels}, {"schedule", json::array({row})}};
       },
       "controls.channels: 9 channels, more than the 8"},
      {"no schedule", [](json& j) { j["controls"].erase("schedule"); },
       "controls.schedule: missing required key"},
      {"first row not at 0", [](json& j) { j["controls"]["schedule"][0][0] = 0.01; },
       "controls.schedule[0][0]: the first row must be at t = 0"},
      {"time not on the step", [](json& j) { j["controls"]["schedule"][1][0] = 5.005; },
       "controls.schedule[1][0]: t must be a whole number of integration.step"},
      {"times not increasing", [](json& j) { j["controls"]["schedule"][2][0] = 5.0; },
       "controls.schedule[2][0]: times must increase strictly"},
      {"row too short",
       [](json& j) {
         j["controls"]["schedule"][1] = {5.0, 1, 0};
       },
       "controls.schedule[1]: expected a row of 4 numbers"},
      {"row too long",
       [](json& j) {
         j["controls"]["schedule"][1] = {5.0, 1, 0, 0, 0};
       },
       "controls.schedule[1]: expected a row of 4 numbers"},
      {"row not an array", [](json& j) { j["controls"]["schedule"][1] = 5.0; },
       "controls.schedule[1]: expected a row of 4 numbers"},
      {"command above 1", [](json& j) { j["controls"]["schedule"][1][1] = 1.5; },
       "controls.schedule[1][1]: must be a finite number in [-1, 1]"},
      {"command below -1", [](json& j) { j["controls"]["schedule"][3][3] = -1.01; },
       "controls.schedule[3][3]: must be a finite number in [-1, 1]"},
      {"command not a number", [](json& j) { j["controls"]["schedule"][1][2] = "left"; },
       "controls.schedule[1][2]: expected a number, got a string"},
      {"initial of the wrong length",
       [](json& j) {
         j["controls"]["initial"] = {0, 0};
       },
       "controls.initial: expected an array of 3 positions"},
      {"initial out of range",
       [](json& j) {
         j["controls"]["initial"] = {0, 2, 0};
       },
       "controls.initial[1]: must be a finite number in [-1, 1]"},
      {"controls not an object", [](json& j) { j["controls"] = json::array(); },
       "controls: expected an object"},
  };
  const std::string dir = scratch_dir("bad-controls");
  for (const auto& bad : cases) {
    json j = steerable_json();
    bad.edit(j);
    const std::string path = write_steerable(dir, j);
    host::Case c;
    std::string error;
    EXPECT_FALSE(host::load_case(path, c, error)) << bad.name;
    EXPECT_NE(error.find(bad.expected), std::string::npos) << bad.name << ": got '" << error << "'";
  }
  // 1e400 as a command is out of range too, named (not an abort).
  std::string text = read_text(case_path("aeroconical-steerable.json"));
  const std::string row = "[\n        5.0,\n        1,";
  ASSERT_NE(text.find(row), std::string::npos);
  text.replace(text.find(row), row.size(), "[\n        5.0,\n        1e400,");
  std::ofstream(dir + "/huge.json") << text;
  host::Case c;
  std::string error;
  EXPECT_FALSE(host::load_case(dir + "/huge.json", c, error));
  EXPECT_FALSE(error.empty());
}

TEST(ControlCaseTest, RunWritesThePositionsAfterTheSixteenColumns) {
  const std::string dir = scratch_dir("cli-controls");
  const CliResult r =
      run_cli("run '" + case_path("aeroconical-steerable.json") + "' --scalar double", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, std::string(host::kCsvHeader) + ",a_slip_x,a_slip_y,a_turn");
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ','))
      row.push_back(std::strtod(cell.c_str(), nullptr));
    ASSERT_EQ(row.size(), 19u) << line;
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 401u);  // 40 s every 0.1 s
  const auto at = [&](double t) { return rows[static_cast<size_t>(std::lround(t * 10))]; };
  // slip_x: commanded to 1 at 5 s, tau 0.5 s: 1 - e^(-(t - 5)/0.5).
  EXPECT_EQ(at(5.0)[16], 0.0);
  EXPECT_NEAR(at(5.5)[16], 1 - std::exp(-1.0), 1e-9);
  EXPECT_NEAR(at(7.0)[16], 1 - std::exp(-4.0), 1e-9);
  // Back to 0 at 15 s, continuous: a(15) e^(-(t - 15)/0.5).
  EXPECT_NEAR(at(16.0)[16], (1 - std::exp(-20.0)) * std::exp(-2.0), 1e-9);
  EXPECT_NEAR(at(16.0)[17], -(1 - std::exp(-2.0)), 1e-9);
  // turn: no lag, at its command from the row's time on (a row shows the
  // position from its time on).
  EXPECT_EQ(at(24.9)[18], 0.0);
  EXPECT_EQ(at(25.0)[18], 0.5);
  EXPECT_EQ(at(32.0)[18], 0.0);
  // The canopy moved along +x under slip_x and along -y under slip_y.
  EXPECT_EQ(at(5.0)[1], 0.0);
  EXPECT_GT(at(15.0)[1] - at(5.0)[1], 5.0);
  EXPECT_LT(at(25.0)[2] - at(15.0)[2], -5.0);
}

TEST(ControlCaseTest, DiffChecksTheControlColumnsAndTheFloatRunAgrees) {
  const std::string dir = scratch_dir("cli-controls-compare");
  const std::string c = "'" + case_path("aeroconical-steerable.json") + "'";
  ASSERT_EQ(run_cli("run " + c + " --scalar double -o " + dir + "/double.csv", dir).exit_code, 0);
  ASSERT_EQ(run_cli("run " + c + " --scalar float -o " + dir + "/float.csv", dir).exit_code, 0);
  // The float run within the reference cases' float tolerances.
  const CliResult same = run_cli("diff " + dir + "/double.csv " + dir + "/float.csv" +
                                     " --position-m 0.05 --velocity-m-s 0.01 --rate-deg-s 0.1" +
                                     " --angle-deg 0.05 --control 1e-6",
                                 dir);
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("a_*"), std::string::npos) << same.out;
  // A file without the control columns is not comparable with one with them.
  const CliResult other = run_cli("run '" + case_path("aeroconical-still-air.json") +
                                      "' --scalar double -o " + dir + "/plain.csv",
                                  dir);
  ASSERT_EQ(other.exit_code, 0);
  const CliResult mixed = run_cli("diff " + dir + "/double.csv " + dir + "/plain.csv", dir);
  EXPECT_NE(mixed.exit_code, 0);
  EXPECT_NE((mixed.out + mixed.err).find("different control columns"), std::string::npos)
      << mixed.out << mixed.err;
}

// The variable-step mode flies the same controlled drop: its commands at
// the output times, its positions in closed form between them.
TEST(ControlCaseTest, TheVariableStepModeFliesTheControlledCase) {
  const std::string dir = scratch_dir("cli-controls-adaptive");
  const std::string c = "'" + case_path("aeroconical-steerable.json") + "'";
  ASSERT_EQ(run_cli("run " + c + " --scalar double -o " + dir + "/fixed.csv", dir).exit_code, 0);
  const CliResult r =
      run_cli("run " + c + " --scalar double --adaptive 1e-7 -o " + dir + "/adaptive.csv", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Both integrate the same equations to their truncation error; the
  // turn's jumps restart each history at the same times. Measured: 5.2e-5
  // m, 7.9e-5 m/s, 7.7e-4 deg/s, 5.9e-4 deg, positions 1e-21; the bounds
  // are about ten times that.
  const CliResult same = run_cli("diff " + dir + "/fixed.csv " + dir + "/adaptive.csv" +
                                     " --position-m 5e-4 --velocity-m-s 1e-3 --rate-deg-s 1e-2" +
                                     " --angle-deg 5e-3 --control 1e-12",
                                 dir);
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  // A schedule time between output times is refused by name.
  json j = steerable_json();
  j["controls"]["schedule"][1][0] = 5.01;
  const std::string path = write_steerable(dir, j);
  const CliResult off = run_cli("run '" + path + "' --adaptive 1e-7", dir);
  EXPECT_EQ(off.exit_code, 2);
  EXPECT_NE(off.err.find("--adaptive: with controls"), std::string::npos) << off.err;
}

}  // namespace
}  // namespace chutedyn::test
