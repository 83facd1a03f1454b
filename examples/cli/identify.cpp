#include "identify.hpp"

#include <ceres/ceres.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "chutedyn/port/host/text_file.hpp"
#include "formatted.hpp"
#include "limits.hpp"
#include "plot.hpp"

namespace chutedyn::host {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kUnbounded = 1e300;

// One recorded value: where it is in the CSV row, its time, value and noise.
struct Measurement {
  double t = 0;
  int column = 0;  // section 7's index (CsvRow)
  double value = 0, sigma = 1;
};

// The fitted case's rows at every step from t = 0 to t_end (rounded up to
// a step); false with error if the simulator refuses the case or a step fails.
bool fly_rows(Case c, double t_end, std::vector<CsvRow>& rows, std::string& error) {
  std::int64_t k = 0;
  c.output_interval = c.step;
  c.duration = std::ceil(t_end / c.step - 1e-9) * c.step;
  if (c.duration <= 0) c.duration = c.step;
  if (!whole_multiple(c.duration, c.step, k)) {
    error = "the drop's duration is not a whole number of steps";
    return false;
  }
  RunOutput out;
  if (run_case(c, RunOptions{}, out, error) != RunStatus::ok) return false;
  rows = std::move(out.rows);
  return true;
}

// The simulated value at t (linear between the steps around it).
double simulated(const std::vector<CsvRow>& rows, double h, double t, int column) {
  const auto last = rows.size() - 1;
  const double at = t / h;
  auto k = static_cast<std::size_t>(std::max(0.0, std::floor(at + 1e-9)));
  if (k >= last) return rows[last][static_cast<std::size_t>(column)];
  const double f = std::clamp(at - static_cast<double>(k), 0.0, 1.0);
  const double a = rows[k][static_cast<std::size_t>(column)];
  const double b = rows[k + 1][static_cast<std::size_t>(column)];
  return a + f * (b - a);
}

// Simulated minus measured, the angles theta, phi, psi wrapped to (-180, 180].
double difference(double sim, const Measurement& m) {
  double d = sim - m.value;
  if (is_wrapped_angle(m.column)) d = d - 360.0 * std::round(d / 360.0);
  return d;
}

// The drop as a function of the parameters: the simulated measurements and
// their Jacobian (central differences), remembered for the last few
// parameter vectors (Ceres asks every measurement's residual at the same
// point in turn).
class DropModel {
 public:
  struct Point {
    std::vector<double> x;
    bool ok = false;
    std::vector<double> y;  // simulated, per measurement
    bool has_jacobian = false;
    std::vector<double> jacobian;  // [i * n + j]: d y_i / d x_j
  };

  DropModel(const Case& base, std::vector<const IdentifyInput*> inputs,
            std::vector<Measurement> measurements, double t_end)
      : base_(base), inputs_(std::move(inputs)), m_(std::move(measurements)), t_end_(t_end) {}

  std::size_t size() const { return inputs_.size(); }
  const std::vector<Measurement>& measurements() const { return m_; }

  Case case_at(const double* x) const {
    Case c = base_;
    for (std::size_t j = 0; j < inputs_.size(); ++j)
      inputs_[j]->input.set(c, x[j]);
    return c;
  }

  // The point at x, with its Jacobian if asked; nullptr if the case at x
  // (or at a difference step around it) cannot be flown.
  const Point* at(const double* x, bool jacobian) {
    Point* p = find(x);
    if (p == nullptr) {
      Point q;
      q.x.assign(x, x + size());
      q.ok = predict(x, q.y);
      cache_.push_back(std::move(q));
      if (cache_.size() > 16) cache_.pop_front();
      p = &cache_.back();
    }
    if (!p->ok) return nullptr;
    if (jacobian && !p->has_jacobian) {
      if (!differentiate(*p)) return nullptr;
      p->has_jacobian = true;
    }
    return p;
  }

  std::string last_error;

 private:
  Point* find(const double* x) {
    for (Point& p : cache_)
      if (std::equal(p.x.begin(), p.x.end(), x)) return &p;
    return nullptr;
  }

