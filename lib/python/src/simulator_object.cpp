// chutedyn.Simulator: a case's simulator stepped from Python, its
// snapshots as bytes.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "bindings.hpp"
#include "run_case.hpp"

namespace chutedyn::python {
namespace {

// What Python sees of a simulator, whichever scalar and attitude form.
class AnySimulator {
 public:
  virtual ~AnySimulator() = default;
  // Up to n steps; the status of the first that fails (the ones before it
  // stand), and how many were taken.
  virtual Status step(std::uint64_t n, std::uint64_t& taken, std::uint32_t& flags) = 0;
  virtual Status reset() = 0;
  virtual double time_s() const = 0;
  virtual std::uint64_t step_count() const = 0;
  virtual std::array<double, kStateSize> state() const = 0;
  virtual host::CsvRow row() const = 0;
  virtual Status command(int channel, double value) = 0;
  virtual double command_in_effect(int channel) const = 0;
  virtual double position(int channel) const = 0;
  virtual std::vector<unsigned char> snapshot() const = 0;
  virtual Status restore(const std::vector<unsigned char>& bytes) = 0;
};

template <typename Scalar, AttitudeForm Form>
class CaseSimulator final : public AnySimulator {
 public:
  // The simulator views the grid in aero_: this object does not move (it
  // lives behind a unique_ptr).
  Status init(const host::Case& c, double step_s) {
    Status s = aero_.make(c);
    if (s == Status::ok) s = host::make_wind<Scalar>(c, wind_);
    if (s == Status::ok)
      s = aero_.with([&](const auto& data) {
        return sim_.init(host::make_parameters<Scalar>(c), data,
                         host::make_initial_state<Scalar>(c), host::narrow<Scalar>(step_s),
                         host::make_controls<Scalar>(c), wind_);
      });
    return s;
  }
  Status step(std::uint64_t n, std::uint64_t& taken, std::uint32_t& flags) override {
    taken = 0;
    flags = 0;
    for (; taken < n; ++taken) {
      const StepResult<Scalar> r = sim_.step();
      flags |= r.flags;
      if (!r.ok()) return r.status;
    }
    return Status::ok;
  }
  Status reset() override { return sim_.reset(); }
  double time_s() const override { return static_cast<double>(sim_.time_s()); }
  std::uint64_t step_count() const override { return sim_.step_count(); }
  std::array<double, kStateSize> state() const override {
    std::array<double, kStateSize> y{};
    for (int i = 0; i < kStateSize; ++i)
      y[static_cast<std::size_t>(i)] = static_cast<double>(sim_.state()(i));
    return y;
  }
  host::CsvRow row() const override {
    return host::csv_row(time_s(), sim_.state(), sim_.outputs());
  }
  Status command(int channel, double value) override {
    return sim_.command(channel, host::narrow<Scalar>(value));
  }
  double command_in_effect(int channel) const override {
    return static_cast<double>(sim_.control_command(channel));
  }
  double position(int channel) const override {
    return static_cast<double>(sim_.control_position(channel));
  }
  std::vector<unsigned char> snapshot() const override {
    std::vector<unsigned char> bytes(sim_.snapshot_size());
    std::size_t written = 0;
    if (sim_.snapshot(bytes.data(), bytes.size(), &written) != Status::ok) bytes.clear();
    bytes.resize(written);
    return bytes;
  }
  Status restore(const std::vector<unsigned char>& bytes) override {
    return sim_.restore(bytes.data(), bytes.size());
  }

 private:
  host::CaseAero<Scalar> aero_;
  WindMix<Scalar> wind_;
  Simulator<Scalar, WindMix<Scalar>, Form, Abm4,
            Steerable<SelectableModel, host::kMaxCaseControlChannels>>
      sim_;
};

class SimulatorObject {
 public:
  SimulatorObject(const py::object& case_arg, const std::string& scalar, const py::object& step) {
    host::Case storage;
    const host::Case& c = case_argument(case_arg, storage);
    path_ = c.path;
    if (scalar != "float" && scalar != "double")
      throw CaseError("scalar: 'float' or 'double', not '" + scalar + "'");
    scalar_ = scalar;
    const double h = step.is_none() ? c.step : step.cast<double>();
    if (!(h > 0) || !std::isfinite(h))
      throw CaseError("step: must be > 0 (None: the case's integration.step)");
    const bool quaternion = c.attitude == "quaternion";
    Status s = Status::ok;
    if (scalar == "float") {
      s = quaternion ? make<float, AttitudeForm::quaternion>(c, h)
                     : make<float, AttitudeForm::euler>(c, h);
    } else {
      s = quaternion ? make<double, AttitudeForm::quaternion>(c, h)
                     : make<double, AttitudeForm::euler>(c, h);
    }
    if (s != Status::ok)
      throw CaseError(path_ + ": the simulator refused the case's inputs: " + status_name(s));
    for (const host::ControlChannelSpec& ch : c.controls.channels)
      channels_.push_back(ch.name);
  }

