// Monte Carlo campaigns in shards (examples/cli/shard.hpp): merged shards
// are the unsharded campaign byte for byte, in any order, guided or not;
// a missing, repeated, foreign, cut-short or altered shard is refused with
// its name; a shard keeps every number and text exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "shard.hpp"
#include "test_support.hpp"

namespace chutedyn {
namespace {

using test::case_path;
using test::CliResult;
using test::read_text;
using test::run_cli;
using test::scratch_dir;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// The unsharded campaign against its M shards merged in the given order.
void expect_merge_is_unsharded(const std::string& case_file, const std::string& options, int m,
                               const std::vector<int>& order) {
  const std::string dir = scratch_dir("campaign");
  const std::string c = quoted(case_path(case_file));
  const CliResult whole =
      run_cli("montecarlo " + c + " " + options + " -o " + quoted(dir + "/whole.csv"), dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  std::string shards;
  for (int k = 0; k < m; ++k) {
    const std::string shard = dir + "/part" + std::to_string(k) + ".shard";
    const CliResult r =
        run_cli("montecarlo " + c + " " + options + " --threads 1 --shard " + std::to_string(k) +
                    "/" + std::to_string(m) + " -o " + quoted(shard),
                dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("shard " + std::to_string(k) + " of " + std::to_string(m)),
              std::string::npos)
        << r.out;
  }
  for (const int k : order)
    shards += " " + quoted(dir + "/part" + std::to_string(k) + ".shard");
  const CliResult merged = run_cli("merge" + shards + " -o " + quoted(dir + "/merged.csv"), dir);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const std::string a = read_text(dir + "/whole.csv"), b = read_text(dir + "/merged.csv");
  EXPECT_GT(a.size(), 200u);
  EXPECT_EQ(a, b);                   // the CSV, byte for byte
  EXPECT_EQ(whole.out, merged.out);  // and the summary
  EXPECT_NE(merged.out.find("CEP50"), std::string::npos) << merged.out;
}

TEST(ShardMerge, MergedShardsAreTheUnshardedCampaignByteForByte) {
  // 11 runs in 3 shards (4, 4 and 3 runs), given out of order.
  expect_merge_is_unsharded("aeroconical-shear.json", "--runs 11 --seed 5 --duration 20", 3,
                            {2, 0, 1});
}

TEST(ShardMerge, GuidedCampaignMergesByteForByte) {
  // Each run flown guided and unguided: both footprints and their CEPs.
  expect_merge_is_unsharded("aeroconical-guided.json", "--runs 4 --seed 3", 2, {1, 0});
}

TEST(ShardMerge, OneShardOfOneIsTheWholeCampaign) {
  expect_merge_is_unsharded("aeroconical-shear.json", "--runs 5 --duration 10", 1, {0});
}

// The CLI run of shard K of M of the shear case, with extra options.
std::string make_shard(const std::string& dir, const std::string& name, int k, int m,
                       const std::string& extra = "", const std::string& case_file = "") {
  const std::string path = dir + "/" + name;
  const std::string c = case_file.empty() ? case_path("aeroconical-shear.json") : case_file;
  const CliResult r =
      run_cli("montecarlo " + quoted(c) + " --runs 6 --duration 2 " + extra + " --shard " +
                  std::to_string(k) + "/" + std::to_string(m) + " -o " + quoted(path),
              dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return path;
}

CliResult merge_cli(const std::string& dir, const std::vector<std::string>& shards) {
  std::string args = "merge";
  for (const std::string& s : shards)
    args += " " + quoted(s);
  return run_cli(args + " -o " + quoted(dir + "/out.csv"), dir);
}

void expect_refused(const CliResult& r, const std::string& message, const std::string& dir) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(test::exists(dir + "/out.csv"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(ShardMerge, RefusesMissingRepeatedAndForeignShardsByName) {
  const std::string dir = scratch_dir("refusals");
  const std::string s0 = make_shard(dir, "s0", 0, 3), s1 = make_shard(dir, "s1", 1, 3),
                    s2 = make_shard(dir, "s2", 2, 3);
  ASSERT_EQ(merge_cli(dir, {s0, s1, s2}).exit_code, 0);
  std::remove((dir + "/out.csv").c_str());
  expect_refused(merge_cli(dir, {s0, s2}), "shard 1 of 3 of the campaign is missing", dir);
  expect_refused(merge_cli(dir, {s0, s1, s2, s1}), "s1: shard 1 of 3 again (also " + s1 + ")", dir);
  write_text(dir + "/copy", read_text(s2));
  expect_refused(merge_cli(dir, {s0, s1, s2, dir + "/copy"}), "copy: shard 2 of 3 again", dir);
  // Each field of the campaign's identity, from a real run of the CLI.
  const struct {
    const char* extra;
    const char* field;
  } foreign[] = {
      {"--seed 9", "seed 9, not 1"},
      {"--sigma 0.1", "sigma 0.10000000000000001, not 0.050000000000000003"},
      {"--sigma-theta-deg 2", "sigma_theta_deg 2, not 5"},
      {"--duration 3", "duration 3, not 2"},
      {"--sigma-wind-direction-deg 20", "sigma_wind_direction_deg 20, not 10"},
  };
  for (const auto& f : foreign) {
    const std::string other = make_shard(dir, "other", 2, 3, f.extra);
    expect_refused(merge_cli(dir, {s0, s1, other}),
                   "other: not a shard of " + s0 + "'s campaign: " + f.field, dir);
  }
  // Another run count: the shard's own runs do not match, or the field.
  {
    const std::string path = dir + "/runs";
    const CliResult r = run_cli("montecarlo " + quoted(case_path("aeroconical-shear.json")) +
                                    " --runs 7 --duration 2 --shard 2/3 -o " + quoted(path),
                                dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_refused(merge_cli(dir, {s0, s1, path}), "runs 7, not 6", dir);
  }
  // Another shard count.
  expect_refused(merge_cli(dir, {s0, s1, make_shard(dir, "four", 2, 4)}), "shard count 4, not 3",
                 dir);
  // Another case; and the same case name with other contents (its table).
  expect_refused(
      merge_cli(dir, {s0, s1,
                      make_shard(dir, "still", 2, 3, "", case_path("aeroconical-still-air.json"))}),
      "case aeroconical-still-air, not aeroconical-shear", dir);
  {
    const std::string copy_dir = dir + "/edited";
    ASSERT_EQ(std::system(("mkdir -p '" + copy_dir + "'").c_str()), 0);
    write_text(copy_dir + "/aeroconical-shear.json",
               read_text(case_path("aeroconical-shear.json")));
    std::string table = read_text(case_path("aeroconical.csv"));
    table += "\n";  // the same numbers; other bytes
    write_text(copy_dir + "/aeroconical.csv", table);
    const std::string edited =
        make_shard(dir, "edited.shard", 2, 3, "", copy_dir + "/aeroconical-shear.json");
    expect_refused(merge_cli(dir, {s0, s1, edited}), "case_digest", dir);
  }
  // The version and the scalar: written by another build.
  std::string text = read_text(s2);
  std::string v = text;
  v.replace(v.find("version "), std::string("version 0.1.0").size(), "version 9.9.9");
  write_text(dir + "/version", v);
  expect_refused(merge_cli(dir, {s0, s1, dir + "/version"}), "version 9.9.9, not", dir);
  v = text;
  v.replace(v.find("scalar double"), 13, "scalar float");
  write_text(dir + "/scalar", v);
  expect_refused(merge_cli(dir, {s0, s1, dir + "/scalar"}), "scalar float, not double", dir);
  // A digest that is not the 16 lowercase hex digits campaigns write (an
  // escaped one too: read as 16 characters, it held 14 and was written back
  // so, which the reader then refused).
  {
    const std::size_t at = text.find("case_digest ") + std::string("case_digest ").size();
    for (const char* digest :
         {"4455b52c2%43979e", "4455B52C2C979E00", "4455b52c2c979e0", "4455b52c2c979e0g"}) {
      v = text;
      v.replace(at, 16, digest);
      write_text(dir + "/digest", v);
      expect_refused(merge_cli(dir, {s0, s1, dir + "/digest"}), "digest:4: bad case_digest", dir);
    }
  }
  // Cut short, altered, not a shard at all, not there.
  write_text(dir + "/cut", text.substr(0, text.size() / 2));
  expect_refused(merge_cli(dir, {s0, s1, dir + "/cut"}), "cut short", dir);
  write_text(dir + "/noend", text.substr(0, text.rfind("end ")));
  expect_refused(merge_cli(dir, {s0, s1, dir + "/noend"}), "no end line", dir);
  v = text;
  v.replace(v.find("run 2 "), 6, "run 5 ");
  write_text(dir + "/moved", v);
  expect_refused(merge_cli(dir, {s0, s1, dir + "/moved"}), "run 5 is not this shard's next run (2)",
                 dir);
  v = text;
  v.replace(v.find("end 2"), 5, "end 1");
  write_text(dir + "/count", v);
  expect_refused(merge_cli(dir, {s0, s1, dir + "/count"}), "does not count the runs", dir);
  write_text(dir + "/zeros", std::string(100, '\0'));
  expect_refused(merge_cli(dir, {s0, s1, dir + "/zeros"}), "NUL byte", dir);
  expect_refused(merge_cli(dir, {s0, s1, case_path("aeroconical.csv")}),
                 "not a chutedyn montecarlo shard file", dir);
  expect_refused(merge_cli(dir, {s0, s1, dir + "/none"}), "none: cannot open", dir);
  // The command line.
  EXPECT_EQ(run_cli("merge", dir).exit_code, 2);
  EXPECT_EQ(
      run_cli("montecarlo " + quoted(case_path("aeroconical-shear.json")) + " --shard 1/2", dir)
          .exit_code,
      2);  // no -o
  for (const char* bad : {"2/2", "1", "-1/2", "a/b", "1/0", "0.5/2"})
    EXPECT_EQ(run_cli("montecarlo " + quoted(case_path("aeroconical-shear.json")) + " --shard " +
                          bad + " -o " + quoted(dir + "/x"),
                      dir)
                  .exit_code,
              2)
        << bad;
  EXPECT_EQ(run_cli("montecarlo " + quoted(case_path("aeroconical-shear.json")) +
                        " --runs 3 --shard 0/4 -o " + quoted(dir + "/x"),
                    dir)
                .exit_code,
            2);  // more shards than runs
}

// merge --case: the maps of the unsharded campaign, byte for byte; a map
// without the case, the case without a map, and another case (its name,
// or the same name with other bytes) are refused, nothing written.
TEST(ShardMerge, MergeWithTheCaseWritesTheUnshardedMaps) {
  const std::string dir = scratch_dir("merge-maps");
  const std::string shear = case_path("aeroconical-shear.json");
  const std::string options = " --runs 7 --seed 4 --duration 30";
  const CliResult whole = run_cli("montecarlo " + chutedyn::quoted(shear) + options + " -o " +
                                      chutedyn::quoted(dir + "/whole.csv") + " --geojson " +
                                      chutedyn::quoted(dir + "/whole.geojson") + " --kml " +
                                      chutedyn::quoted(dir + "/whole.kml"),
                                  dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  std::vector<std::string> shards;
  for (int k = 0; k < 3; ++k) {
    shards.push_back(dir + "/p" + std::to_string(k));
    const CliResult r = run_cli("montecarlo " + chutedyn::quoted(shear) + options + " --shard " +
                                    std::to_string(k) + "/3 -o " + chutedyn::quoted(shards.back()),
                                dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string parts = " " + chutedyn::quoted(shards[1]) + " " + chutedyn::quoted(shards[2]) +
                            " " + chutedyn::quoted(shards[0]);
  const std::string maps = " --geojson " + chutedyn::quoted(dir + "/m.geojson") + " --kml " +
                           chutedyn::quoted(dir + "/m.kml");
  const CliResult merged = run_cli("merge" + parts + " --case " + chutedyn::quoted(shear) + maps +
                                       " -o " + chutedyn::quoted(dir + "/m.csv"),
                                   dir);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, whole.out);
  EXPECT_EQ(read_text(dir + "/m.csv"), read_text(dir + "/whole.csv"));
  const std::string geojson = read_text(dir + "/whole.geojson");
  EXPECT_GT(geojson.size(), 1000u);
  EXPECT_EQ(read_text(dir + "/m.geojson"), geojson);
  EXPECT_EQ(read_text(dir + "/m.kml"), read_text(dir + "/whole.kml"));
  // Refusals: exit 2, the reason, no file.
  const auto refused = [&](const std::string& args, const std::string& message) {
    const std::string out = dir + "/r.geojson";
    const CliResult r = run_cli("merge" + parts + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(test::exists(out)) << args;
    EXPECT_FALSE(test::exists(dir + "/r.csv")) << args;
  };
  const std::string to_r = " --geojson " + chutedyn::quoted(dir + "/r.geojson") + " -o " +
                           chutedyn::quoted(dir + "/r.csv");
  refused(to_r, "--geojson and --kml need --case CASE.json");
  refused(" --case " + chutedyn::quoted(shear) + " -o " + chutedyn::quoted(dir + "/r.csv"),
          "--case is for --geojson and --kml");
  refused(" --case " + chutedyn::quoted(case_path("aeroconical-guided.json")) + to_r,
          "is not the shards' case: name aeroconical-guided, not aeroconical-shear");
  // The same name, another description: another digest.
  write_text(dir + "/aeroconical.csv", read_text(case_path("aeroconical.csv")));
  std::string text = read_text(shear);
  const std::size_t at = text.find("Salisbury Plain");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "Somewhere");
  write_text(dir + "/edited.json", text);
  refused(" --case " + chutedyn::quoted(dir + "/edited.json") + to_r,
          "is not the shards' case: case_digest ");
}

TEST(ShardMerge, ShardKeepsEveryNumberAndTextExactly) {
  host::MonteCarloResult r;
  r.input_names = {"a b", "100%", ""};
  r.release_x_m = -12.5;
  r.release_y_m = 0.1;
  r.runs.resize(5);
  const double odd[] = {0.1, -1e-300, 123456789.123456789, std::nextafter(1.0, 2.0),
                        std::numeric_limits<double>::denorm_min()};
  for (int i : {1, 3}) {  // shard 1 of 2
    host::MonteCarloRun& run = r.runs[static_cast<size_t>(i)];
    run.flown = true;
    run.ok = i == 1;
    run.inputs = {odd[i], odd[(i + 1) % 5], odd[(i + 2) % 5]};
    run.metrics.descent_rate_m_s = odd[0];
    run.metrics.landing_y_m = odd[i];
    run.metrics.landed = i == 3;
    if (!run.ok) run.error = "step to t = 1 s failed: euler_singularity 50% \n\ttab";
  }
  host::MonteCarloOptions o;
  o.runs = 5;
  o.shard_index = 1;
  o.shard_count = 2;
  host::CampaignIdentity id;
  id.version = "0.1.0";
  id.case_name = "a case\nwith a newline";
  id.case_digest = "0123456789abcdef";
  id.scalar = "double";
  id.seed = 18446744073709551615ull;
  id.runs = 5;
  id.sigma = 0.05;
  id.duration_s = 60;
  const std::string dir = scratch_dir("exact");
  write_text(dir + "/one", host::format_shard(id, o, r));
  host::MonteCarloOptions o0 = o;
  o0.shard_index = 0;
  host::MonteCarloResult r0 = r;
  for (size_t i = 0; i < r0.runs.size(); ++i)
    r0.runs[i].flown = i % 2 == 0;
  for (int i : {0, 2, 4}) {
    r0.runs[static_cast<size_t>(i)].ok = true;
    r0.runs[static_cast<size_t>(i)].inputs = {1, 2, 3};
  }
  write_text(dir + "/zero", host::format_shard(id, o0, r0));
  host::CampaignIdentity back;
  host::MonteCarloResult m;
  std::string error;
  ASSERT_TRUE(host::merge_shards({dir + "/one", dir + "/zero"}, back, m, error)) << error;
  EXPECT_EQ(back.case_name, id.case_name);
  EXPECT_EQ(back.seed, id.seed);
  EXPECT_EQ(m.input_names, r.input_names);
  EXPECT_EQ(m.release_x_m, -12.5);
  EXPECT_EQ(m.release_y_m, 0.1);
  ASSERT_EQ(m.runs.size(), 5u);
  for (int i : {1, 3}) {
    const host::MonteCarloRun &a = r.runs[static_cast<size_t>(i)],
                              &b = m.runs[static_cast<size_t>(i)];
    EXPECT_EQ(a.inputs, b.inputs);  // exact: 17 significant digits
    EXPECT_EQ(a.ok, b.ok);
    EXPECT_EQ(a.error, b.error);
    EXPECT_EQ(a.metrics.descent_rate_m_s, b.metrics.descent_rate_m_s);
    EXPECT_EQ(a.metrics.landing_y_m, b.metrics.landing_y_m);
    EXPECT_EQ(a.metrics.landed, b.metrics.landed);
  }
  EXPECT_EQ(host::format_monte_carlo_csv(m).find("run,ok,a b,100%,,descent_rate_m_s"), 0u);
}

}  // namespace
}  // namespace chutedyn