  bool predict(const double* x, std::vector<double>& y) {
    std::vector<CsvRow> rows;
    if (!fly_rows(case_at(x), t_end_, rows, last_error)) return false;
    y.resize(m_.size());
    for (std::size_t i = 0; i < m_.size(); ++i)
      y[i] = simulated(rows, base_.step, m_[i].t, m_[i].column);
    return true;
  }

  // Central differences, one-sided at a bound: steps of 10^-5 of the
  // value (at least 10^-5): smooth (a fixed step, no step-size control),
  // so the truncation is ~h^2 and the rounding ~1e-16 / h of the outputs.
  bool differentiate(Point& p) {
    const std::size_t n = size(), m = m_.size();
    p.jacobian.assign(m * n, 0.0);
    std::vector<double> x = p.x, plus, minus;
    for (std::size_t j = 0; j < n; ++j) {
      const double h = 1e-5 * std::max(1.0, std::fabs(p.x[j]));
      const bool up = p.x[j] + h <= inputs_[j]->upper, down = p.x[j] - h >= inputs_[j]->lower;
      x[j] = up ? p.x[j] + h : p.x[j];
      if (!predict(x.data(), plus)) return false;
      x[j] = down ? p.x[j] - h : p.x[j];
      if (!predict(x.data(), minus)) return false;
      x[j] = p.x[j];
      const double span = (up ? h : 0.0) + (down ? h : 0.0);
      if (span == 0) continue;
      for (std::size_t i = 0; i < m; ++i) {
        double d = plus[i] - minus[i];
        if (is_wrapped_angle(m_[i].column)) d -= 360.0 * std::round(d / 360.0);
        p.jacobian[i * n + j] = d / span;
      }
    }
    return true;
  }

  const Case& base_;
  std::vector<const IdentifyInput*> inputs_;
  std::vector<Measurement> m_;
  double t_end_;
  std::deque<Point> cache_;
};

// One measurement's weighted residual (simulated - measured) / sigma.
class MeasurementCost : public ceres::CostFunction {
 public:
  MeasurementCost(DropModel& model, std::size_t i) : model_(model), i_(i) {
    set_num_residuals(1);
    for (std::size_t j = 0; j < model.size(); ++j)
      mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::size_t n = model_.size();
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j)
      x[j] = parameters[j][0];
    const DropModel::Point* p = model_.at(x.data(), jacobians != nullptr);
    if (p == nullptr) return false;  // Ceres rejects the step
    const Measurement& m = model_.measurements()[i_];
    residuals[0] = difference(p->y[i_], m) / m.sigma;
    if (jacobians != nullptr)
      for (std::size_t j = 0; j < n; ++j)
        if (jacobians[j] != nullptr) jacobians[j][0] = p->jacobian[i_ * n + j] / m.sigma;
    return true;
  }

 private:
  DropModel& model_;
  std::size_t i_;
};

ceres::LossFunction* make_loss(const IdentifyOptions& o) {
  if (o.loss == "huber") return new ceres::HuberLoss(o.loss_scale);
  if (o.loss == "cauchy") return new ceres::CauchyLoss(o.loss_scale);
  return nullptr;
}

// 1/2 sum of squared weighted residuals (no loss), and the residuals.
double plain_cost(const DropModel::Point& p, const std::vector<Measurement>& m,
                  std::vector<double>* r = nullptr) {
  double s = 0;
  if (r) r->resize(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double e = difference(p.y[i], m[i]) / m[i].sigma;
    if (r) (*r)[i] = e;
    s += e * e;
  }
  return 0.5 * s;
}

}  // namespace

double default_sigma(int column) {
  if (column >= 1 && column <= 3) return 1.0;    // x1, y1, z1: m
  if (column >= 4 && column <= 6) return 0.2;    // u, v, w: m/s
  if (column >= 7 && column <= 9) return 2.0;    // p, q, r: deg/s
  if (column >= 10 && column <= 14) return 1.0;  // angles: deg
  return 0.2;                                    // airspeed_c: m/s
}

