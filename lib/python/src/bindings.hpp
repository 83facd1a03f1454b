// The pieces of the _chutedyn extension (lib/docs/python.md). Host code:
// the module may allocate and throw; the core it calls does neither.
#ifndef CHUTEDYN_PYTHON_BINDINGS_HPP
#define CHUTEDYN_PYTHON_BINDINGS_HPP

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "case_file.hpp"

namespace chutedyn::python {

namespace py = pybind11;

// Raised as chutedyn.CaseError (a ValueError): a case, a case key or an
// option refused, the message naming it.
struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Raised as chutedyn.StepError (a RuntimeError): a step failed, the message
// giving its time and status; the simulator is as before the step.
struct StepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// chutedyn.Case: a case file's JSON, read and changed by its keys, and the
// case as the tools read it (kept in step: every change is read again).
class CaseObject {
 public:
  explicit CaseObject(const std::string& path);

  const host::Case& parsed() const { return parsed_; }
  const nlohmann::json& root() const { return root_; }
  const std::string& path() const { return path_; }

  // The value at a dotted key ("canopy.mass", "wind.sources.0.velocity"):
  // KeyError (std::out_of_range) naming the key if there is none.
  const nlohmann::json& get(const std::string& key) const;
  // Sets the value at a dotted key (a new key in an existing object too)
  // and reads the case again; CaseError with the reader's message (which
  // names the key) if the case is refused, and then nothing has changed.
  void set(const std::string& key, const nlohmann::json& value);
  bool contains(const std::string& key) const;

 private:
  void reparse(const nlohmann::json& root);

  std::string path_;
  nlohmann::json root_;
  host::Case parsed_;
};

// A case given to a function: a chutedyn.Case, or a path (str or
// os.PathLike) that is read here. `storage` holds the one read.
const host::Case& case_argument(const py::handle& arg, host::Case& storage);

// JSON and Python values, both ways (numbers, strings, booleans, None,
// lists and dicts).
py::object to_python(const nlohmann::json& j);
nlohmann::json to_json(const py::handle& value, const std::string& key);

void bind_case(py::module_& m);
void bind_run(py::module_& m);
void bind_simulator(py::module_& m);
void bind_analyses(py::module_& m);

}  // namespace chutedyn::python

#endif  // CHUTEDYN_PYTHON_BINDINGS_HPP
