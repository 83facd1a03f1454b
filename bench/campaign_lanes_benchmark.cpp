// A campaign's drops in SIMD lanes against the same drops one by one, in
// one process: host::monte_carlo with MonteCarloOptions::lanes on and off,
// on one thread, interleaved rounds, after checking that both give the same
// CSV (examples/cli/lane_campaign.hpp). The figure: a 60 s drop of
// aeroconical-shear.json (6,000 steps) in at most 0.5 ms a core.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "dispersion.hpp"
#include "lane_campaign.hpp"

namespace chutedyn::bench {
namespace {

double campaign_ms_per_drop(const host::Case& c, host::MonteCarloOptions o, const char* lanes,
                            std::string* csv) {
  o.lanes = lanes;
  host::MonteCarloResult r;
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = host::monte_carlo(c, o, r, error);
  const auto t1 = std::chrono::steady_clock::now();
  REQUIRE(ok);
  if (csv != nullptr) *csv = host::format_monte_carlo_csv(r);
  return std::chrono::duration<double, std::milli>(t1 - t0).count() / o.runs;
}

// The flyer's own cost a drop: the case's drop (undispersed) in every lane,
// flown for the campaign's steps with its first and last rows only.
double bare_flight_ms_per_drop(const host::Case& c, const host::LaneVariant& v, double duration_s) {
  host::LaneDrop drop;
  REQUIRE(host::make_lane_drop(c, drop) == Status::ok);
  const std::vector<const host::LaneDrop*> views(static_cast<std::size_t>(v.width), &drop);
  const auto steps = static_cast<std::int64_t>(duration_s / c.step + 0.5);
  std::vector<host::LaneRow> rows(2 * static_cast<std::size_t>(v.width));
  const auto t0 = std::chrono::steady_clock::now();
  const Status s =
      v.fly(views.data(), c.step, steps, steps, rows.data(), sizeof drop, sizeof(host::LaneRow));
  const auto t1 = std::chrono::steady_clock::now();
  REQUIRE(s == Status::ok);
  return std::chrono::duration<double, std::milli>(t1 - t0).count() / v.width;
}

}  // namespace

TEST_CASE("a campaign's drops in lanes against one by one", "[campaign-lanes]") {
  const bool quick = std::getenv("CHUTEDYN_BENCH_QUICK") != nullptr;
  const host::Case c = load_case_file("aeroconical-shear.json");
  host::MonteCarloOptions o;
  o.runs = quick ? 40 : 400;
  o.duration_s = 60;
  o.threads = 1;
  const std::vector<host::LaneVariant> variants = host::lane_variants();
  std::string alone;
  campaign_ms_per_drop(c, o, "off", &alone);
  std::vector<bool> same;
  for (const host::LaneVariant& v : variants) {
    std::string in_lanes;
    campaign_ms_per_drop(c, o, v.name, &in_lanes);
    same.push_back(in_lanes == alone);
    CHECK(same.back());
  }
  const int rounds = quick ? 3 : 9;
  std::vector<double> a;
  std::vector<std::vector<double>> l(variants.size()), bare(variants.size());
  for (int k = 0; k < rounds; ++k) {
    a.push_back(campaign_ms_per_drop(c, o, "off", nullptr));
    for (std::size_t i = 0; i < variants.size(); ++i) {
      l[i].push_back(campaign_ms_per_drop(c, o, variants[i].name, nullptr));
      // As many bare drops as the campaign's, for a comparable time.
      double sum = 0;
      for (int n = 0; n < o.runs; n += variants[i].width)
        sum += bare_flight_ms_per_drop(c, variants[i], o.duration_s);
      bare[i].push_back(sum / ((o.runs + variants[i].width - 1) / variants[i].width));
    }
  }
  const auto median = [](std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return x[x.size() / 2];
  };
  const double ma = median(a);
  std::printf(
      "a 60 s drop of aeroconical-shear in a campaign, one thread, median of %d rounds of %d "
      "runs: one by one %.3f ms",
      rounds, o.runs, ma);
  if (variants.empty()) std::printf("; no lane flyer of this build runs on this CPU");
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const double ml = median(l[i]), mb = median(bare[i]);
    std::printf(", %s lanes (%d) %.3f ms (x%.2f; its bare flights %.3f ms, the campaign %+.1f %%)",
                variants[i].name, variants[i].width, ml, ma / ml, mb, 100 * (ml / mb - 1));
  }
  bool all_same = true;
  for (const bool b : same)
    all_same = all_same && b;
  std::printf("; CSV identical: %s\n", all_same ? "yes" : "no");
}

}  // namespace chutedyn::bench