std::vector<IdentifyInput> identify_inputs(const Case& c) {
  std::vector<IdentifyInput> out;
  for (DropInput& d : drop_inputs(c)) {
    if (d.name.rfind("wind.sounding", 0) == 0) continue;  // the Monte Carlo's, not a case key
    IdentifyInput in{d, -kUnbounded, kUnbounded};
    // Physical magnitudes and scale factors are not negative (the core
    // refuses them).
    if (d.name.rfind("canopy.", 0) == 0 || d.name.rfind("payload.", 0) == 0 ||
        d.name.rfind("table.", 0) == 0 || d.name.rfind("grid.", 0) == 0)
      in.lower = 0;
    out.push_back(std::move(in));
  }
  // The unsteady term (off, 0, unless the case sets it): free in sign.
  out.push_back({DropInput{"canopy.pitch_damping", c.params.canopy.pitch_damping, true,
                           [](Case& x, double v) { x.params.canopy.pitch_damping = v; }},
                 -kUnbounded, kUnbounded});
  const auto has = [&](const std::string& name) {
    return std::any_of(out.begin(), out.end(),
                       [&](const IdentifyInput& i) { return i.input.name == name; });
  };
  // The initial state, every component, in the case file's units.
  const char* const names[12] = {"u",         "v",       "w",       "p_deg_s", "q_deg_s", "r_deg_s",
                                 "theta_deg", "phi_deg", "psi_deg", "x1",      "y1",      "z1"};
  for (int i = 0; i < 12; ++i) {
    const std::string name = std::string("initial.") + names[i];
    if (has(name)) continue;
    const bool degrees = i >= 3 && i <= 8;
    const auto k = static_cast<std::size_t>(i);
    const double base = degrees ? rad_to_deg(c.initial[k]) : c.initial[k];
    out.push_back(
        {DropInput{name, base, degrees,
                   [k, degrees](Case& x, double v) { x.initial[k] = degrees ? deg_to_rad(v) : v; }},
         -kUnbounded, kUnbounded});
  }
  // The steady wind's components, for a case in still air or a steady wind.
  const auto& sources = c.wind.sources;
  const bool steady_or_still =
      sources.empty() || (sources.size() == 1 && (sources[0].type == WindType::still ||
                                                  sources[0].type == WindType::steady));
  if (steady_or_still) {
    const std::array<double, 3> v = sources.empty() ? std::array<double, 3>{} : sources[0].velocity;
    const char* const axes[3] = {"x", "y", "z"};
    for (std::size_t a = 0; a < 3; ++a)
      out.push_back({DropInput{std::string("wind.velocity.") + axes[a], v[a], true,
                               [a](Case& x, double value) {
                                 if (x.wind.sources.empty()) x.wind.sources.emplace_back();
                                 WindSourceSpec& w = x.wind.sources[0];
                                 w.type = WindType::steady;
                                 w.velocity[a] = value;
                               }},
                     -kUnbounded, kUnbounded});
  }
  return out;
}

