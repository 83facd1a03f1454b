// A campaign's drops in SIMD lanes against the same drops one by one, in
// one process: host::monte_carlo with MonteCarloOptions::lanes on and off,
// on one thread, interleaved rounds, after checking that both give the same
// CSV (examples/cli/lane_campaign.hpp). The figure: a 60 s drop of
// aeroconical-shear.json (6,000 steps) in at most 0.5 ms a core.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "dispersion.hpp"
#include "lane_campaign.hpp"

namespace chutedyn::bench {
namespace {

double campaign_ms_per_drop(const host::Case& c, host::MonteCarloOptions o, bool lanes,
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

}  // namespace

TEST_CASE("a campaign's drops in lanes against one by one", "[campaign-lanes]") {
  const bool quick = std::getenv("CHUTEDYN_BENCH_QUICK") != nullptr;
  const host::Case c = load_case_file("aeroconical-shear.json");
  host::MonteCarloOptions o;
  o.runs = quick ? 40 : 400;
  o.duration_s = 60;
  o.threads = 1;
  std::string alone, in_lanes;
  campaign_ms_per_drop(c, o, false, &alone);
  campaign_ms_per_drop(c, o, true, &in_lanes);
  const bool same = alone == in_lanes;
  CHECK(same);
  const int rounds = quick ? 3 : 9;
  std::vector<double> a, l;
  for (int k = 0; k < rounds; ++k) {
    a.push_back(campaign_ms_per_drop(c, o, false, nullptr));
    l.push_back(campaign_ms_per_drop(c, o, true, nullptr));
  }
  std::sort(a.begin(), a.end());
  std::sort(l.begin(), l.end());
  const double ma = a[a.size() / 2], ml = l[l.size() / 2];
  const host::LaneVariant v = host::lane_variant();
  std::printf(
      "a 60 s drop of aeroconical-shear in a campaign, one thread, median of %d rounds of %d "
      "runs: one by one %.3f ms, %s lanes (%d) %.3f ms (x%.2f); CSV identical: %s\n",
      rounds, o.runs, ma, v.name, v.width, ml, ma / ml, same ? "yes" : "no");
}

}  // namespace chutedyn::bench
