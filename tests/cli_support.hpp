// Running the real command-line tool from a test, and reading its CSV.
#ifndef CHUTEDYN_TESTS_CLI_SUPPORT_HPP
#define CHUTEDYN_TESTS_CLI_SUPPORT_HPP

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace chutedyn::test {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// A fresh folder for files of the running test, under the build tree. The
// test's own name is part of the path: ctest runs tests in parallel.
inline std::string scratch_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test =
      info == nullptr ? "none" : std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : test)
    if (c == '/') c = '_';
  const std::string dir = std::string(CHUTEDYN_TEST_SCRATCH) + "/" + test + "/" + name;
  const std::string cmd = "rm -rf '" + dir + "' && mkdir -p '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "cannot create " << dir;
  return dir;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline bool exists(const std::string& path) {
  return access(path.c_str(), F_OK) == 0;
}

// How run_cli runs the tool: from which folder (empty: the test's), after
// which shell commands (a `ulimit`, a `trap`), and with its standard output
// into which file (empty: captured in CliResult::out).
struct CliHow {
  std::string cwd;
  std::string shell_prefix;
  std::string stdout_path;
};

// Runs `chutedyn ARGS` through the shell; stderr captured, and stdout unless
// `how` sends it elsewhere.
inline CliResult run_cli(const std::string& args, const std::string& dir, const CliHow& how = {}) {
  CliResult r;
  const std::string out = how.stdout_path.empty() ? dir + "/cli.stdout" : how.stdout_path;
  const std::string err = dir + "/cli.stderr";
  const std::string cd = how.cwd.empty() ? "" : "cd '" + how.cwd + "' && ";
  const std::string cmd = cd + how.shell_prefix + "exec '" + CHUTEDYN_CLI + "' " + args + " >'" +
                          out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (how.stdout_path.empty()) r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// The CSV of MODEL.md section 7: header, then rows of 16 numbers.
struct Csv {
  std::string header;
  std::vector<std::array<double, 16>> rows;
  // Column indices.
  static constexpr std::size_t t = 0, x1 = 1, y1 = 2, z1 = 3, u = 4, v = 5, w = 6, p = 7, q = 8,
                               r = 9, theta = 10, phi = 11, psi = 12, attitude = 13, alpha_c = 14,
                               airspeed_c = 15;
};

inline Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::getline(in, csv.header);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::array<double, 16> row{};
    std::istringstream ls(line);
    std::string cell;
    for (size_t i = 0; i < 16 && std::getline(ls, cell, ','); ++i)
      row[i] = std::strtod(cell.c_str(), nullptr);
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace chutedyn::test

#endif  // CHUTEDYN_TESTS_CLI_SUPPORT_HPP