bool identify(const Case& c, const RecordedDrop& drop, const IdentifyOptions& o, IdentifyResult& r,
              std::string& error, const std::function<void(const std::string&)>& progress) {
  r = IdentifyResult{};
  const std::vector<IdentifyInput> all = identify_inputs(c);
  std::vector<IdentifyInput> chosen;
  for (const std::string& name : o.fit) {
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](const IdentifyInput& i) { return i.input.name == name; });
    if (it == all.end()) {
      std::string names;
      for (const IdentifyInput& i : all)
        names += (names.empty() ? "" : ", ") + i.input.name;
      error = "--fit: " + name + " is not an input of this case (" + names + ")";
      return false;
    }
    if (std::any_of(chosen.begin(), chosen.end(),
                    [&](const IdentifyInput& i) { return i.input.name == name; })) {
      error = "--fit: " + name + " is given twice";
      return false;
    }
    chosen.push_back(*it);
  }
  if (chosen.empty()) {
    error = "--fit: no parameter to fit";
    return false;
  }
  for (const auto& bound : o.bounds) {
    const std::string& name = bound.first;
    const std::array<double, 2>& b = bound.second;
    auto it = std::find_if(chosen.begin(), chosen.end(),
                           [&](const IdentifyInput& i) { return i.input.name == name; });
    if (it == chosen.end()) {
      error = "--bounds: " + name + " is not fitted (--fit)";
      return false;
    }
    if (!(b[0] < b[1])) {
      error = "--bounds: " + name + ": the lower bound must be below the upper";
      return false;
    }
    it->lower = b[0];
    it->upper = b[1];
  }
  for (const IdentifyInput& i : chosen)
    if (!(i.input.base >= i.lower && i.input.base <= i.upper)) {
      error = "--bounds: " + i.input.name + ": the case's value " + formatted("%g", i.input.base) +
              " is outside [" + formatted("%g", i.lower) + ", " + formatted("%g", i.upper) + "]";
      return false;
    }
  // The noise of each recorded column.
  r.columns = drop.columns;
  r.sigma_given = true;
  for (const auto& [column, s] : o.sigma) {
    if (std::find(drop.columns.begin(), drop.columns.end(), column) == drop.columns.end()) {
      error = "--sigma: " + column + " is not a column of the recorded drop";
      return false;
    }
    if (!(std::isfinite(s) && s > 0)) {
      error = "--sigma: " + column + " must be a positive number";
      return false;
    }
  }
  for (std::size_t j = 0; j < drop.columns.size(); ++j) {
    const auto it = o.sigma.find(drop.columns[j]);
    if (it == o.sigma.end()) r.sigma_given = false;
    r.sigma.push_back(it == o.sigma.end() ? default_sigma(drop.column_index[j]) : it->second);
  }
  if (!(o.loss == "huber" || o.loss == "cauchy" || o.loss == "none")) {
    error = "--loss: " + o.loss + " (huber, cauchy or none)";
    return false;
  }
  if (!(o.loss_scale > 0 && std::isfinite(o.loss_scale))) {
    error = "--loss: the scale must be a positive number of standard deviations";
    return false;
  }
  std::vector<Measurement> measurements;
  for (std::size_t i = 0; i < drop.t.size(); ++i)
    for (std::size_t j = 0; j < drop.columns.size(); ++j)
      if (!std::isnan(drop.values[i][j]))
        measurements.push_back({drop.t[i], drop.column_index[j], drop.values[i][j], r.sigma[j]});
  const std::size_t n = chosen.size();
  if (measurements.size() < n + 1) {
    error = "the recorded drop has " + std::to_string(measurements.size()) +
            " values: too few for " + std::to_string(n) + " parameters (at least " +
            std::to_string(n + 1) + ")";
    return false;
  }
  const double t_last = drop.t.back();
  error = beyond_limit("the recorded drop", t_last / c.step, kMaxStepsPerRun, "steps");
  if (!error.empty()) return false;

  std::vector<const IdentifyInput*> inputs;
  for (const IdentifyInput& i : chosen)
    inputs.push_back(&i);
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j)
    x[j] = chosen[j].input.base;
  {  // The case as given must fly the whole recorded time.
    DropModel start(c, inputs, measurements, t_last);
    const DropModel::Point* p = start.at(x.data(), false);
    if (p == nullptr) {
      error = "the case with its own values: " + start.last_error;
      return false;
    }
    r.cost_start = plain_cost(*p, measurements);
  }

  // Continuation in time: the first quarter, then half, then all of the
  // drop, each from the estimate before (an oscillating canopy's phase is
  // found on a short window before a long one can be matched).
  std::vector<double> windows = {t_last};
  if (o.continuation) windows = {0.25 * t_last, 0.5 * t_last, t_last};
  std::unique_ptr<DropModel> model;
  std::unique_ptr<ceres::Problem> problem;
  ceres::Solver::Summary summary;
  for (const double window : windows) {
    std::vector<Measurement> inside;
    for (const Measurement& m : measurements)
      if (m.t <= window) inside.push_back(m);
    if (inside.size() < n + 1 && window < t_last) continue;
    model = std::make_unique<DropModel>(c, inputs, inside, window);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    problem = std::make_unique<ceres::Problem>(po);
    std::vector<double*> blocks;
    for (std::size_t j = 0; j < n; ++j)
      blocks.push_back(&x[j]);
    for (std::size_t i = 0; i < inside.size(); ++i)
      problem->AddResidualBlock(new MeasurementCost(*model, i), make_loss(o), blocks);
    for (std::size_t j = 0; j < n; ++j) {
      if (chosen[j].lower > -kUnbounded) problem->SetParameterLowerBound(&x[j], 0, chosen[j].lower);
      if (chosen[j].upper < kUnbounded) problem->SetParameterUpperBound(&x[j], 0, chosen[j].upper);
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = o.max_iterations;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    so.function_tolerance = 1e-10;
    so.parameter_tolerance = 1e-10;
    so.gradient_tolerance = 1e-12;
    ceres::Solve(so, problem.get(), &summary);
    r.iterations += static_cast<int>(summary.iterations.size()) - 1;
    if (progress)
      progress(formatted("window to t = %.3g s: cost %.6g -> %.6g, %d iterations", window,
                         summary.initial_cost, summary.final_cost,
                         static_cast<int>(summary.iterations.size()) - 1));
  }
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.termination = summary.message;
  r.measurements = measurements.size();

  // At the estimate: the residuals, and the Jacobian for identifiability.
  const DropModel::Point* p = model->at(x.data(), true);
  if (p == nullptr) {
    error = "the fitted case: " + model->last_error;
    return false;
  }
  std::vector<double> residual;
  r.cost_end = plain_cost(*p, measurements, &residual);
  for (const double e : residual)
    if (o.loss != "none" && std::fabs(e) > o.loss_scale) ++r.outliers;
  const std::size_t m = measurements.size();
  r.residual_rms.assign(drop.columns.size(), 0.0);
  std::vector<std::size_t> per_column(drop.columns.size(), 0);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < drop.columns.size(); ++j)
      if (drop.column_index[j] == measurements[i].column) {
        const double d = difference(p->y[i], measurements[i]);
        r.residual_rms[j] += d * d;
        ++per_column[j];
      }
  for (std::size_t j = 0; j < drop.columns.size(); ++j)
    r.residual_rms[j] =
        per_column[j] ? std::sqrt(r.residual_rms[j] / static_cast<double>(per_column[j])) : kNaN;

  // Identifiability: a parameter no recorded value depends on, or one of a
  // combination the data see only as a whole (a singular value of the
  // Jacobian with its columns normalised below 10^-6 of the largest).
  r.parameters.resize(n);
  Eigen::MatrixXd J(m, n);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < n; ++j)
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          p->jacobian[i * n + j] / measurements[i].sigma;
  Eigen::VectorXd norms = J.colwise().norm();
  const double largest = norms.maxCoeff();
  for (std::size_t j = 0; j < n; ++j) {
    FittedParameter& f = r.parameters[j];
    f.name = chosen[j].input.name;
    f.start = chosen[j].input.base;
    f.estimate = x[j];
    f.lower = chosen[j].lower;
    f.upper = chosen[j].upper;
    if (!(norms(static_cast<Eigen::Index>(j)) > 1e-12 * largest) || largest == 0) {
      f.identifiable = false;
      f.reason = "no recorded value depends on it (its column of the Jacobian is zero)";
    }
  }
  {
    Eigen::MatrixXd scaled = J;
    for (Eigen::Index j = 0; j < scaled.cols(); ++j)
      if (norms(j) > 0) scaled.col(j) /= norms(j);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    for (Eigen::Index k = 0; k < s.size(); ++k) {
      if (s(k) >= 1e-6 * s(0)) continue;
      std::vector<std::size_t> involved;
      for (Eigen::Index j = 0; j < s.size(); ++j)
        if (std::fabs(svd.matrixV()(j, k)) >= 0.3) involved.push_back(static_cast<std::size_t>(j));
      std::string names;
      for (const std::size_t j : involved)
        names += (names.empty() ? "" : ", ") + r.parameters[j].name;
      for (const std::size_t j : involved) {
        if (!r.parameters[j].identifiable) continue;
        r.parameters[j].identifiable = false;
        r.parameters[j].reason = "the data see only a combination of " + names +
                                 " (the Jacobian's columns are dependent: singular value " +
                                 formatted("%.2g", s(k) / s(0)) + " of the largest)";
      }
    }
  }
  // The covariance of the identifiable ones (Ceres; the others held fixed).
  std::vector<std::size_t> seen;
  for (std::size_t j = 0; j < n; ++j) {
    if (r.parameters[j].identifiable)
      seen.push_back(j);
    else
      problem->SetParameterBlockConstant(&x[j]);
  }
  const double dof = static_cast<double>(m) - static_cast<double>(seen.size());
  r.sigma_scale = r.sigma_given || dof <= 0 ? 1.0 : std::sqrt(2.0 * r.cost_end / dof);
  r.correlation.assign(n, std::vector<double>(n, kNaN));
  if (!seen.empty()) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.num_threads = 1;
    ceres::Covariance covariance(co);
    std::vector<std::pair<const double*, const double*>> pairs;
    for (const std::size_t a : seen)
      for (const std::size_t b : seen)
        if (a <= b) pairs.emplace_back(&x[a], &x[b]);
    if (covariance.Compute(pairs, problem.get())) {
      const double scale2 = r.sigma_scale * r.sigma_scale;
      std::vector<double> var(n, kNaN);
      for (const std::size_t a : seen) {
        double v = 0;
        covariance.GetCovarianceBlock(&x[a], &x[a], &v);
        var[a] = v;
        r.parameters[a].standard_error = std::sqrt(v * scale2);
      }
      for (const std::size_t a : seen)
        for (const std::size_t b : seen) {
          double v = 0;
          covariance.GetCovarianceBlock(&x[std::min(a, b)], &x[std::max(a, b)], &v);
          r.correlation[a][b] = v / std::sqrt(var[a] * var[b]);
        }
    } else {
      for (const std::size_t a : seen) {
        r.parameters[a].identifiable = false;
        r.parameters[a].reason = "the covariance could not be computed (a rank-deficient Jacobian)";
      }
    }
  }
  const auto k = static_cast<double>(seen.size());
  r.aic = static_cast<double>(m) * std::log(2.0 * r.cost_end / static_cast<double>(m)) + 2.0 * k;
  // The unsteady term: is it worth its parameter?
  const auto damping = std::find(o.fit.begin(), o.fit.end(), "canopy.pitch_damping");
  if (damping != o.fit.end()) {
    IdentifyOptions without = o;
    without.fit.erase(without.fit.begin() + (damping - o.fit.begin()));
    without.bounds.erase("canopy.pitch_damping");
    r.unsteady_compared = true;
    if (without.fit.empty()) {  // the case as it is
      r.aic_without_unsteady =
          static_cast<double>(m) * std::log(2.0 * r.cost_start / static_cast<double>(m));
    } else {
      IdentifyResult q;
      if (!identify(c, drop, without, q, error)) {
        error = "the fit without canopy.pitch_damping: " + error;
        return false;
      }
      r.aic_without_unsteady = q.aic;
      r.residual_rms_without_unsteady = q.residual_rms;
    }
    r.unsteady_improves = r.aic < r.aic_without_unsteady - 2;
  }
  r.fitted = model->case_at(x.data());
  if (!fly_rows(r.fitted, t_last, r.flight, error)) {
    error = "the fitted case: " + error;
    return false;
  }
  return true;
}