  void step(std::uint64_t n) {
    // A call the GIL cannot interrupt is bounded as a run is (README,
    // "Input limits"): 10^8 steps, about a minute.
    if (static_cast<double>(n) > host::kMaxStepsPerRun)
      throw CaseError("step: " + std::to_string(n) + " steps in one call, more than the limit of " +
                      "1e+08 (call step() again)");
    std::uint64_t taken = 0;
    Status s = Status::ok;
    {
      py::gil_scoped_release release;
      s = sim_->step(n, taken, last_flags_);
    }
    if (s != Status::ok) {
      char at[96];
      std::snprintf(at, sizeof at,
                    "the step from t = %.6g s failed (%llu of %llu taken): ", sim_->time_s(),
                    static_cast<unsigned long long>(taken), static_cast<unsigned long long>(n));
      throw StepError(path_ + ": " + at + status_name(s));
    }
  }
  int channel_index(const py::object& channel) const {
    if (py::isinstance<py::str>(channel)) {
      const std::string name = channel.cast<std::string>();
      for (std::size_t i = 0; i < channels_.size(); ++i)
        if (channels_[i] == name) return static_cast<int>(i);
      throw py::key_error("'" + name + "': not a control channel of " + path_);
    }
    const int i = channel.cast<int>();
    if (i < 0 || i >= static_cast<int>(channels_.size()))
      throw py::index_error("channel " + std::to_string(i) + ": " + path_ + " has " +
                            std::to_string(channels_.size()) + " control channels");
    return i;
  }
  void command(const py::object& channel, double value) {
    const Status s = sim_->command(channel_index(channel), value);
    if (s != Status::ok) throw CaseError("command: " + std::string(status_name(s)));
  }
  py::dict row() const {
    const host::CsvRow r = sim_->row();
    py::dict d;
    std::size_t i = 0;
    std::string name;
    for (const char* p = host::kCsvHeader;; ++p) {
      if (*p == ',' || *p == '\0') {
        d[py::str(name)] = r[i++];
        name.clear();
        if (*p == '\0') break;
      } else {
        name += *p;
      }
    }
    for (std::size_t k = 0; k < channels_.size(); ++k)
      d[py::str("a_" + channels_[k])] = sim_->position(static_cast<int>(k));
    return d;
  }
  py::bytes snapshot() const {
    const std::vector<unsigned char> b = sim_->snapshot();
    return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
  }
  void restore(const py::bytes& data) {
    const std::string s = data;
    const std::vector<unsigned char> b(s.begin(), s.end());
    const Status st = sim_->restore(b);
    if (st != Status::ok)
      throw CaseError("restore: the snapshot is refused: " + std::string(status_name(st)));
  }
  void reset() {
    const Status s = sim_->reset();
    if (s != Status::ok) throw StepError("reset: " + std::string(status_name(s)));
  }

  AnySimulator& sim() const { return *sim_; }
  const std::vector<std::string>& channels() const { return channels_; }
  const std::string& scalar() const { return scalar_; }
  std::uint32_t last_flags() const { return last_flags_; }

 private:
  template <typename Scalar, AttitudeForm Form>
  Status make(const host::Case& c, double h) {
    auto s = std::make_unique<CaseSimulator<Scalar, Form>>();
    const Status st = s->init(c, h);
    sim_ = std::move(s);
    return st;
  }

  std::unique_ptr<AnySimulator> sim_;
  std::vector<std::string> channels_;
  std::string path_, scalar_;
  std::uint32_t last_flags_ = 0;
};

}  // namespace

void bind_simulator(py::module_& m) {
  py::class_<SimulatorObject>(m, "Simulator")
      .def(py::init<const py::object&, const std::string&, const py::object&>(), py::arg("case"),
           py::arg("scalar") = "double", py::arg("step") = py::none())
      .def("step", &SimulatorObject::step, py::arg("n") = 1)
      .def("reset", &SimulatorObject::reset)
      .def_property_readonly("t", [](const SimulatorObject& s) { return s.sim().time_s(); })
      .def_property_readonly("steps", [](const SimulatorObject& s) { return s.sim().step_count(); })
      .def_property_readonly("state",
                             [](const SimulatorObject& s) {
                               const auto y = s.sim().state();
                               return py::array_t<double>(static_cast<py::ssize_t>(y.size()),
                                                          y.data());
                             })
      .def_property_readonly("channels", &SimulatorObject::channels)
      .def_property_readonly("scalar", &SimulatorObject::scalar)
      .def_property_readonly("last_flags", &SimulatorObject::last_flags)
      .def("row", &SimulatorObject::row)
      .def("command", &SimulatorObject::command, py::arg("channel"), py::arg("value"))
      .def("command_in_effect",
           [](const SimulatorObject& s, const py::object& ch) {
             return s.sim().command_in_effect(s.channel_index(ch));
           })
      .def("position", [](const SimulatorObject& s,
                          const py::object& ch) { return s.sim().position(s.channel_index(ch)); })
      .def("snapshot", &SimulatorObject::snapshot)
      .def("restore", &SimulatorObject::restore, py::arg("snapshot"));
}

}  // namespace chutedyn::python
