// `chutedyn identify`: a case's parameters fitted to a recorded drop by
// nonlinear least squares (Ceres Solver), with standard errors,
// correlations and identifiability (lib/docs/identification.md).
#ifndef CHUTEDYN_EXAMPLES_CLI_IDENTIFY_HPP
#define CHUTEDYN_EXAMPLES_CLI_IDENTIFY_HPP

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "dispersion.hpp"
#include "recorded_drop.hpp"
#include "run_case.hpp"

namespace chutedyn::host {

// What identify can fit: the sensitivity tool's inputs (but a sounding's),
// the steady wind's components (wind.velocity.x, .y, .z: a case in still
// air or a steady wind) and every component of the initial state
// (initial.u ... initial.z1, the angles and rates in the case file's deg
// and deg/s). Each with its default bounds.
struct IdentifyInput {
  DropInput input;
  double lower = -1e300, upper = 1e300;
};
std::vector<IdentifyInput> identify_inputs(const Case& c);

// The noise of each column when --sigma does not give it (section 7's
// units): positions 1 m, velocities 0.2 m/s, rates 2 deg/s, angles 1 deg,
// airspeed 0.2 m/s.
double default_sigma(int column);

struct IdentifyOptions {
  std::vector<std::string> fit;                         // names from identify_inputs
  std::map<std::string, double> sigma;                  // column -> noise, section 7's units
  std::map<std::string, std::array<double, 2>> bounds;  // name -> [lower, upper]
  std::string loss = "huber";                           // huber, cauchy or none
  double loss_scale = 3;                                // in standard deviations
  int max_iterations = 100;
  bool continuation = true;  // fit the first quarter, then half, then the whole drop
};

struct FittedParameter {
  std::string name;
  double start = 0, estimate = 0, standard_error = 0, lower = 0, upper = 0;
  bool identifiable = true;
  std::string reason;  // why not, when not
};

struct IdentifyResult {
  std::vector<FittedParameter> parameters;
  std::vector<std::vector<double>> correlation;  // NaN where a parameter is not identifiable
  std::vector<std::string> columns;              // the recorded columns
  std::vector<double> residual_rms;              // per column, its units, at the estimate
  std::vector<double> sigma;                     // per column, as used
  bool sigma_given = false;  // every column's sigma given: the covariance is not scaled
  double sigma_scale = 1;    // sqrt of the reduced chi-square (the covariance's scale)
  bool converged = false;
  std::string termination;  // Ceres' message
  int iterations = 0;
  std::size_t measurements = 0, outliers = 0;  // outliers: |r| > loss_scale sigma at the end
  double cost_start = 0, cost_end = 0;         // 1/2 sum of (r / sigma)^2, unrobustified
  double aic = 0;                              // m ln(RSS / m) + 2 k, weighted
  // With canopy.pitch_damping fitted: the same fit without it (the damping
  // held at the case's value), and whether the unsteady term improves the
  // fit (its AIC lower by more than 2).
  bool unsteady_compared = false, unsteady_improves = false;
  double aic_without_unsteady = 0;
  std::vector<double> residual_rms_without_unsteady;
  Case fitted;                 // the case with the estimates
  std::vector<CsvRow> flight;  // the fitted case's rows at every step
};

// Fits. False with error naming what is wrong: an unknown or repeated
// NAME, a bound that excludes the case's value, a sigma of a column that
// is not recorded or not positive, fewer values than parameters + 1, a
// drop whose last time is beyond 10^8 steps, a case the simulator refuses.
bool identify(const Case& c, const RecordedDrop& drop, const IdentifyOptions& o, IdentifyResult& r,
              std::string& error, const std::function<void(const std::string&)>& progress = {});

// FIT.json.
std::string format_fit_json(const IdentifyResult& r);
// The fitted case's files: the case (JSON, the original case file's text
// with the fitted keys replaced) and, when a table or grid scale was
// fitted, the scaled table or grid it names, written as table_name beside
// it. False with error if the original case file cannot be read again.
bool fitted_case_text(const Case& c, const IdentifyResult& r, const std::string& table_name,
                      std::string& case_json, std::string& table_csv, std::string& error);
// PNG plots (gnuplot): each recorded column measured (points) against the
// fitted case (line), and the residuals, against time.
bool write_fit_plots(const RecordedDrop& drop, const IdentifyResult& r, const std::string& fit_png,
                     const std::string& residuals_png, std::string& error);
// A report for the terminal.
std::string format_fit_report(const IdentifyResult& r);

}  // namespace chutedyn::host

#endif  // CHUTEDYN_EXAMPLES_CLI_IDENTIFY_HPP