std::string format_fit_json(const IdentifyResult& r) {
  using nlohmann::ordered_json;
  const auto number = [](double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(); };
  ordered_json j;
  ordered_json params = ordered_json::object();
  ordered_json names = ordered_json::array();
  for (const FittedParameter& f : r.parameters) {
    ordered_json e;
    e["estimate"] = f.estimate;
    if (f.identifiable) e["standard_error"] = f.standard_error;
    e["identifiable"] = f.identifiable;
    if (!f.identifiable) e["reason"] = f.reason;
    e["start"] = f.start;
    e["lower"] = number(f.lower > -kUnbounded ? f.lower : kNaN);
    e["upper"] = number(f.upper < kUnbounded ? f.upper : kNaN);
    params[f.name] = e;
    names.push_back(f.name);
  }
  j["parameters"] = params;
  j["order"] = names;
  ordered_json corr = ordered_json::array();
  for (const auto& row : r.correlation) {
    ordered_json line = ordered_json::array();
    for (const double v : row)
      line.push_back(number(v));
    corr.push_back(line);
  }
  j["correlation"] = corr;
  ordered_json rms = ordered_json::object(), sigma = ordered_json::object();
  for (std::size_t i = 0; i < r.columns.size(); ++i) {
    rms[r.columns[i]] = number(r.residual_rms[i]);
    sigma[r.columns[i]] = r.sigma[i];
  }
  j["residual_rms"] = rms;
  j["sigma"] = sigma;
  j["sigma_given"] = r.sigma_given;
  j["sigma_scale"] = r.sigma_scale;
  j["converged"] = r.converged;
  j["termination"] = r.termination;
  j["iterations"] = r.iterations;
  j["measurements"] = r.measurements;
  j["outliers"] = r.outliers;
  j["cost"] = {{"start", r.cost_start}, {"end", r.cost_end}};
  j["aic"] = number(r.aic);
  if (r.unsteady_compared) {
    ordered_json u;
    u["aic_without"] = number(r.aic_without_unsteady);
    u["aic_with"] = number(r.aic);
    if (!r.residual_rms_without_unsteady.empty()) {
      ordered_json w = ordered_json::object();
      for (std::size_t i = 0; i < r.columns.size(); ++i)
        w[r.columns[i]] = number(r.residual_rms_without_unsteady[i]);
      u["residual_rms_without"] = w;
    }
    u["improves"] = r.unsteady_improves;
    j["unsteady"] = u;
  }
  return j.dump(2) + "\n";
}

