// A campaign's statistics without its runs (lib/docs/dispersion.md,
// "Summaries"), for campaigns of up to 10^9 runs in shards:
// `chutedyn montecarlo CASE --shard K/M --summary SUMMARY` flies shard K's
// runs and keeps, of the successful ones, their count, the mean, minimum,
// maximum and co-moments (sums of products of deviations from the mean) of
// every input and result, and a histogram of the landing points on a
// fixed grid; `chutedyn merge SUMMARY...` joins the M summaries into the
// campaign's.
//
// Exact: counts, minima and maxima, the histogram; the means and
// co-moments as Welford's and Chan's updates compute them, run by run in
// each shard and shard by shard in shard order, whatever the order the
// files are given in (so a merge's result does not depend on it; against
// one unsharded summary they differ by rounding only). From the histogram:
// CEP50 and CEP95 about the mean point, each within cell_m / sqrt(2) of
// the value from every run (every landing point is within that of its
// cell's centre, and the k-th smallest of distances each moved by at most
// e moves by at most e).
//
// The summary file (campaign_file.hpp: the text format and the header,
// with the magic "chutedyn-montecarlo-summary 1"), then:
//   cell_m H                 the histogram's cell, m (its grid: the release point at a corner)
//   counts FLOWN OK LANDED UNGUIDED_LANDED
//   first_failure I ERROR    the failed run of lowest index and its message, or "- -"
//   variables D NAME...      the inputs, then the results (unguided_* too in a guided campaign)
//   moments N                the successful runs summed
//   mean V...  min V...  max V...                      D values each
//   comoment I V...          row I of the D x D co-moments, for I = 0 .. D-1
//   cells G COUNT            G: landing (0) or unguided_landing (1), COUNT cells
//   cell IX IY N             N landings in the cell [IX H, (IX + 1) H) x [IY H, (IY + 1) H)
//                            of (x1, y1) from the release point; increasing (IX, IY)
//   end
#ifndef CHUTEDYN_EXAMPLES_CLI_CAMPAIGN_SUMMARY_HPP
#define CHUTEDYN_EXAMPLES_CLI_CAMPAIGN_SUMMARY_HPP

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "campaign_file.hpp"
#include "case_file.hpp"
#include "dispersion.hpp"

namespace chutedyn::host {

// Count, mean, extremes and co-moments of a vector-valued sample.
struct Comoments {
  std::uint64_t n = 0;
  std::vector<double> mean, min, max;
  std::vector<double> c;  // D x D, row-major: sum over the sample of (x_i - mean_i)(x_j - mean_j)

  Comoments() = default;
  explicit Comoments(std::size_t dimension);
  std::size_t dimension() const { return mean.size(); }
  void add(const std::vector<double>& x);  // Welford
  void merge(const Comoments& b);          // Chan, Golub and LeVeque
  // The sample (n - 1) covariance; 0 with fewer than two.
  double covariance(std::size_t i, std::size_t j) const;

 private:
  std::vector<double> deviation_;  // add()'s scratch, reused from one sample to the next
};

// Landing points counted in square cells of a fixed grid.
struct LandingGrid {
  double cell_m = 1;
  double origin_x_m = 0, origin_y_m = 0;  // a corner of cell (0, 0): the release point
  std::map<std::pair<std::int64_t, std::int64_t>, std::uint64_t> cells;
  std::uint64_t count = 0;

  void add(double x_m, double y_m);
  void merge(const LandingGrid& b);  // the same grid
  // The radius about (x, y) that holds the fraction q of the points, as
  // landing_footprint() takes it (the (floor(q n))-th smallest distance,
  // from 0), with each point at its cell's centre: within cell_m / sqrt(2)
  // of the value from the points themselves.
  double radius(double x_m, double y_m, double q) const;
};

inline constexpr double kMinSummaryCell = 0.01, kMaxSummaryCell = 1e4;  // m

struct CampaignSummary {
  CampaignHeader header;
  double cell_m = 1;
  std::uint64_t flown = 0, ok = 0, landed = 0, unguided_landed = 0;
  std::int64_t first_failed_run = -1;  // none
  std::string first_error;
  std::vector<std::string> variables;
  Comoments moments;
  LandingGrid landing, unguided_landing;
  int shards_merged = 1;
};

// Flies the shard of the campaign (o.shard_index of o.shard_count) into its
// summary, holding no run (monte_carlo_stream). False with a message if
// the options or the case are refused (the messages of monte_carlo), or
// cell_m is outside [0.01, 10^4] m.
bool monte_carlo_summary(const Case& c, const MonteCarloOptions& o, double cell_m,
                         CampaignSummary& out, std::string& error,
                         const ProgressCallback& progress = {});

std::string format_summary_file(const CampaignSummary& s);

// Whether the file starts as a summary file does (merge tells summaries
// from shards by it).
bool is_summary_file(const std::string& path);

// Reads and checks the summaries of one campaign (in any order) and joins
// them in shard order. False with a message naming the file and what is
// wrong: not a summary or cut short, a value out of place, a field of
// another campaign (which, both values) or another cell size, a shard
// twice, a shard missing.
bool merge_summaries(const std::vector<std::string>& paths, CampaignSummary& out,
                     std::string& error, const ProgressCallback& progress = {});

// The report: counts, each variable's mean, standard deviation, minimum
// and maximum, the landing footprint (mean point, covariance, 1-sigma
// ellipse, CEP50 and CEP95 with the histogram's resolution), and the
// inputs' correlations with the drift and the descent rate.
std::string format_summary_report(const CampaignSummary& s);

// The footprint of the summary's landings (of the unguided flights with
// unguided) as landing_footprint() gives it for every run: count, mean,
// covariance exact; CEP50 and CEP95 from the histogram.
LandingFootprint summary_footprint(const CampaignSummary& s, bool unguided = false);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_CAMPAIGN_SUMMARY_HPP
