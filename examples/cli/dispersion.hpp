// Sensitivity analysis and Monte Carlo dispersion of a drop case (the
// paper's "Further investigations"): which inputs change the descent rate,
// the oscillation and the drift, and by how much (lib/docs/dispersion.md).
// Host tool: strings, the heap and threads.
#ifndef CHUTEDYN_EXAMPLES_DISPERSION_HPP
#define CHUTEDYN_EXAMPLES_DISPERSION_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "case_file.hpp"

namespace chutedyn::host {

// What a drop is judged by. The window is the second half of the flight:
// from half the landing time (or half the duration) to the landing (or the
// end), where the first swing has passed.
struct DropMetrics {
  double descent_rate_m_s = 0;  // mean dz1/dt over the window
  double amplitude_deg = 0;     // largest attitude in the window
  double period_s = 0;          // mean spacing of theta's upward zero crossings; 0 if < 2
  double landing_x_m = 0, landing_y_m = 0;  // where z1 reaches the ground, else the end
  double drift_m = 0;                       // horizontal distance of that point from release
  bool landed = false;  // the ground (origin_altitude > 0) was reached within the run
};

// One input that can be varied: its value in the case, and how to set it.
struct DropInput {
  std::string name;  // the case key, or table.cl_scale and the like
  double base = 0;
  bool additive = false;  // Monte Carlo: base + sigma z (angles) rather than base (1 + sigma z)
  std::function<void(Case&, double)> set;
  bool wind_direction = false;  // additive with the wind direction's sigma
};

// The inputs of a case: apparent-mass coefficients (Lamb's values made
// explicit when the case does not override them), masses, inertia, line
// length, payload drag, scale factors of the table's columns, initial w
// and theta; with a sounding, its speed scale and its direction offset.
std::vector<DropInput> drop_inputs(const Case& c);

// Flies the case in double and measures it. False with error on a failed
// run (the step's status and time) or refused parameters.
bool fly(const Case& c, DropMetrics& m, std::string& error);

// The metrics of a finished run (exposed for tests).
DropMetrics measure(const Case& c, const std::vector<std::array<double, 16>>& rows);

struct SensitivityRow {
  std::string input;
  double base = 0, minus = 0, plus = 0;  // the input's values
  bool varied = false;                   // false if the base is 0 (a fraction of it is 0)
  DropMetrics low, high;
};

struct SensitivityResult {
  DropMetrics base;
  double fraction = 0;
  std::vector<SensitivityRow> rows;
};

// Called after each flight or run with how many are done of how many
// (from the worker threads of monte_carlo: it must be thread-safe).
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

bool sensitivity(const Case& c, double fraction, SensitivityResult& out, std::string& error,
                 const ProgressCallback& progress = {});
std::string format_sensitivity_csv(const SensitivityResult& r);
std::string format_sensitivity_report(const Case& c, const SensitivityResult& r);

struct MonteCarloOptions {
  int runs = 1000;
  std::uint64_t seed = 1;
  double sigma = 0.05;           // relative standard deviation of the multiplicative inputs
  double sigma_theta_deg = 5.0;  // standard deviation of the initial theta, deg
  double sigma_wind_direction_deg = 10.0;  // of a sounding's direction (a case with one), deg
  int threads = 0;                         // 0: every hardware thread
  double duration_s = 0;  // > 0: overrides the case's duration (to reach the ground)
  // One shard of the campaign (shard.hpp): runs shard_index,
  // shard_index + shard_count, ... of the runs; 0 of 1: every run.
  int shard_index = 0;
  int shard_count = 1;
  // Drops several at once in SIMD lanes where this CPU and the case allow
  // (lane_campaign.hpp), the same bits as one by one: "auto" (the widest
  // flyer the CPU runs), "off", or a flyer's name ("avx512", "avx2").
  std::string lanes = "auto";
};

struct MonteCarloRun {
  std::vector<double> inputs;  // in drop_inputs() order (guided: wind speed and direction)
  DropMetrics metrics;         // guided: the guided flight
  DropMetrics unguided;        // guided campaigns: the same drop with the commands neutral
  bool ok = false;
  bool flown = false;  // false: another shard's run (inputs and metrics empty)
  std::string error;
};

struct MonteCarloResult {
  std::vector<std::string> input_names;
  std::vector<MonteCarloRun> runs;  // by run index, whatever the threads
  int threads_used = 0;
  int runs_in_lanes = 0;       // runs flown in SIMD lanes (MonteCarloOptions::lanes)
  const char* lanes = "none";  // their instruction set (lane_campaign.hpp)
  bool guided = false;         // a case with guidance: each run flown guided and unguided
  double target_x_m = 0, target_y_m = 0;
  double release_x_m = 0, release_y_m = 0;  // the initial position's x1, y1
  double duration_s = 0;                    // of each run (the case's, or --duration)
};

// Run i draws its inputs from a generator seeded by (seed, i) alone, so the
// result is the same on any number of threads. A Dryden source's seed is
// drawn too (each run its own turbulence). A case with guidance
// (guidance.*): each run's wind is a steady one, its speed |N(mean,
// sigma)| (guidance.wind_speed_mean, _sigma) from a direction uniform in
// [0, 360) deg, in place of the case's, unknown to the guidance but
// through its GNSS; the run is flown guided (its own GNSS noise seed) and
// unguided; the other inputs are not dispersed.
bool monte_carlo(const Case& c, const MonteCarloOptions& o, MonteCarloResult& out,
                 std::string& error, const ProgressCallback& progress = {});
// The same runs without holding them (a campaign of up to 10^9 runs, for
// summaries): each run of the shard is flown (on o.threads threads, in
// blocks of 4,096) and handed to take() with its index, in increasing
// order, on the calling thread. description gets everything of the
// campaign but its runs.
bool monte_carlo_stream(const Case& c, const MonteCarloOptions& o, MonteCarloResult& description,
                        const std::function<void(int, const MonteCarloRun&)>& take,
                        std::string& error, const ProgressCallback& progress = {});
// The CSV and the report are of every run: of a whole campaign (not of a
// shard alone).
std::string format_monte_carlo_csv(const MonteCarloResult& r);
// Means, spreads, the footprint and the correlations, most important first.
// Nothing in it depends on how the runs were flown (threads, shards).
std::string format_monte_carlo_report(const Case& c, const MonteCarloResult& r);
// The landing footprint and the inputs' importance as PNGs, with gnuplot
// (the CLI's PREFIX-footprint.png and PREFIX-importance.png).
bool plot_monte_carlo(const std::string& footprint_png, const std::string& importance_png,
                      const Case& c, const MonteCarloResult& r, std::string& error);

// The landing points of the successful runs (of the guided flights in a
// guided campaign, or with unguided, of the unguided ones): their mean
// point, the radii about it that hold half of them (CEP50) and 95 %
// (CEP95), as the report computes them, and their sample covariance
// (x1 north, y1 east, m^2).
struct LandingFootprint {
  std::size_t count = 0;
  double mean_x_m = 0, mean_y_m = 0;
  double cep50_m = 0, cep95_m = 0;
  double cov_xx = 0, cov_xy = 0, cov_yy = 0;
};
LandingFootprint landing_footprint(const MonteCarloResult& r, bool unguided = false);

// A ring about the footprint's mean point as (x1, y1) vertices, closed
// (the first again at the end) and counterclockwise seen from above
// (east right, north up): a circle of the radius (circle), or the k-sigma
// ellipse of the landings' covariance (ellipse: Mahalanobis distance k).
enum class RingShape { circle, ellipse };
std::vector<std::array<double, 2>> footprint_ring(const LandingFootprint& f, RingShape shape,
                                                  double radius_or_k, int vertices = 72);

// Pearson's correlation of two equal-length series; 0 if either is constant.
double correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_DISPERSION_HPP