bool fitted_case_text(const Case& c, const IdentifyResult& r, const std::string& table_name,
                      std::string& case_json, std::string& table_csv, std::string& error) {
  using nlohmann::ordered_json;
  std::string text;
  if (!port::host::read_text_file(c.path, text, error)) return false;
  ordered_json j = ordered_json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = c.path + ": no longer a JSON object";
    return false;
  }
  const Case& f = r.fitted;
  // The files the case names, by absolute path (the fitted case is written elsewhere).
  const auto absolute = [](const std::string& p) {
    return std::filesystem::absolute(std::filesystem::path(p)).lexically_normal().string();
  };
  if (!c.aero_table_path.empty()) j["canopy"]["aero_table"] = absolute(c.aero_table_path);
  if (!c.aero_grid_path.empty()) j["canopy"]["aero_grid"] = absolute(c.aero_grid_path);
  if (j.contains("wind") && j["wind"].is_object() && j["wind"].value("type", "") == "sounding" &&
      !c.wind.sources.empty())
    j["wind"]["file"] = absolute(c.wind.sources[0].sounding_path);
  table_csv.clear();
  for (const FittedParameter& p : r.parameters) {
    const std::string& n = p.name;
    if (n.rfind("canopy.apparent_mass.", 0) == 0) {
      const ApparentMassCoefficients<double>& a = f.params.canopy.apparent_mass;
      j["canopy"]["apparent_mass_coefficients"] = {
          {"k1", a.k1}, {"k3", a.k3}, {"k1p", a.k1p}, {"k3p", a.k3p}};
    } else if (n.rfind("table.", 0) == 0) {
      table_csv = "alpha_deg,CL,CD,CM_apex\n";
      for (const TableRow& t : f.table)
        table_csv += formatted("%.17g,%.17g,%.17g,%.17g\n", t.alpha_deg, t.cl, t.cd, t.cm_apex);
      j["canopy"]["aero_table"] = table_name;
    } else if (n.rfind("grid.", 0) == 0) {
      table_csv = std::string(kAeroGridHeader) + "\n";
      for (const GridRow& g : f.grid)
        table_csv += formatted("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", g.alpha_deg,
                               g.azimuth_deg, g.cx, g.cy, g.cz, g.cl_apex, g.cm_apex, g.cn_apex);
      j["canopy"]["aero_grid"] = table_name;
    } else if (n.rfind("wind.velocity.", 0) == 0) {
      const std::array<double, 3>& v = f.wind.sources[0].velocity;
      j["wind"] = {{"type", "steady"}, {"velocity", {v[0], v[1], v[2]}}};
    } else {
      // canopy.mass, payload.distance, initial.theta_deg, ...: the case-file key.
      const std::size_t dot = n.find('.');
      j[n.substr(0, dot)][n.substr(dot + 1)] = p.estimate;
    }
  }
  if (j.contains("name") && j["name"].is_string())
    j["name"] = j["name"].get<std::string>() + " (fitted by chutedyn identify)";
  case_json = j.dump(2) + "\n";
  return true;
}

