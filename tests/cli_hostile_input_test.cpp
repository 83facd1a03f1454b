// The command-line tool against hostile input.
//
// Plots: no text from an input reaches gnuplot's command language; a case's
// name or a plot prefix that holds backticks, $( ), quotes, newlines,
// @macros or a datablock's end marker is drawn, never run
// (examples/cli/plot.hpp). compare: every case's CSV inside the prefix's
// folder, none lost to another of the same name. Numbers beyond a double's
// range anywhere in a case: a reader's error (exit 2), never an abort.
// Standard output that cannot be written: exit 4 and a message, never 0.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "plot.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

// A text that would run `touch MARK` (several ways) if gnuplot read any of
// it as commands.
std::string hostile_text(const std::string& mark) {
  return "drop `touch " + mark + "-backtick` $(touch " + mark + "-dollar) \"; system(\"touch " +
         mark + "-quote\") #' system('touch " + mark + "-single') #\n!touch " + mark +
         "-newline\nEOD\n!touch " + mark + "-eod\n@macro \\ end";
}

void expect_no_mark(const std::string& mark) {
  for (const char* how : {"-backtick", "-dollar", "-quote", "-single", "-newline", "-eod"})
    EXPECT_FALSE(exists(mark + how)) << "gnuplot ran a command from the input: " << mark << how;
}

