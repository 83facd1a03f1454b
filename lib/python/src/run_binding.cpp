// chutedyn.run: a case flown as `chutedyn run` flies it, its CSV's columns
// as one numpy array.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <vector>

#include "bindings.hpp"
#include "run_case.hpp"

namespace chutedyn::python {
namespace {

bool float_scalar(const std::string& scalar) {
  if (scalar == "double") return false;
  if (scalar == "float") return true;
  throw CaseError("scalar: 'float' or 'double', not '" + scalar + "'");
}

host::RunOptions run_options(const std::string& scalar, const py::object& step,
                             const py::object& adaptive) {
  host::RunOptions o;
  o.use_float = float_scalar(scalar);
  if (!step.is_none()) {
    o.step_s = step.cast<double>();
    // 0 would mean "the case's step" to the runner: from Python it is a
    // step refused, as --step 0 is.
    if (!(o.step_s > 0)) throw CaseError("step: must be > 0 (None: the case's integration.step)");
  }
  if (!adaptive.is_none()) {
    o.adaptive_tolerance = adaptive.cast<double>();
    if (!(o.adaptive_tolerance > 0)) throw CaseError("adaptive: the tolerance must be > 0");
  }
  return o;
}

// Flies the case with the GIL released; CaseError or StepError on failure.
void fly(const host::Case& c, const host::RunOptions& o, host::RunOutput& out) {
  std::string error;
  host::RunStatus status;
  {
    py::gil_scoped_release release;
    status = host::run_case(c, o, out, error);
  }
  if (status == host::RunStatus::bad_input) throw CaseError(c.path + ": " + error);
  if (status == host::RunStatus::failed) throw StepError(c.path + ": " + error);
}

py::tuple run(const py::object& case_arg, const std::string& scalar, const py::object& step,
              const py::object& adaptive) {
  const host::RunOptions o = run_options(scalar, step, adaptive);
  host::Case storage;
  const host::Case& c = case_argument(case_arg, storage);
  host::RunOutput out;
  fly(c, o, out);
  std::vector<std::string> columns;
  {
    std::string name;
    for (const char* p = host::kCsvHeader;; ++p) {
      if (*p == ',' || *p == '\0') {
        columns.push_back(name);
        name.clear();
        if (*p == '\0') break;
      } else {
        name += *p;
      }
    }
  }
  for (const std::string& name : out.control_names)
    columns.push_back("a_" + name);
  const auto rows = static_cast<py::ssize_t>(out.rows.size());
  const auto cols = static_cast<py::ssize_t>(columns.size());
  py::array_t<double> data({rows, cols});
  auto d = data.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < rows; ++k) {
    const host::CsvRow& r = out.rows[static_cast<std::size_t>(k)];
    py::ssize_t j = 0;
    for (const double x : r)
      d(k, j++) = x;
    for (const double a : out.control_positions[static_cast<std::size_t>(k)])
      d(k, j++) = a;
  }
  return py::make_tuple(columns, data, out.steps, out.rejected, out.table_range_left,
                        out.wind_flags);
}

// The benchmark's baseline (bench/python_overhead.py): the C++ runner's
// time for the same work as chutedyn.run(path), read and flown, in s, each
// of `repeats` times.
std::vector<double> native_run_seconds(const std::string& path, const std::string& scalar,
                                       int repeats) {
  const host::RunOptions o = run_options(scalar, py::none(), py::none());
  std::vector<double> seconds;
  std::string error;
  {
    py::gil_scoped_release release;
    for (int i = 0; i < repeats && error.empty(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      host::Case c;
      host::RunOutput out;
      if (!host::load_case(path, c, error)) break;
      if (host::run_case(c, o, out, error) != host::RunStatus::ok) break;
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  if (!error.empty()) throw CaseError(error);
  return seconds;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("case"), py::arg("scalar") = "double", py::arg("step") = py::none(),
        py::arg("adaptive") = py::none());
  m.def("_native_run_seconds", &native_run_seconds, py::arg("path"), py::arg("scalar") = "double",
        py::arg("repeats") = 1);
}

}  // namespace chutedyn::python