bool write_fit_plots(const RecordedDrop& drop, const IdentifyResult& r, const std::string& fit_png,
                     const std::string& residuals_png, std::string& error) {
  const std::size_t k = drop.columns.size();
  const int rows = static_cast<int>((k + 1) / 2), cols = k > 1 ? 2 : 1;
  const double h = r.fitted.step;
  std::string data;
  for (std::size_t j = 0; j < k; ++j) {
    const int column = drop.column_index[j];
    data += formatted("$m%zu << EOD\n", j);
    for (std::size_t i = 0; i < drop.t.size(); ++i)
      if (!std::isnan(drop.values[i][j]))
        data += formatted("%.9g %.9g %.9g\n", drop.t[i], drop.values[i][j],
                          difference(simulated(r.flight, h, drop.t[i], column),
                                     Measurement{drop.t[i], column, drop.values[i][j], 1}));
    data += "EOD\n";
    data += formatted("$s%zu << EOD\n", j);
    for (const CsvRow& row : r.flight)
      data += formatted("%.9g %.9g\n", row[0], row[static_cast<std::size_t>(column)]);
    data += "EOD\n";
  }
  const auto panels = [&](const std::string& png, bool residuals) {
    std::string g = data;
    g += formatted("set terminal pngcairo noenhanced size %d,%d\n", 1000, 280 * rows);
    g += "set output " + gnuplot_string(png) + "\n";
    g += formatted("set multiplot layout %d,%d\n", rows, cols);
    g += "set grid\nset xlabel 's'\n";
    for (std::size_t j = 0; j < k; ++j) {
      g += "set title " +
           gnuplot_string(drop.columns[j] +
                          (residuals ? ": fitted - measured" : ": measured and fitted")) +
           "\n";
      if (residuals)
        g += formatted("plot $m%zu using 1:3 with points pt 7 ps 0.4 notitle\n", j);
      else
        g += formatted(
            "plot $m%zu using 1:2 with points pt 7 ps 0.4 title 'measured', $s%zu using 1:2 with "
            "lines lw 2 title 'fitted'\n",
            j, j);
    }
    g += "unset multiplot\n";
    return run_gnuplot(g, error);
  };
  return panels(fit_png, false) && panels(residuals_png, true);
}