// The reference still-air case with the given name, its table's path made
// absolute, and `edit` applied, written to dir/file.
template <typename Edit>
std::string write_case(const std::string& dir, const std::string& file, const std::string& name,
                       Edit edit) {
  std::ifstream in(case_path("flat-circular-still-air.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  j["name"] = name;
  j["canopy"]["aero_table"] = case_path("flat-circular.csv");  // relative to the case
  edit(j);
  const std::string path = dir + "/" + file;
  std::ofstream(path) << j.dump(2);
  return path;
}

std::string write_case(const std::string& dir, const std::string& file, const std::string& name) {
  return write_case(dir, file, name, [](nlohmann::json&) {});
}

TEST(PlotInjection, GnuplotStringHoldsNoCharacterOfItsText) {
  std::string every_byte;
  for (int b = 1; b < 256; ++b)
    every_byte += static_cast<char>(b);
  const std::string literal = host::gnuplot_string(every_byte);
  ASSERT_GE(literal.size(), 2u);
  EXPECT_EQ(literal.front(), '"');
  EXPECT_EQ(literal.back(), '"');
  for (size_t i = 1; i + 1 < literal.size(); ++i) {
    const char c = literal[i];
    const bool allowed =
        (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '\\';
    EXPECT_TRUE(allowed) << "byte " << static_cast<int>(static_cast<unsigned char>(c)) << " at "
                         << i;
  }
}

TEST(PlotInjection, GnuplotReadsTheTextBackByteForByte) {
  const std::string dir = scratch_dir("round-trip");
  const std::string mark = dir + "/mark";
  const std::string text = hostile_text(mark) + " \xc3\xa9 end";  // and UTF-8
  const std::string script_path = dir + "/print.gp", printed = dir + "/printed.txt";
  std::ofstream(script_path) << "set print " << host::gnuplot_string(printed) << "\n"
                             << "print " << host::gnuplot_string(text) << "\n";
  ASSERT_EQ(std::system(("gnuplot '" + script_path + "'").c_str()), 0);
  EXPECT_EQ(read_text(printed), text + "\n");
  expect_no_mark(mark);
}

// The CLI's three plotting commands, with such a case name and a prefix
// holding characters gnuplot would interpret (its commands would touch
// files in the folder the CLI runs in).
TEST(PlotInjection, PlotCommandsDrawHostileNamesAndPrefixes) {
  const std::string dir = scratch_dir("cli");
  const std::string mark = dir + "/mark";
  const std::string a = write_case(dir, "a.json", hostile_text(mark));
  const std::string b = write_case(dir, "b.json", "second " + hostile_text(mark));
  // Inside the shell's single quotes these reach the CLI as written.
  const std::string prefix = "p`touch mark-backtick`\"@x$(touch mark-dollar)";
  const CliHow from_dir{dir, "", ""};

  CliResult r = run_cli("run '" + a + "' -o a.csv --plot '" + prefix + "-run'", dir, from_dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(read_text(dir + "/" + prefix + "-run-trajectory.png").size(), 1000u);
  EXPECT_GT(read_text(dir + "/" + prefix + "-run-attitude.png").size(), 1000u);

  r = run_cli("compare '" + a + "' '" + b + "' --plot '" + prefix + "-compare'", dir, from_dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(read_text(dir + "/" + prefix + "-compare-trajectory.png").size(), 1000u);

  r = run_cli("montecarlo '" + a + "' --runs 4 --seed 1 --plot '" + prefix + "-mc'", dir, from_dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(read_text(dir + "/" + prefix + "-mc-footprint.png").size(), 1000u);
  EXPECT_GT(read_text(dir + "/" + prefix + "-mc-importance.png").size(), 1000u);
  expect_no_mark(mark);
}

TEST(CompareOutputs, EveryCsvStaysInThePrefixsFolderAndNoneIsLost) {
  const std::string dir = scratch_dir("compare");
  const std::string a = write_case(dir, "a.json", "../escaped/a");
  const std::string b = write_case(dir, "b.json", "b c");
  CliResult r = run_cli("compare '" + a + "' '" + b + "' --plot '" + dir + "/c'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(parse_csv(read_text(dir + "/c-.._escaped_a.csv")).rows.size(), 401u);
  EXPECT_EQ(parse_csv(read_text(dir + "/c-b_c.csv")).rows.size(), 401u);
  // Two names that give the same file: refused before anything is written.
  const std::string a2 = write_case(dir, "a2.json", "b/c");
  r = run_cli("compare '" + b + "' '" + a2 + "' --plot '" + dir + "/d'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("would both write"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(dir + "/d-b_c.csv"));
  EXPECT_FALSE(exists(dir + "/d-trajectory.png"));
}

// The case file's text with `replacement` in place of the first
// occurrence of `what`.
std::string write_edited_case(const std::string& dir, const std::string& file,
                              const std::string& what, const std::string& replacement) {
  std::string text = read_text(case_path("flat-circular-still-air.json"));
  const size_t at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  if (at != std::string::npos) text.replace(at, what.size(), replacement);
  const std::string table = "\"flat-circular.csv\"";
  const size_t table_at = text.find(table);
  if (table_at != std::string::npos)
    text.replace(table_at, table.size(), "\"" + case_path("flat-circular.csv") + "\"");
  const std::string path = dir + "/" + file;
  std::ofstream(path) << text;
  return path;
}

TEST(CaseNumbers, BeyondADoublesRangeAreAReadersErrorInEverySubcommand) {
  const std::string dir = scratch_dir("huge");
  const std::string digits(400, '7');
  const std::string description = "\"description\": ";
  const std::vector<std::string> cases = {
      write_edited_case(dir, "description.json", description, description + "1e400, \"x\": "),
      write_edited_case(dir, "digits.json", description, description + digits + ", \"x\": "),
      write_edited_case(dir, "negative.json", "\"step\": ", "\"step\": -1e999, \"x\": "),
  };
  for (const std::string& c : cases) {
    for (const std::string& command : {"run '" + c + "'", "modes '" + c + "'",
                                       "sensitivity '" + c + "'", "montecarlo '" + c + "' --runs 2",
                                       "compare '" + c + "' '" + c + "' --plot '" + dir + "/p'"}) {
      const CliResult r = run_cli(command, dir);
      EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
      EXPECT_NE(r.err.find("out of range"), std::string::npos) << command << "\n" << r.err;
    }
  }
}

// Standard output into a file the shell limits to 512 bytes (ulimit -f 1,
// with SIGXFSZ ignored so that a write beyond fails with EFBIG instead of
// killing the program): an ordinary file standing for a full device.
CliHow into_limited_file(const std::string& dir) {
  return {"", "trap '' XFSZ; ulimit -f 1; ", dir + "/limited.stdout"};
}

CliHow into_device(const std::string& device) {
  return {"", "", device};
}

TEST(StandardOutput, AFailedWriteIsExitFourInEveryCommand) {
  const std::string dir = scratch_dir("stdout");
  const std::string c = "'" + case_path("flat-circular-still-air.json") + "'";
  ASSERT_EQ(run_cli("run " + c + " -o '" + dir + "/a.csv'", dir).exit_code, 0);
  const std::vector<std::string> commands = {
      "run " + c,  // the CSV on stdout
      "run " + c + " -o '" + dir + "/t.csv' --table 1",
      "modes " + c,
      "sensitivity " + c,
      "montecarlo " + c + " --runs 3 --duration 5",
      "diff '" + dir + "/a.csv' '" + dir + "/a.csv'",
  };
  struct stat st {};
  const bool dev_full = stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode);
  for (const std::string& command : commands) {
    const CliResult limited = run_cli(command, dir, into_limited_file(dir));
    EXPECT_EQ(limited.exit_code, 4) << command << "\n" << limited.err;
    // (With -o the limit stops the file's write too: "cannot write" either.)
    EXPECT_NE(limited.err.find("cannot write"), std::string::npos) << command << "\n"
                                                                   << limited.err;
    if (dev_full) {
      EXPECT_EQ(run_cli(command, dir, into_device("/dev/full")).exit_code, 4) << command;
    }
  }
  // A short output too, which only the last flush writes.
  if (dev_full) {
    EXPECT_EQ(run_cli("--version", dir, into_device("/dev/full")).exit_code, 4);
  }
}

TEST(MonteCarloFailures, EveryRunFailedIsExitThreeWithTheFirstError) {
  // Vacuum, no gravity, pitching through 90 deg: every run meets the Euler
  // singularity whatever its dispersed inputs.
  const std::string dir = scratch_dir("montecarlo");
  const std::string path = write_case(dir, "singular.json", "singular", [](nlohmann::json& j) {
    j["environment"] = {{"rho", 0.0}, {"g", 0.0}};
    j["initial"] = {{"theta_deg", 80.0}, {"q_deg_s", 60.0}};
  });
  const CliResult r = run_cli("montecarlo '" + path + "' --runs 4 --sigma-theta-deg 0.1 -o '" +
                                  dir + "/mc.csv' --plot '" + dir + "/mc'",
                              dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("all 4 runs failed; run 0:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Euler-angle singularity"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(exists(dir + "/mc.csv"));
  EXPECT_FALSE(exists(dir + "/mc-footprint.png"));
}

}  // namespace
}  // namespace chutedyn::test
