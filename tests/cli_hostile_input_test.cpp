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
#include <sys/sysmacros.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "cli_support.hpp"
#include "plot.hpp"
#include "run_case.hpp"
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
  // Letters, and escapes of exactly three octal digits that no digit
  // follows (gnuplot would read it as part of the escape).
  const auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); };
  const auto octal = [](char c) { return c >= '0' && c <= '7'; };
  for (size_t i = 1; i + 1 < literal.size();) {
    if (letter(literal[i])) {
      ++i;
      continue;
    }
    ASSERT_EQ(literal[i], '\\') << "at " << i;
    ASSERT_LT(i + 4, literal.size());
    EXPECT_TRUE(octal(literal[i + 1]) && octal(literal[i + 2]) && octal(literal[i + 3])) << i;
    i += 4;
    EXPECT_FALSE(literal[i] >= '0' && literal[i] <= '9') << "a digit after the escape at " << i;
  }
}

TEST(PlotInjection, GnuplotReadsTheTextBackByteForByte) {
  const std::string dir = scratch_dir("round-trip");
  const std::string mark = dir + "/mark";
  // UTF-8 too, and digits after a character that is escaped.
  const std::string text = hostile_text(mark) + " \xc3\xa9 end -4183-1 .0554 7";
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

// A value that is a double but beyond float's range, in a float run: it
// becomes float's infinity (not a plain cast, undefined behaviour, which
// the sanitizer build would stop at) and the simulator refuses it by name,
// a reader's exit 2, before any output is written.
TEST(CaseNumbers, BeyondFloatsRangeIsRefusedByNameInAFloatRun) {
  const std::string dir = scratch_dir("beyond-float");
  const std::string path = write_case(
      dir, "area.json", "area", [](nlohmann::json& j) { j["payload"]["reference_area"] = 1e300; });
  const CliResult f = run_cli("run '" + path + "' --scalar float -o '" + dir + "/f.csv'", dir);
  EXPECT_EQ(f.exit_code, 2) << f.err;
  EXPECT_NE(f.err.find("the simulator refused the case's inputs"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("payload"), std::string::npos) << f.err;
  EXPECT_FALSE(exists(dir + "/f.csv"));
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

// Outputs (examples/cli/output_set.hpp): a target that is not a regular
// file, read-only, hard-linked, a dangling link or an input is refused
// before any work (exit 4, named) and is left as it was; a link's target is
// written and keeps its mode; nothing is left half-written or staged.
struct TargetCase {
  std::string name;     // for messages
  std::string target;   // the -o argument, relative to the test's folder
  std::string message;  // expected in the error
};

// Every file in dir whose name starts with '.' (a staged output).
std::vector<std::string> staged_leftovers(const std::string& dir) {
  const std::string list = dir + "/leftovers.txt";
  EXPECT_EQ(std::system(("ls -A '" + dir + "' | grep '^\\.' > '" + list + "'; true").c_str()), 0);
  std::vector<std::string> names;
  std::istringstream in(read_text(list));
  for (std::string line; std::getline(in, line);)
    names.push_back(line);
  return names;
}

TEST(OutputTargets, SpecialReadOnlyLinkedAndInputFilesAreRefusedUntouched) {
  const std::string dir = scratch_dir("targets");
  const std::string c = write_case(dir, "c.json", "targets");
  ASSERT_EQ(mkfifo((dir + "/fifo").c_str(), 0644), 0);
  ASSERT_EQ(mkdir((dir + "/folder").c_str(), 0755), 0);
  std::ofstream(dir + "/read-only.csv") << "old";
  ASSERT_EQ(chmod((dir + "/read-only.csv").c_str(), 0444), 0);
  std::ofstream(dir + "/linked.csv") << "old";
  ASSERT_EQ(link((dir + "/linked.csv").c_str(), (dir + "/other-name.csv").c_str()), 0);
  ASSERT_EQ(symlink("missing-folder/x.csv", (dir + "/dangling.csv").c_str()), 0);
  std::vector<TargetCase> targets = {
      {"a fifo", "fifo", "not a regular file"},
      {"a folder", "folder", "not a regular file"},
      {"a read-only file", "read-only.csv", "is read-only"},
      {"a hard-linked file", "linked.csv", "hard links"},
      {"a dangling link", "dangling.csv", "symbolic link"},
      {"the case itself", "c.json", "is an input"},
      {"the case's table", case_path("flat-circular.csv"), "is an input"},
      {"a missing folder", "no-such-folder/a.csv", "cannot write"},
  };
  // A character device of our own (as /dev/full is; never the real one,
  // which a rename would replace): only where mknod is allowed (root).
  const bool device = mknod((dir + "/device").c_str(), S_IFCHR | 0644, makedev(1, 7)) == 0;
  if (device) targets.push_back({"a device", "device", "not a regular file"});
  const CliHow from_dir{dir, "", ""};
  for (const TargetCase& t : targets) {
    for (const std::string& command :
         {"run '" + c + "' -o '" + t.target + "'", "sensitivity '" + c + "' -o '" + t.target + "'",
          "montecarlo '" + c + "' --runs 2 -o '" + t.target + "'"}) {
      const CliResult r = run_cli(command, dir, from_dir);
      EXPECT_EQ(r.exit_code, 4) << t.name << ": " << command << "\n" << r.err;
      EXPECT_NE(r.err.find(t.message), std::string::npos) << t.name << "\n" << r.err;
      EXPECT_TRUE(r.out.empty()) << t.name << ": refused before any work";
    }
  }
  EXPECT_EQ(read_text(dir + "/read-only.csv"), "old");
  EXPECT_EQ(read_text(dir + "/other-name.csv"), "old");
  struct stat st {};
  ASSERT_EQ(lstat((dir + "/fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  if (device) {
    ASSERT_EQ(lstat((dir + "/device").c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
  }
  EXPECT_TRUE(staged_leftovers(dir).empty());
  // animate's input as its output; compare's plot prefix onto a fifo.
  ASSERT_EQ(run_cli("run '" + c + "' -o run.csv", dir, from_dir).exit_code, 0);
  CliResult r = run_cli("animate run.csv -o run.csv", dir, from_dir);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(parse_csv(read_text(dir + "/run.csv")).rows.size(), 401u);
  ASSERT_EQ(mkfifo((dir + "/p-trajectory.png").c_str(), 0644), 0);
  r = run_cli("compare '" + c + "' '" + write_case(dir, "d.json", "d") + "' --plot p", dir,
              from_dir);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(exists(dir + "/p-targets.csv"));
}

TEST(OutputTargets, ALinkIsFollowedAndAReplacedFileKeepsItsMode) {
  const std::string dir = scratch_dir("link");
  const std::string c = write_case(dir, "c.json", "link");
  std::ofstream(dir + "/real.csv") << "old";
  ASSERT_EQ(chmod((dir + "/real.csv").c_str(), 0640), 0);
  ASSERT_EQ(symlink("real.csv", (dir + "/link.csv").c_str()), 0);
  const CliResult r = run_cli("run '" + c + "' -o link.csv", dir, {dir, "", ""});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(lstat((dir + "/link.csv").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link stays a link";
  ASSERT_EQ(stat((dir + "/real.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(parse_csv(read_text(dir + "/real.csv")).rows.size(), 401u);
  EXPECT_TRUE(staged_leftovers(dir).empty());
}

// Item 12: a command whose plots fail (gnuplot missing: PATH empty of it)
// or whose input is bad writes none of its files and leaves none staged.
TEST(OutputTargets, AFailedCommandWritesNothing) {
  const std::string dir = scratch_dir("partial");
  const std::string c = write_case(dir, "c.json", "partial");
  const std::string d = write_case(dir, "d.json", "second");
  const CliHow no_gnuplot{dir, "export PATH=/nonexistent; ", ""};
  CliResult r = run_cli("run '" + c + "' -o run.csv --plot run", dir, no_gnuplot);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(dir + "/run.csv"));
  EXPECT_FALSE(exists(dir + "/run-trajectory.png"));
  r = run_cli("compare '" + c + "' '" + d + "' --plot cmp", dir, no_gnuplot);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(exists(dir + "/cmp-partial.csv"));
  EXPECT_FALSE(exists(dir + "/cmp-second.csv"));
  r = run_cli("montecarlo '" + c + "' --runs 2 -o mc.csv --plot mc", dir, no_gnuplot);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(exists(dir + "/mc.csv"));
  // An existing output stays as it was.
  std::ofstream(dir + "/kept.csv") << "old";
  r = run_cli("run '" + c + "' -o kept.csv --plot kept", dir, no_gnuplot);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(read_text(dir + "/kept.csv"), "old");
  // animate of a CSV it cannot read: no SVG, not even an empty one.
  std::ofstream(dir + "/bad.csv") << "t,x\n";
  r = run_cli("animate bad.csv -o a.svg", dir, {dir, "", ""});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(exists(dir + "/a.svg"));
  EXPECT_TRUE(staged_leftovers(dir).empty());
}

// Item 5: the work a command may be asked for is limited (limits.hpp),
// and each limit is a named exit 2 before any work.
TEST(InputLimits, TooMuchWorkIsRefusedBeforeItStarts) {
  const std::string dir = scratch_dir("work");
  const std::string long_case = write_case(dir, "long.json", "long", [](nlohmann::json& j) {
    j["integration"]["duration"] = 1e9;  // 1e11 steps: was bad_alloc
  });
  const std::string huge_case = write_case(dir, "huge.json", "huge", [](nlohmann::json& j) {
    j["integration"]["duration"] = 1e300;  // beyond an int64 of steps: was UB
  });
  const std::string c = write_case(dir, "c.json", "c");
  const std::vector<std::string> commands = {
      "run '" + long_case + "'",
      "run '" + huge_case + "'",
      "montecarlo '" + long_case + "' --runs 2",
      "sensitivity '" + long_case + "'",
      "compare '" + long_case + "' '" + c + "' --plot '" + dir + "/p'",
      "run '" + c + "' --step 1e-12",  // never finished
      "run '" + c + "' -o '" + dir + "/t.csv' --table 1e-9",
      "montecarlo '" + c + "' --duration 1e6",  // never finished
      "montecarlo '" + c + "' --runs 1000000 --duration 2000",
  };
  for (const std::string& command : commands) {
    const CliResult r = run_cli(command, dir);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find("more than the limit"), std::string::npos) << command << "\n" << r.err;
  }
  std::int64_t k = 0;
  EXPECT_FALSE(host::whole_multiple(1e300, 0.01, k));
  EXPECT_FALSE(host::whole_multiple(1e20, 1.0, k));  // beyond 2^53 steps
  EXPECT_TRUE(host::whole_multiple(2000.0, 0.01, k));
  EXPECT_EQ(k, 200000);
}

// Items 5, 8 and 13: inputs that are endless, unreadable part-way, folders,
// binary or with a byte order mark, as the case, its table, diff's or
// animate's CSV.
TEST(InputFiles, EveryReaderNamesWhatIsWrongWithItsFile) {
  const std::string dir = scratch_dir("inputs");
  const std::string c = write_case(dir, "c.json", "c");
  ASSERT_EQ(run_cli("run '" + c + "' -o '" + dir + "/run.csv'", dir).exit_code, 0);
  const auto with_table = [&](const std::string& file, const std::string& table) {
    return write_case(dir, file, file,
                      [&](nlohmann::json& j) { j["canopy"]["aero_table"] = table; });
  };
  std::ofstream(dir + "/nul.json") << read_text(c) << std::string(1, '\0') << "{\"x\":";
  std::ofstream(dir + "/nul.csv") << read_text(case_path("flat-circular.csv")) << '\0' << "junk";
  struct Input {
    std::string path, message;
  };
  const std::vector<Input> inputs = {
      {"/dev/zero", "larger than 64 MiB"},
      {"/proc/self/mem", "read error"},  // EIO from the first read
      {dir, "is a folder"},
  };
  for (const Input& in : inputs) {
    const std::vector<std::string> commands = {
        "run '" + in.path + "'",
        "run '" + with_table("t.json", in.path) + "'",
        "diff '" + in.path + "' '" + dir + "/run.csv'",
        "animate '" + in.path + "' -o '" + dir + "/a.svg'",
    };
    for (const std::string& command : commands) {
      const CliResult r = run_cli(command, dir);
      EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
      EXPECT_NE(r.err.find(in.message), std::string::npos) << command << "\n" << r.err;
    }
  }
  // (Random bytes too; read once, as the slowest.)
  const CliResult random = run_cli("diff /dev/urandom '" + dir + "/run.csv'", dir);
  EXPECT_EQ(random.exit_code, 2) << random.err;
  EXPECT_NE(random.err.find("larger than 64 MiB"), std::string::npos) << random.err;
  for (const std::string& command :
       {"run '" + dir + "/nul.json'", "run '" + with_table("n.json", dir + "/nul.csv") + "'"}) {
    const CliResult r = run_cli(command, dir);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find("NUL byte"), std::string::npos) << command << "\n" << r.err;
  }
  // A byte order mark is taken off every input alike: the same run.
  const std::string bom = "\xEF\xBB\xBF";
  std::ofstream(dir + "/bom.csv") << bom << read_text(case_path("flat-circular.csv"));
  std::ofstream(dir + "/bom.json") << bom << read_text(with_table("b.json", dir + "/bom.csv"));
  const CliResult r = run_cli("run '" + dir + "/bom.json'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, read_text(dir + "/run.csv"));
}

// Items 9, 13 and 14: absurd states, loose numbers and keys, and inputs
// that only the simulator's init() used to catch are the reader's named
// errors (exit 2).
TEST(CaseChecks, AbsurdLooseAndCoreCaughtInputsAreNamedReaderErrors) {
  const std::string dir = scratch_dir("checks");
  std::ofstream(dir + "/hex.csv") << "alpha_deg,CL,CD,CM_apex\n0,0,0.8,0\n0x5A,0,0.3,0\n";
  std::ofstream(dir + "/negative-cd.csv") << "alpha_deg,CL,CD,CM_apex\n0,0,0.8,0\n90,0,-0.3,0\n";
  struct Bad {
    std::string name;
    std::function<void(nlohmann::json&)> edit;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {"theta", [](nlohmann::json& j) { j["initial"]["theta_deg"] = 1e300; },
       "initial.theta_deg: beyond the plausibility limit"},
      {"z1", [](nlohmann::json& j) { j["initial"]["z1"] = 1e300; },
       "initial.z1: beyond the plausibility limit"},
      {"hex", [&](nlohmann::json& j) { j["canopy"]["aero_table"] = dir + "/hex.csv"; },
       "finite decimal numbers"},
      {"negative-cd",
       [&](nlohmann::json& j) { j["canopy"]["aero_table"] = dir + "/negative-cd.csv"; },
       "drag coefficient CD is negative"},
      {"tiny-direction",
       [](nlohmann::json& j) {
         j["wind"] = {{"type", "half_sine_gust"},
                      {"amplitude", 5.0},
                      {"start", 1.0},
                      {"duration", 2.0},
                      {"direction", {1e-320, 0, 0}}};
       },
       "wind.direction: must have a length"},
      {"outside-atmosphere",
       [](nlohmann::json& j) {
         j["environment"]["atmosphere"] = "us1976";
         j["environment"]["origin_altitude_msl"] = 30000.0;
       },
       "outside the standard atmosphere"},
  };
  for (const Bad& b : bad) {
    const std::string c = write_case(dir, b.name + ".json", b.name, b.edit);
    const CliResult r = run_cli("run '" + c + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << b.name << "\n" << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.name << "\n" << r.err;
  }
  // What init() alone refuses (a case changed after the reader) is a named
  // input error too, not a failed run.
  host::Case loaded;
  std::string error;
  ASSERT_TRUE(host::load_case(write_case(dir, "late.json", "late"), loaded, error)) << error;
  loaded.initial[state::theta] = 1e30;
  host::RunOutput out;
  EXPECT_EQ(host::run_case(loaded, host::RunOptions{}, out, error), host::RunStatus::bad_input);
  EXPECT_NE(error.find("the simulator refused the case's inputs: initial state beyond"),
            std::string::npos)
      << error;
  // The variable-step mode's steps cannot be counted before the run: it is
  // stopped, a named input error, once they pass the limit (here lowered
  // from 10^8 to 1000, which 4000 s of the drop need more than; at least
  // one step per output interval of 0.1 s).
  loaded.initial[state::theta] = 0.5;
  loaded.duration = 4000;
  host::RunOptions adaptive;
  adaptive.adaptive_tolerance = 1e-6;
  adaptive.max_adaptive_steps = 1000;
  EXPECT_EQ(host::run_case(loaded, adaptive, out, error), host::RunStatus::bad_input);
  EXPECT_NE(error.find("--adaptive: "), std::string::npos) << error;
  EXPECT_NE(error.find("more than the limit of 1e+03 by t = "), std::string::npos) << error;
  adaptive.max_adaptive_steps = 1e8;  // the default: the same run completes
  loaded.duration = 40;
  EXPECT_EQ(host::run_case(loaded, adaptive, out, error), host::RunStatus::ok) << error;
  // A key given twice: refused, with its path.
  std::string text = read_text(write_case(dir, "twice.json", "twice"));
  text.replace(text.find("\"step\""), 6, "\"step\": 0.02, \"step\"");
  std::ofstream(dir + "/twice.json") << text;
  CliResult r = run_cli("run '" + dir + "/twice.json'", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("integration.step: given twice"), std::string::npos) << r.err;
  // Options: infinite, hexadecimal or NaN numbers are no numbers.
  const std::string c = write_case(dir, "c.json", "c");
  for (const char* option : {"--adaptive inf", "--step 0x1p-7", "--step nan"}) {
    r = run_cli("run '" + c + "' " + std::string(option), dir);
    EXPECT_EQ(r.exit_code, 2) << option << "\n" << r.err;
  }
  // diff: inf is no number of a run's CSV (a file against itself included).
  ASSERT_EQ(run_cli("run '" + c + "' -o '" + dir + "/run.csv'", dir).exit_code, 0);
  std::string csv = read_text(dir + "/run.csv");
  csv.replace(csv.find("\n0,") + 1, 1, "inf");
  std::ofstream(dir + "/inf.csv") << csv;
  r = run_cli("diff '" + dir + "/inf.csv' '" + dir + "/inf.csv'", dir);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("not a finite decimal number"), std::string::npos)
      << r.out << r.err;
}

}  // namespace
}  // namespace chutedyn::test