std::string format_fit_report(const IdentifyResult& r) {
  std::string s =
      formatted("identify: %zu recorded values, %d iterations, %s (%s)\n", r.measurements,
                r.iterations, r.converged ? "converged" : "not converged", r.termination.c_str());
  s += formatted("  cost (1/2 sum of squared residuals in sigmas) %.6g -> %.6g; AIC %.6g\n",
                 r.cost_start, r.cost_end, r.aic);
  if (!r.sigma_given)
    s += formatted("  standard errors scaled by the residuals: sqrt(reduced chi-square) %.4g\n",
                   r.sigma_scale);
  if (r.outliers) s += formatted("  %zu values beyond the robust loss's scale\n", r.outliers);
  for (const FittedParameter& p : r.parameters) {
    if (p.identifiable)
      s += formatted("  %-32s %.8g +- %.3g (from %.8g)\n", p.name.c_str(), p.estimate,
                     p.standard_error, p.start);
    else
      s += formatted("  %-32s %.8g, not identifiable: %s\n", p.name.c_str(), p.estimate,
                     p.reason.c_str());
  }
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    s += formatted("  residual rms %-10s %.4g (sigma %.4g)\n", r.columns[i].c_str(),
                   r.residual_rms[i], r.sigma[i]);
  if (r.unsteady_compared)
    s += formatted("  the unsteady term (canopy.pitch_damping): AIC %.6g with, %.6g without: %s\n",
                   r.aic, r.aic_without_unsteady,
                   r.unsteady_improves ? "it improves the fit" : "it does not improve the fit");
  return s;
}

}  // namespace chutedyn::host
