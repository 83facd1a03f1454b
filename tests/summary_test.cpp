// Campaign summaries (examples/cli/campaign_summary.hpp): statistics that
// merge without the per-run records. The co-moments against two-pass
// statistics; the histogram's CEP within its stated resolution of the
// CEP of every run; merged shard summaries against the whole campaign's
// runs; the merge independent of the order given; refusals by name;
// campaigns of 10^8 runs accepted one shard at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "campaign_summary.hpp"
#include "chutedyn/math/random.hpp"
#include "cli_support.hpp"
#include "test_support.hpp"

namespace chutedyn {
namespace {

using host::CampaignSummary;
using host::Comoments;
using host::LandingGrid;
using test::case_path;
using test::CliResult;
using test::read_text;
using test::run_cli;
using test::scratch_dir;

std::string sq(const std::string& s) {
  return "'" + s + "'";
}

void write_summary_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Normal variates of a fixed generator (correlated, offset, scaled).
std::vector<std::vector<double>> correlated_sample(std::size_t n) {
  SplitMix64 mix{42};
  Xoshiro128StarStar g(mix.next());
  std::vector<std::vector<double>> xs;
  for (std::size_t i = 0; i < n; ++i) {
    double a = 0, b = 0, c = 0, unused = 0;
    normal_pair<double>(g, a, b);
    normal_pair<double>(g, c, unused);
    xs.push_back({1e3 + 50 * a, -20 + 3 * a + 7 * b, 0.01 * c});
  }
  return xs;
}

TEST(CampaignSummary, ComomentsMergedInShardsAreTheTwoPassStatistics) {
  const auto xs = correlated_sample(1000);
  const std::size_t d = 3;
  // Two-pass, in long double: the reference.
  std::vector<long double> mean(d, 0), cov(d * d, 0);
  for (const auto& x : xs)
    for (std::size_t i = 0; i < d; ++i)
      mean[i] += static_cast<long double>(x[i]);
  for (auto& m : mean)
    m /= static_cast<long double>(xs.size());
  for (const auto& x : xs)
    for (std::size_t i = 0; i < d; ++i)
      for (std::size_t j = 0; j < d; ++j)
        cov[i * d + j] +=
            (static_cast<long double>(x[i]) - mean[i]) * (static_cast<long double>(x[j]) - mean[j]);
  for (auto& c : cov)
    c /= static_cast<long double>(xs.size() - 1);
  // One pass, and in uneven strided shards merged in order (as the CLI's).
  Comoments whole(d);
  for (const auto& x : xs)
    whole.add(x);
  for (const std::size_t shards : {1u, 3u, 7u, 1000u}) {
    Comoments merged(d);
    for (std::size_t k = 0; k < shards; ++k) {
      Comoments part(d);
      for (std::size_t i = k; i < xs.size(); i += shards)
        part.add(xs[i]);
      merged.merge(part);
    }
    for (const Comoments* m : {&whole, &merged}) {
      ASSERT_EQ(m->n, xs.size());
      for (std::size_t i = 0; i < d; ++i) {
        EXPECT_NEAR(m->mean[i], static_cast<double>(mean[i]),
                    1e-13 * std::abs(static_cast<double>(mean[i])) + 1e-15)
            << shards << " shards, variable " << i;
        for (std::size_t j = 0; j < d; ++j) {
          const double ref = static_cast<double>(cov[i * d + j]);
          const double scale = std::sqrt(static_cast<double>(cov[i * d + i] * cov[j * d + j]));
          EXPECT_NEAR(m->covariance(i, j), ref, 1e-12 * scale) << shards << " " << i << j;
        }
      }
    }
    // Extremes exactly.
    for (std::size_t i = 0; i < d; ++i) {
      double lo = xs[0][i], hi = xs[0][i];
      for (const auto& x : xs) {
        lo = std::min(lo, x[i]);
        hi = std::max(hi, x[i]);
      }
      EXPECT_EQ(merged.min[i], lo);
      EXPECT_EQ(merged.max[i], hi);
    }
  }
}

TEST(CampaignSummary, HistogramCepIsWithinHalfACellDiagonalOfEveryRunsCep) {
  const auto xs = correlated_sample(2001);
  // Landing points: the first two variates as x1, y1 (m).
  const double mx = 1e3, my = -20;
  std::vector<double> distance;
  for (const auto& x : xs)
    distance.push_back(std::hypot(x[0] - mx, x[1] - my));
  std::sort(distance.begin(), distance.end());
  const auto n = static_cast<double>(xs.size());
  for (const double q : {0.5, 0.95}) {
    const double exact = distance[std::min(xs.size() - 1, static_cast<std::size_t>(q * n))];
    double worst = 0;
    for (const double h : {0.1, 1.0, 5.0, 20.0}) {
      LandingGrid g;
      g.cell_m = h;
      g.origin_x_m = 3.3;  // the release point: any corner
      g.origin_y_m = -7.1;
      for (const auto& x : xs)
        g.add(x[0], x[1]);
      const double est = g.radius(mx, my, q);
      EXPECT_LE(std::abs(est - exact), h / std::sqrt(2.0) + 1e-9) << "q " << q << " cell " << h;
      worst = std::max(worst, std::abs(est - exact));
    }
    EXPECT_GT(worst, 0.01);  // a histogram: not the exact value by construction
  }
}

// The case and options of the merge tests: 24 runs of 20 s of the shear case.
const char* const kSummaryCase = "aeroconical-shear.json";
host::MonteCarloOptions summary_options(int k = 0, int m = 1) {
  host::MonteCarloOptions o;
  o.runs = 24;
  o.seed = 5;
  o.duration_s = 20;
  o.threads = 2;
  o.shard_index = k;
  o.shard_count = m;
  return o;
}

TEST(SummaryMerge, MergedShardSummariesAreTheStatisticsOfEveryRun) {
  host::Case c;
  std::string error;
  ASSERT_TRUE(host::load_case(case_path(kSummaryCase), c, error)) << error;
  host::MonteCarloResult every;
  ASSERT_TRUE(host::monte_carlo(c, summary_options(), every, error)) << error;
  const std::string dir = scratch_dir("summary-merge");
  for (const double cell : {1.0, 10.0}) {
    std::vector<std::string> paths;
    for (const int k : {2, 0, 1}) {
      CampaignSummary s;
      ASSERT_TRUE(host::monte_carlo_summary(c, summary_options(k, 3), cell, s, error)) << error;
      paths.push_back(dir + "/s" + std::to_string(k));
      write_summary_text(paths.back(), host::format_summary_file(s));
    }
    CampaignSummary merged, whole;
    ASSERT_TRUE(host::merge_summaries(paths, merged, error)) << error;
    ASSERT_TRUE(host::monte_carlo_summary(c, summary_options(), cell, whole, error)) << error;
    EXPECT_EQ(merged.flown, 24u);
    EXPECT_EQ(merged.ok, 24u);
    // Every variable against the runs themselves.
    const std::size_t k = every.input_names.size();
    ASSERT_EQ(merged.variables.size(), k + 6);
    std::vector<std::vector<double>> columns(k + 6);
    for (const host::MonteCarloRun& run : every.runs) {
      ASSERT_TRUE(run.ok) << run.error;
      const host::DropMetrics& m = run.metrics;
      std::vector<double> x = run.inputs;
      for (const double v : {m.descent_rate_m_s, m.amplitude_deg, m.period_s, m.drift_m,
                             m.landing_x_m, m.landing_y_m})
        x.push_back(v);
      for (std::size_t i = 0; i < x.size(); ++i)
        columns[i].push_back(x[i]);
    }
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const std::vector<double>& v = columns[i];
      double mean = 0;
      for (const double x : v)
        mean += x;
      mean /= static_cast<double>(v.size());
      double ss = 0;
      for (const double x : v)
        ss += (x - mean) * (x - mean);
      const double var = ss / static_cast<double>(v.size() - 1);
      const double scale = std::abs(mean) + std::sqrt(var) + 1e-300;
      for (const CampaignSummary* s : {&merged, &whole}) {
        EXPECT_NEAR(s->moments.mean[i], mean, 1e-13 * scale) << merged.variables[i];
        EXPECT_NEAR(s->moments.covariance(i, i), var, 1e-11 * (var + 1e-300))
            << merged.variables[i];
        EXPECT_EQ(s->moments.min[i], *std::min_element(v.begin(), v.end()));
        EXPECT_EQ(s->moments.max[i], *std::max_element(v.begin(), v.end()));
      }
    }
    // The footprint: mean and covariance as every run's; CEPs within the
    // histogram's resolution.
    const host::LandingFootprint exact = host::landing_footprint(every);
    const host::LandingFootprint est = host::summary_footprint(merged);
    EXPECT_EQ(est.count, exact.count);
    EXPECT_NEAR(est.mean_x_m, exact.mean_x_m, 1e-9);
    EXPECT_NEAR(est.mean_y_m, exact.mean_y_m, 1e-9);
    EXPECT_NEAR(est.cov_xy, exact.cov_xy, 1e-9 * (std::abs(exact.cov_xy) + 1));
    EXPECT_LE(std::abs(est.cep50_m - exact.cep50_m), cell / std::sqrt(2.0) + 1e-9) << cell;
    EXPECT_LE(std::abs(est.cep95_m - exact.cep95_m), cell / std::sqrt(2.0) + 1e-9) << cell;
    // Merged and unsharded: the same counts, extremes and histogram.
    EXPECT_EQ(merged.landing.cells, whole.landing.cells);
    EXPECT_EQ(merged.moments.min, whole.moments.min);
    EXPECT_EQ(merged.moments.max, whole.moments.max);
    EXPECT_EQ(merged.landed, whole.landed);
  }
}

// Shard K of M's summary by the CLI.
std::string cli_summary(const std::string& dir, const std::string& name, int k, int m,
                        const std::string& extra = "") {
  const std::string path = dir + "/" + name;
  const CliResult r = run_cli(
      "montecarlo " + sq(case_path(kSummaryCase)) + " --runs 9 --duration 4 " + extra +
          " --shard " + std::to_string(k) + "/" + std::to_string(m) + " --summary " + sq(path),
      dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("summary of shard " + std::to_string(k) + " of " + std::to_string(m)),
            std::string::npos)
      << r.out;
  return path;
}

CliResult merge_summary_cli(const std::string& dir, const std::vector<std::string>& files,
                            const std::string& out = "out.sum") {
  std::string args = "merge";
  for (const std::string& f : files)
    args += " " + sq(f);
  return run_cli(args + " -o " + sq(dir + "/" + out), dir);
}

TEST(SummaryMerge, MergeByTheCliIsTheSameInAnyOrderAndReadsBackExactly) {
  const std::string dir = scratch_dir("summary-order");
  const std::string a = cli_summary(dir, "a", 0, 3), b = cli_summary(dir, "b", 1, 3),
                    c = cli_summary(dir, "c", 2, 3);
  const CliResult one = merge_summary_cli(dir, {a, b, c}, "one.sum");
  const CliResult two = merge_summary_cli(dir, {c, a, b}, "two.sum");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(read_text(dir + "/one.sum"), read_text(dir + "/two.sum"));
  EXPECT_EQ(one.out, two.out);
  EXPECT_NE(one.out.find("runs: 9 flown, 9 ok, 0 failed"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("CEP50"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("histogram of 1 m cells"), std::string::npos) << one.out;
  // The merged summary is a whole campaign's: merged alone it reads back
  // and writes the same bytes.
  const CliResult again = merge_summary_cli(dir, {dir + "/one.sum"}, "three.sum");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_text(dir + "/one.sum"), read_text(dir + "/three.sum"));
  // The unsharded command prints the report itself.
  const CliResult whole = run_cli("montecarlo " + sq(case_path(kSummaryCase)) +
                                      " --runs 9 --duration 4 --summary " + sq(dir + "/whole.sum"),
                                  dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.out.find("runs: 9 flown, 9 ok"), std::string::npos) << whole.out;
}

void expect_summary_refused(const CliResult& r, const std::string& message,
                            const std::string& dir) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(test::exists(dir + "/out.sum"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(SummaryMerge, RefusesMissingRepeatedForeignAndDamagedSummariesByName) {
  const std::string dir = scratch_dir("summary-refusals");
  const std::string s0 = cli_summary(dir, "s0", 0, 3), s1 = cli_summary(dir, "s1", 1, 3),
                    s2 = cli_summary(dir, "s2", 2, 3);
  expect_summary_refused(merge_summary_cli(dir, {s0, s2}),
                         "shard 1 of 3 of the campaign is missing", dir);
  expect_summary_refused(merge_summary_cli(dir, {s0, s1, s2, s1}), "s1: shard 1 of 3 again", dir);
  expect_summary_refused(
      merge_summary_cli(dir, {s0, s1, cli_summary(dir, "seed", 2, 3, "--seed 2")}),
      "seed: not a summary of " + s0 + "'s campaign: seed 2, not 1", dir);
  expect_summary_refused(
      merge_summary_cli(dir, {s0, s1, cli_summary(dir, "cell", 2, 3, "--cell-m 5")}),
      "cell_m 5, not 1", dir);
  // A shard file among summaries, and the other way round.
  {
    const std::string shard = dir + "/runs.shard";
    ASSERT_EQ(run_cli("montecarlo " + sq(case_path(kSummaryCase)) +
                          " --runs 9 --duration 4 --shard 2/3 -o " + sq(shard),
                      dir)
                  .exit_code,
              0);
    expect_summary_refused(merge_summary_cli(dir, {s0, s1, shard}),
                           "not a chutedyn montecarlo summary file", dir);
  }
  // Cut short, a count changed, a cell's count changed, not symmetric.
  const std::string text = read_text(s2);
  const auto damaged = [&](const std::string& name, const std::string& from,
                           const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    write_summary_text(dir + "/" + name, t);
    return dir + "/" + name;
  };
  write_summary_text(dir + "/cut", text.substr(0, text.size() / 2));
  expect_summary_refused(merge_summary_cli(dir, {s0, s1, dir + "/cut"}), "cut", dir);
  expect_summary_refused(
      merge_summary_cli(dir, {s0, s1, damaged("counts", "counts 3 3", "counts 4 3")}),
      "counts: 4 runs flown; shard 2 of 3 has 3", dir);
  {
    // The first mean not a number.
    const std::size_t mean = text.find("\nmean ") + 6;
    const std::string first = text.substr(mean, text.find(' ', mean) - mean);
    expect_summary_refused(
        merge_summary_cli(dir, {s0, s1, damaged("nan", "\nmean " + first + " ", "\nmean nan ")}),
        "mean: not a finite number", dir);
  }
  {
    // One landing more in a cell than runs ok.
    const std::size_t cell = text.find("\ncell ");
    ASSERT_NE(cell, std::string::npos);
    const std::size_t end = text.find('\n', cell + 1);
    const std::string line = text.substr(cell + 1, end - cell - 1);
    const std::string more = line.substr(0, line.rfind(' ')) + " 4";
    expect_summary_refused(merge_summary_cli(dir, {s0, s1, damaged("cells", line, more)}), "cell",
                           dir);
  }
  // Summaries keep no runs: no plot from them, and no -o CSV beside --summary.
  const CliResult plot =
      run_cli("merge " + sq(s0) + " " + sq(s1) + " " + sq(s2) + " --plot " + sq(dir + "/p"), dir);
  EXPECT_EQ(plot.exit_code, 2);
  EXPECT_NE(plot.err.find("summaries keep none"), std::string::npos) << plot.err;
  const CliResult both =
      run_cli("montecarlo " + sq(case_path(kSummaryCase)) + " --runs 9 --summary " +
                  sq(dir + "/x") + " -o " + sq(dir + "/y.csv"),
              dir);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--summary keeps no run"), std::string::npos) << both.err;
  const CliResult cell = run_cli("montecarlo " + sq(case_path(kSummaryCase)) +
                                     " --runs 9 --cell-m 0 --summary " + sq(dir + "/x"),
                                 dir);
  EXPECT_EQ(cell.exit_code, 2);
  EXPECT_NE(cell.err.find("--cell-m"), std::string::npos) << cell.err;
}

TEST(SummaryMerge, CampaignOfTenToTheEightRunsIsFlownOneShardAtATime) {
  const std::string dir = scratch_dir("summary-1e8");
  // 10^8 runs in 10^6 shards: this shard flies runs 7, 1000007, ... (100).
  const CliResult r =
      run_cli("montecarlo " + sq(case_path(kSummaryCase)) +
                  " --runs 100000000 --duration 2 --shard 7/1000000 --summary " + sq(dir + "/s7"),
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("100 of 100000000 runs, 0 failed"), std::string::npos) << r.out;
  const std::string text = read_text(dir + "/s7");
  EXPECT_NE(text.find("\nruns 100000000\n"), std::string::npos);
  EXPECT_NE(text.find("\ncounts 100 100 "), std::string::npos);
  // A campaign that keeps every run stops at 10^6, by name.
  const CliResult every =
      run_cli("montecarlo " + sq(case_path(kSummaryCase)) +
                  " --runs 100000000 --duration 2 --shard 7/1000000 -o " + sq(dir + "/x"),
              dir);
  EXPECT_EQ(every.exit_code, 2);
  EXPECT_NE(every.err.find("--runs: must be 1 to 1000000 (to 10^9 with --summary)"),
            std::string::npos)
      << every.err;
}

TEST(SummaryMerge, GuidedCampaignSummarisesBothFlights) {
  const std::string dir = scratch_dir("summary-guided");
  const CliResult r = run_cli("montecarlo " + sq(case_path("aeroconical-guided.json")) +
                                  " --runs 4 --seed 3 --summary " + sq(dir + "/g"),
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("unguided landing footprint"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean point from the target"), std::string::npos) << r.out;
  EXPECT_NE(read_text(dir + "/g").find(" unguided_landing_x_m "), std::string::npos);
}

}  // namespace
}  // namespace chutedyn
