// chutedyn.montecarlo, chutedyn.sensitivity and chutedyn.modes: the CLI's
// analyses (lib/docs/dispersion.md, lib/docs/stability.md) as numpy arrays.
#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <complex>
#include <functional>
#include <vector>

#include "bindings.hpp"
#include "dispersion.hpp"
#include "modes.hpp"

namespace chutedyn::python {
namespace {

using host::DropMetrics;

py::array_t<double> column(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// Each metric of a list of drops as one array, keyed by the metric's name.
py::dict metrics_arrays(const std::vector<const DropMetrics*>& m) {
  const auto field = [&](const std::function<double(const DropMetrics&)>& f) {
    std::vector<double> v;
    v.reserve(m.size());
    for (const DropMetrics* d : m)
      v.push_back(f(*d));
    return column(v);
  };
  py::dict d;
  d["descent_rate_m_s"] = field([](const DropMetrics& x) { return x.descent_rate_m_s; });
  d["amplitude_deg"] = field([](const DropMetrics& x) { return x.amplitude_deg; });
  d["period_s"] = field([](const DropMetrics& x) { return x.period_s; });
  d["landing_x_m"] = field([](const DropMetrics& x) { return x.landing_x_m; });
  d["landing_y_m"] = field([](const DropMetrics& x) { return x.landing_y_m; });
  d["drift_m"] = field([](const DropMetrics& x) { return x.drift_m; });
  std::vector<bool> landed;
  for (const DropMetrics* x : m)
    landed.push_back(x->landed);
  py::array_t<bool> l(static_cast<py::ssize_t>(landed.size()));
  for (std::size_t i = 0; i < landed.size(); ++i)
    l.mutable_at(static_cast<py::ssize_t>(i)) = landed[i];
  d["landed"] = l;
  return d;
}

py::dict footprint_dict(const host::LandingFootprint& f) {
  py::dict d;
  d["count"] = f.count;
  d["mean_x_m"] = f.mean_x_m;
  d["mean_y_m"] = f.mean_y_m;
  d["cep50_m"] = f.cep50_m;
  d["cep95_m"] = f.cep95_m;
  d["covariance_m2"] =
      py::make_tuple(py::make_tuple(f.cov_xx, f.cov_xy), py::make_tuple(f.cov_xy, f.cov_yy));
  return d;
}

py::dict montecarlo(const py::object& case_arg, int runs, std::uint64_t seed, double sigma,
                    double sigma_theta_deg, double sigma_wind_direction_deg, int threads,
                    const py::object& duration) {
  host::Case storage;
  const host::Case& c = case_argument(case_arg, storage);
  host::MonteCarloOptions o;
  o.runs = runs;
  o.seed = seed;
  o.sigma = sigma;
  o.sigma_theta_deg = sigma_theta_deg;
  o.sigma_wind_direction_deg = sigma_wind_direction_deg;
  if (threads < 0 || threads > 256) throw CaseError("threads: 0 (every hardware thread) to 256");
  o.threads = threads;
  if (!duration.is_none()) {
    o.duration_s = duration.cast<double>();
    if (!(o.duration_s > 0)) throw CaseError("duration: must be > 0 (None: the case's)");
  }
  host::MonteCarloResult r;
  std::string error;
  bool ok = false;
  {
    py::gil_scoped_release release;
    ok = host::monte_carlo(c, o, r, error);
  }
  if (!ok) throw CaseError(c.path + ": " + error);
  const auto n = static_cast<py::ssize_t>(r.runs.size());
  const auto k = static_cast<py::ssize_t>(r.input_names.size());
  py::array_t<double> inputs({n, k});
  auto in = inputs.mutable_unchecked<2>();
  std::vector<const DropMetrics*> guided, unguided;
  py::array_t<bool> run_ok(n);
  py::list errors;
  for (py::ssize_t i = 0; i < n; ++i) {
    const host::MonteCarloRun& run = r.runs[static_cast<std::size_t>(i)];
    for (py::ssize_t j = 0; j < k; ++j)
      in(i, j) = j < static_cast<py::ssize_t>(run.inputs.size())
                     ? run.inputs[static_cast<std::size_t>(j)]
                     : 0.0;
    guided.push_back(&run.metrics);
    unguided.push_back(&run.unguided);
    run_ok.mutable_at(i) = run.ok;
    errors.append(run.error);
  }
  py::dict d;
  d["input_names"] = r.input_names;
  d["inputs"] = inputs;
  d["metrics"] = metrics_arrays(guided);
  d["ok"] = run_ok;
  d["errors"] = errors;
  d["guided"] = r.guided;
  if (r.guided) {
    d["unguided"] = metrics_arrays(unguided);
    d["target"] = py::make_tuple(r.target_x_m, r.target_y_m);
    d["unguided_footprint"] = footprint_dict(host::landing_footprint(r, true));
  }
  d["release"] = py::make_tuple(r.release_x_m, r.release_y_m);
  d["duration_s"] = r.duration_s;
  d["footprint"] = footprint_dict(host::landing_footprint(r));
  return d;
}

py::dict sensitivity(const py::object& case_arg, double fraction) {
  host::Case storage;
  const host::Case& c = case_argument(case_arg, storage);
  if (!(fraction > 0 && fraction < 0.5)) throw CaseError("fraction: must be in (0, 0.5)");
  host::SensitivityResult r;
  std::string error;
  bool ok = false;
  {
    py::gil_scoped_release release;
    ok = host::sensitivity(c, fraction, r, error);
  }
  if (!ok) throw CaseError(c.path + ": " + error);
  std::vector<std::string> names;
  std::vector<double> base, minus, plus;
  std::vector<const DropMetrics*> low, high;
  py::array_t<bool> varied(static_cast<py::ssize_t>(r.rows.size()));
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const host::SensitivityRow& row = r.rows[i];
    names.push_back(row.input);
    base.push_back(row.base);
    minus.push_back(row.minus);
    plus.push_back(row.plus);
    low.push_back(&row.low);
    high.push_back(&row.high);
    varied.mutable_at(static_cast<py::ssize_t>(i)) = row.varied;
  }
  py::dict d;
  d["fraction"] = r.fraction;
  d["input_names"] = names;
  d["base_values"] = column(base);
  d["minus_values"] = column(minus);
  d["plus_values"] = column(plus);
  d["varied"] = varied;
  d["base"] = metrics_arrays({&r.base});
  d["low"] = metrics_arrays(low);
  d["high"] = metrics_arrays(high);
  return d;
}

py::list modes(const py::object& case_arg) {
  host::Case storage;
  const host::Case& c = case_argument(case_arg, storage);
  std::vector<host::TrimModes> trims;
  std::string error;
  bool ok = false;
  {
    py::gil_scoped_release release;
    ok = host::find_trims(c, trims, error);
  }
  if (!ok) throw CaseError(c.path + ": " + error);
  static const char* const kStateNames[kStateSize] = {"u",     "v",   "w",   "p",  "q",  "r",
                                                      "theta", "phi", "psi", "x1", "y1", "z1"};
  py::list out;
  for (const host::TrimModes& t : trims) {
    py::dict d;
    std::vector<double> y;
    for (int i = 0; i < kStateSize; ++i)
      y.push_back(t.trim.state(i));
    d["state"] = column(y);
    d["theta_deg"] = rad_to_deg(t.trim.state(state::theta));
    d["descent_rate_m_s"] = t.trim.descent_rate_m_s;
    d["horizontal_speed_m_s"] = t.trim.horizontal_speed_m_s;
    d["glide_angle_deg"] = rad_to_deg(t.trim.glide_angle_rad);
    d["alpha_c_deg"] = rad_to_deg(t.trim.alpha_c_rad);
    std::vector<std::complex<double>> eig;
    std::vector<double> period, damping, amplitude_time;
    py::list dominant;
    for (int i = 0; i < t.modes.count; ++i) {
      const Mode<double>& md = t.modes.modes[i];
      eig.emplace_back(md.real_per_s, md.imag_rad_s);
      period.push_back(md.period_s());
      damping.push_back(md.damping_ratio());
      amplitude_time.push_back(md.amplitude_time_s());
      dominant.append(kStateNames[md.dominant_state]);
    }
    d["eigenvalues"] =
        py::array_t<std::complex<double>>(static_cast<py::ssize_t>(eig.size()), eig.data());
    d["period_s"] = column(period);
    d["damping_ratio"] = column(damping);
    d["amplitude_time_s"] = column(amplitude_time);
    d["dominant_state"] = dominant;
    d["neutral"] = t.modes.neutral;
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_analyses(py::module_& m) {
  m.def("montecarlo", &montecarlo, py::arg("case"), py::arg("runs") = 1000, py::arg("seed") = 1,
        py::arg("sigma") = 0.05, py::arg("sigma_theta_deg") = 5.0,
        py::arg("sigma_wind_direction_deg") = 10.0, py::arg("threads") = 0,
        py::arg("duration") = py::none());
  m.def("sensitivity", &sensitivity, py::arg("case"), py::arg("fraction") = 0.05);
  m.def("modes", &modes, py::arg("case"));
}

}  // namespace chutedyn::python
