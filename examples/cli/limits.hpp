// How much work one command of the CLI may be asked for (README, "Input
// limits"). Each is checked before any work starts and refused as a named
// error (exit 2); the size of an input file is
// port/host/text_file.hpp's.
#ifndef CHUTEDYN_EXAMPLES_CLI_LIMITS_HPP
#define CHUTEDYN_EXAMPLES_CLI_LIMITS_HPP

#include <cstdio>
#include <string>

namespace chutedyn::host {

// Steps of one run (duration / step): 10^8 is 11.5 days at 100 Hz, and
// about a minute of one core.
inline constexpr double kMaxStepsPerRun = 1e8;
// Rows of one run's CSV or OUT table (duration / interval + 1): 10^6 rows
// are 128 MB in memory and about 150 MB of CSV.
inline constexpr double kMaxOutputRows = 1e6;
// Steps of a Monte Carlo campaign's process (the runs of its shard x steps
// per run): 10^9 steps are a few minutes of one core.
inline constexpr double kMaxCampaignSteps = 1e9;
// Runs of a campaign that keeps every run (its CSV, its shards): 10^6.
inline constexpr double kMaxCampaignRuns = 1e6;
// Runs of a campaign of summaries (campaign_summary.hpp), which keeps none
// (each shard process within kMaxCampaignSteps): 10^9.
inline constexpr double kMaxSummaryRuns = 1e9;

// The limit's message when `count` (steps or rows) is beyond `limit`, else
// empty: "<what>: <count> <unit>, more than the <limit> ...".
inline std::string beyond_limit(const std::string& what, double count, double limit,
                                const std::string& unit) {
  if (count <= limit) return {};
  char text[160];
  std::snprintf(text, sizeof text, "%.3g %s, more than the limit of %.0e", count, unit.c_str(),
                limit);
  return what + ": " + text;
}

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_LIMITS_HPP
