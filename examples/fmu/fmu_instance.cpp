#include "fmu_instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <new>

#include "limits.hpp"

namespace chutedyn::fmu {
namespace {

constexpr std::uint64_t kStateMagic = 0x4344464d55535431ull;  // "CDFMUST1"
constexpr char kSerializedTag[8] = {'C', 'D', 'F', 'M', 'U', 'S', 'T', '1'};
constexpr std::size_t kGuidBytes = 38;  // "{8-4-4-4-12}"

#define CHUTEDYN_FMU_TO_C_REAL(path, c_name) out.c_name = static_cast<chutedyn_real>(p.path);
#define CHUTEDYN_FMU_TO_C_FLAG(path, c_name) out.c_name = p.path ? 1 : 0;
#define CHUTEDYN_FMU_TO_C_ENUM(path, c_name) out.c_name = static_cast<std::int32_t>(p.path);
#define CHUTEDYN_FMU_TO_C(path, c_type, c_name, key, check, status, presence) \
  CHUTEDYN_FMU_TO_C_##c_type(path, c_name)
chutedyn_params c_params(const Parameters<double>& p) {
  chutedyn_params out{};
  CHUTEDYN_PARAMETER_LIST(CHUTEDYN_FMU_TO_C)
  return out;
}
#undef CHUTEDYN_FMU_TO_C
#undef CHUTEDYN_FMU_TO_C_REAL
#undef CHUTEDYN_FMU_TO_C_FLAG
#undef CHUTEDYN_FMU_TO_C_ENUM

const char* c_status(chutedyn_status s) {
  return chutedyn_status_name(s);
}

// Ends a simulator whose end cannot fail in a way that matters here (its
// storage is reused or freed next).
void end(chutedyn_sim& sim) {
  const chutedyn_status s = chutedyn_fini(&sim);
  static_cast<void>(s);
}

}  // namespace

void escape_for_logger(const char* message, char* out, std::size_t capacity) {
  std::size_t k = 0;
  for (const char* c = message; *c != '\0' && k + 3 < capacity; ++c) {
    if (*c == '%' || *c == '#') out[k++] = *c;
    out[k++] = *c;
  }
  out[k] = '\0';
}

Instance::Instance(const char* name, const fmi2CallbackFunctions& functions, std::string resources,
                   bool logging_on)
    : name_(name),
      functions_(functions),
      resources_(std::move(resources)),
      log_events_(logging_on),
      parameter_set_(parameter_variables().size(), false),
      parameter_value_(parameter_variables().size(), 0.0) {}

void Instance::log(fmi2Status status, const char* category, const char* message) {
  if (functions_.logger == nullptr) return;
  char escaped[1024];
  escape_for_logger(message, escaped, sizeof escaped);
  functions_.logger(functions_.componentEnvironment, name_.c_str(), status, category, escaped);
}

fmi2Status Instance::refuse(fmi2Status status, const char* function, const char* format, ...) {
  char why[768];
  va_list args;
  va_start(args, format);
  std::vsnprintf(why, sizeof why, format, args);
  va_end(args);
  char message[900];
  std::snprintf(message, sizeof message, "%s: %s", function, why);
  log(status, status == fmi2Warning ? "logStatusWarning" : "logStatusError", message);
  return status;
}

fmi2Status Instance::set_debug_logging(bool on, std::size_t count, const fmi2String categories[]) {
  if (count > 0 && categories == nullptr)
    return refuse(fmi2Error, "fmi2SetDebugLogging", "categories is NULL");
  bool events = on && count == 0;
  for (std::size_t i = 0; i < count; ++i) {
    const char* c = categories[i];
    if (c == nullptr ||
        (std::strcmp(c, "logStatusError") != 0 && std::strcmp(c, "logStatusWarning") != 0 &&
         std::strcmp(c, "logEvents") != 0))
      return refuse(fmi2Error, "fmi2SetDebugLogging",
                    "unknown log category %s (logStatusError, logStatusWarning, logEvents)",
                    c == nullptr ? "NULL" : c);
    if (std::strcmp(c, "logEvents") == 0) events = on;
  }
  log_events_ = events;
  return fmi2OK;
}

fmi2Status Instance::setup_experiment(bool /*tolerance_defined*/, double start_s, bool stop_defined,
                                      double stop_s) {
  const char* f = "fmi2SetupExperiment";
  if (!in(Mode::instantiated))
    return refuse(fmi2Error, f, "only before fmi2EnterInitializationMode");
  if (!std::isfinite(start_s)) return refuse(fmi2Error, f, "startTime is not finite");
  if (stop_defined && !(std::isfinite(stop_s) && stop_s >= start_s))
    return refuse(fmi2Error, f, "stopTime %g is not a finite time at or after startTime %g", stop_s,
                  start_s);
  start_s_ = start_s;
  experiment_set_ = true;
  dirty_ = true;
  return fmi2OK;
}

fmi2Status Instance::build(const char* f) {
  const std::string path = case_file_.empty() ? resources_ + "/default-case.json" : case_file_;
  host::Case c;
  std::string error;
  if (!host::load_case(path, c, error)) return refuse(fmi2Error, f, "case_file: %s", error.c_str());
  if (step_set_) c.step = step_s_;
  const auto& ps = parameter_variables();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (parameter_set_[i]) ps[i].field(c.params) = parameter_value_[i];
  if (c.attitude != "euler")
    return refuse(fmi2Error, f,
                  "%s: model.attitude %s: the FMU flies the Euler form (model.attitude euler)",
                  path.c_str(), c.attitude.c_str());
  if (c.controls.channels.size() > static_cast<std::size_t>(kChannels))
    return refuse(fmi2Error, f, "%s: %zu control channels, the FMU has room for %d", path.c_str(),
                  c.controls.channels.size(), kChannels);
  for (const host::WindSourceSpec& w : c.wind.sources)
    if (w.type == host::WindType::dryden)
      return refuse(fmi2Error, f,
                    "%s: wind: the FMU does not fly Dryden turbulence (a random process the "
                    "FMU's state would not hold); give turbulence through wind_x1..wind_z1",
                    path.c_str());
  WindMix<double> wind;
  if (host::make_wind<double>(c, wind) != Status::ok || wind.validate() != Status::ok)
    return refuse(fmi2Error, f, "%s: the case's wind was refused", path.c_str());

  // The C API's structs.
  const chutedyn_params params = c_params(c.params);
  chutedyn_table table{};
  const chutedyn_table* table_arg = nullptr;
  chutedyn_aero_grid grid{};
  const chutedyn_aero_grid* grid_arg = nullptr;
  host::HostGrid<chutedyn_real> host_grid;
  if (!c.grid.empty()) {
    if (host::make_grid_from_rows(c.grid, host_grid) != Status::ok)
      return refuse(fmi2Error, f, "%s: canopy.aero_grid was refused", path.c_str());
    grid.alpha_rad = host_grid.alpha.data();
    grid.alpha_count = host_grid.alpha.size();
    grid.azimuth_rad = host_grid.azimuth.data();
    grid.azimuth_count = host_grid.azimuth.size();
    static_assert(sizeof(chutedyn_grid_point) == sizeof(AeroGridPoint<chutedyn_real>));
    grid.points = reinterpret_cast<const chutedyn_grid_point*>(host_grid.points.data());
    grid_arg = &grid;
  } else {
    if (c.table.size() > CHUTEDYN_TABLE_MAX_POINTS)
      return refuse(fmi2Error, f, "%s: canopy.aero_table has %zu points, the FMU takes %u",
                    path.c_str(), c.table.size(), CHUTEDYN_TABLE_MAX_POINTS);
    for (std::size_t i = 0; i < c.table.size(); ++i) {
      table_[0][i] = host::row_angle_rad<chutedyn_real>(c.table[i].alpha_deg);
      table_[1][i] = host::narrow<chutedyn_real>(c.table[i].cl);
      table_[2][i] = host::narrow<chutedyn_real>(c.table[i].cd);
      table_[3][i] = host::narrow<chutedyn_real>(c.table[i].cm_apex);
    }
    table = {c.table.size(), table_[0], table_[1], table_[2], table_[3]};
    table_arg = &table;
  }
  chutedyn_real initial[CHUTEDYN_STATE_SIZE];
  for (int i = 0; i < CHUTEDYN_STATE_SIZE; ++i)
    initial[i] = host::narrow<chutedyn_real>(c.initial[static_cast<std::size_t>(i)]);
  std::uint32_t flags = 0;
  const Vector3<double> position0(c.initial[state::x1], c.initial[state::y1], c.initial[state::z1]);
  const Vector3<double> wind0 = wind(start_s_, position0, flags);
  chutedyn_config config{};
  config.step_s = host::narrow<chutedyn_real>(c.step);
  config.start_time_s = host::narrow<chutedyn_real>(start_s_);
  config.wind_mode = CHUTEDYN_WIND_RAMP;
  for (int i = 0; i < 3; ++i)
    config.initial_wind_earth_m_s[i] = host::narrow<chutedyn_real>(wind0(i) + wind_[i]);
  chutedyn_controls controls{};
  controls.count = static_cast<std::uint32_t>(c.controls.channels.size());
  for (std::size_t i = 0; i < c.controls.channels.size(); ++i) {
    const host::ControlChannelSpec& s = c.controls.channels[i];
    chutedyn_control_channel& k = controls.channel[i];
    k.time_constant_s = host::narrow<chutedyn_real>(s.time_constant);
    k.cx = host::narrow<chutedyn_real>(s.cx);
    k.cy = host::narrow<chutedyn_real>(s.cy);
    k.cz = host::narrow<chutedyn_real>(s.cz);
    k.cl_apex = host::narrow<chutedyn_real>(s.cl_apex);
    k.cm_apex = host::narrow<chutedyn_real>(s.cm_apex);
    k.cn_apex = host::narrow<chutedyn_real>(s.cn_apex);
    k.initial_command = host::narrow<chutedyn_real>(std::fmin(1.0, std::fmax(-1.0, command_[i])));
    if (i < c.controls.initial.size())
      k.initial_position = host::narrow<chutedyn_real>(c.controls.initial[i]);
  }
  for (std::size_t i = c.controls.channels.size(); i < static_cast<std::size_t>(kChannels); ++i)
    if (command_[i] != 0)
      return refuse(fmi2Error, f, "command_%zu is %g, but the case %s has %zu control channels", i,
                    command_[i], path.c_str(), c.controls.channels.size());

  // The new simulator is made in the storage not in use (a live simulator
  // checks its own address, so it is made where it will stay), and
  // replaces the last build only once it is made: a refusal keeps that.
  const int spare = live_ == 0 ? 1 : 0;
  const chutedyn_status s = chutedyn_init_controlled(&sims_[spare], &params, table_arg, grid_arg,
                                                     initial, &config, &controls);
  if (s != CHUTEDYN_STATUS_OK)
    return refuse(fmi2Error, f, "%s: the simulator refused the case: %s", path.c_str(),
                  c_status(s));
  if (live_ >= 0) end(sims_[live_]);
  live_ = spare;
  grid_ = std::move(host_grid);
  case_ = std::move(c);
  case_wind_ = wind;
  h_ = case_.step;
  channels_ = static_cast<int>(case_.controls.channels.size());
  last_successful_time_ = start_s_;
  built_ = true;
  dirty_ = false;
  if (log_events_) {
    char message[900];
    std::snprintf(message, sizeof message, "%s: the case %s, step %g s, %d control channels", f,
                  path.c_str(), h_, channels_);
    log(fmi2OK, "logEvents", message);
    if (case_.controls.schedule.size() > 1 || case_.guidance.enabled)
      log(fmi2OK, "logEvents",
          "the case's controls.schedule and guidance are not flown: the commands are the "
          "inputs command_0..command_3");
  }
  update_outputs();
  return fmi2OK;
}

fmi2Status Instance::enter_initialization() {
  const char* f = "fmi2EnterInitializationMode";
  if (!in(Mode::instantiated))
    return refuse(fmi2Error, f, "only once, after fmi2Instantiate (or fmi2Reset)");
  if (!experiment_set_) return refuse(fmi2Error, f, "call fmi2SetupExperiment first");
  const fmi2Status s = build(f);
  if (s != fmi2OK) return s;
  mode_ = Mode::initialization;
  return fmi2OK;
}

fmi2Status Instance::exit_initialization() {
  const char* f = "fmi2ExitInitializationMode";
  if (!in(Mode::initialization)) return refuse(fmi2Error, f, "not in initialization mode");
  if (dirty_) {
    const fmi2Status s = build(f);
    if (s != fmi2OK) return s;
  }
  mode_ = Mode::step_complete;
  return fmi2OK;
}

fmi2Status Instance::terminate() {
  if (!in(Mode::step_complete))
    return refuse(fmi2Error, "fmi2Terminate", "only after fmi2ExitInitializationMode");
  mode_ = Mode::terminated;
  return fmi2OK;
}

fmi2Status Instance::reset() {
  // Back to just after fmi2Instantiate: every variable at its start value.
  if (live_ >= 0) end(sims_[live_]);
  live_ = -1;
  built_ = false;
  dirty_ = true;
  mode_ = Mode::instantiated;
  experiment_set_ = false;
  start_s_ = 0;
  case_file_.clear();
  step_set_ = false;
  std::fill(parameter_set_.begin(), parameter_set_.end(), false);
  std::fill(std::begin(wind_), std::end(wind_), 0.0);
  std::fill(std::begin(command_), std::end(command_), 0.0);
  return fmi2OK;
}

void Instance::update_outputs() {
  chutedyn_telemetry t;
  if (chutedyn_get_telemetry(&sim(), &t) != CHUTEDYN_STATUS_OK) return;
  const auto d = [](chutedyn_real x) { return static_cast<double>(x); };
  const int order[12] = {CHUTEDYN_X1, CHUTEDYN_Y1,    CHUTEDYN_Z1,  CHUTEDYN_U,
                         CHUTEDYN_V,  CHUTEDYN_W,     CHUTEDYN_P,   CHUTEDYN_Q,
                         CHUTEDYN_R,  CHUTEDYN_THETA, CHUTEDYN_PHI, CHUTEDYN_PSI};
  // The time in double from the step count and the case's step in double
  // (as the CLI's t column): a float build's step is not the case's.
  outputs_[0] = start_s_ + static_cast<double>(t.step_count) * h_;
  for (int i = 0; i < 12; ++i)
    outputs_[1 + i] = d(t.state[order[i]]);
  outputs_[13] = d(t.attitude_rad);
  outputs_[14] = d(t.alpha_c_rad);
  outputs_[15] = d(t.airspeed_c_m_s);
  // The position from this time on: a channel without lag is at its
  // command (a new one given at this time included), as the CLI's rows.
  // (The simulator's own position is the one of the step that ended now.)
  chutedyn_real positions[CHUTEDYN_MAX_CONTROL_CHANNELS];
  if (chutedyn_get_controls(&sim(), positions, nullptr, nullptr) == CHUTEDYN_STATUS_OK)
    for (int i = 0; i < kChannels; ++i) {
      const bool no_lag =
          i < channels_ && case_.controls.channels[static_cast<std::size_t>(i)].time_constant == 0;
      positions_[i] = no_lag ? static_cast<double>(host::narrow<chutedyn_real>(
                                   std::fmin(1.0, std::fmax(-1.0, command_[i]))))
                             : d(positions[i]);
    }
}

double Instance::output(const Variable& v) const {
  switch (v.role) {
    case Role::case_file:
      return 0;
    case Role::model_step:
      return built_ && !dirty_ ? h_ : step_s_;
    case Role::parameter: {
      const auto i = static_cast<std::size_t>(v.index);
      if (parameter_set_[i]) return parameter_value_[i];
      return parameter_variables()[i].field(const_cast<host::Case&>(case_).params);
    }
    case Role::wind:
      return wind_[v.index];
    case Role::command:
      return command_[v.index];
    case Role::output:
      return outputs_[v.index];
    case Role::position:
      return positions_[v.index];
  }
  return 0;
}

fmi2Status Instance::get_real(const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]) {
  const char* f = "fmi2GetReal";
  if (n == 0) return fmi2OK;
  if (vr == nullptr || value == nullptr) return refuse(fmi2Error, f, "vr or value is NULL");
  if (in(Mode::instantiated))
    return refuse(fmi2Error, f, "values are known from fmi2EnterInitializationMode on");
  if (dirty_ && in(Mode::initialization)) {
    const fmi2Status s = build(f);
    if (s != fmi2OK) return s;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Variable* v = find_variable(vr[i]);
    if (v == nullptr || v->role == Role::case_file)
      return refuse(fmi2Error, f, "%u is not the value reference of a Real", vr[i]);
  }
  for (std::size_t i = 0; i < n; ++i)
    value[i] = output(*find_variable(vr[i]));
  return fmi2OK;
}

fmi2Status Instance::set_real(const fmi2ValueReference vr[], std::size_t n,
                              const fmi2Real value[]) {
  const char* f = "fmi2SetReal";
  if (n == 0) return fmi2OK;
  if (vr == nullptr || value == nullptr) return refuse(fmi2Error, f, "vr or value is NULL");
  if (in(Mode::terminated)) return refuse(fmi2Error, f, "the instance is terminated");
  // Every value is checked before any is set.
  bool clamped = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Variable* v = find_variable(vr[i]);
    if (v == nullptr || v->role == Role::case_file)
      return refuse(fmi2Error, f, "%u is not the value reference of a Real", vr[i]);
    const char* name = v->name.c_str();
    if (v->role == Role::output || v->role == Role::position)
      return refuse(fmi2Error, f, "%s is an output", name);
    if ((v->role == Role::parameter || v->role == Role::model_step) && in(Mode::step_complete))
      return refuse(fmi2Error, f,
                    "%s is a fixed parameter: set it before fmi2ExitInitializationMode", name);
    if (!std::isfinite(value[i])) return refuse(fmi2Error, f, "%s is not finite", name);
    if (v->role == Role::model_step && !(value[i] > 0))
      return refuse(fmi2Error, f, "integration.step must be > 0 s, not %g", value[i]);
    if (v->role == Role::command) {
      if (built_ && v->index >= channels_ && value[i] != 0)
        return refuse(fmi2Error, f, "%s: the case has %d control channels", name, channels_);
      if (std::fabs(value[i]) > 1) clamped = true;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Variable& v = *find_variable(vr[i]);
    switch (v.role) {
      case Role::model_step:
        step_set_ = true;
        step_s_ = value[i];
        dirty_ = true;
        break;
      case Role::parameter:
        parameter_set_[static_cast<std::size_t>(v.index)] = true;
        parameter_value_[static_cast<std::size_t>(v.index)] = value[i];
        dirty_ = true;
        break;
      case Role::wind:
        wind_[v.index] = value[i];
        if (in(Mode::initialization)) dirty_ = true;  // the initial wind
        break;
      case Role::command:
        command_[v.index] = value[i];
        if (in(Mode::step_complete) && v.index < channels_) {
          const chutedyn_status cs = chutedyn_command(&sim(), static_cast<std::uint32_t>(v.index),
                                                      static_cast<chutedyn_real>(value[i]));
          if (cs != CHUTEDYN_STATUS_OK)  // finite and a channel: checked above
            return refuse(fmi2Error, f, "%s: %s", v.name.c_str(), c_status(cs));
        } else if (in(Mode::initialization)) {
          dirty_ = true;  // the initial command
        }
        break;
      case Role::case_file:
      case Role::output:
      case Role::position:
        break;
    }
  }
  // A channel without lag is at its new command from this time on (the
  // right limit, as the CLI's row at a command time shows it).
  if (in(Mode::step_complete)) update_outputs();
  if (clamped)
    return refuse(fmi2Warning, f,
                  "a command outside [-1, 1] is clamped to it (MODEL.md section 8)");
  return fmi2OK;
}

fmi2Status Instance::get_string(const fmi2ValueReference vr[], std::size_t n, fmi2String value[]) {
  const char* f = "fmi2GetString";
  if (n == 0) return fmi2OK;
  if (vr == nullptr || value == nullptr) return refuse(fmi2Error, f, "vr or value is NULL");
  if (in(Mode::instantiated))
    return refuse(fmi2Error, f, "values are known from fmi2EnterInitializationMode on");
  for (std::size_t i = 0; i < n; ++i)
    if (vr[i] != kCaseFileVr)
      return refuse(fmi2Error, f, "%u is not the value reference of a String", vr[i]);
  for (std::size_t i = 0; i < n; ++i)
    value[i] = case_file_.c_str();
  return fmi2OK;
}

fmi2Status Instance::set_string(const fmi2ValueReference vr[], std::size_t n,
                                const fmi2String value[]) {
  const char* f = "fmi2SetString";
  if (n == 0) return fmi2OK;
  if (vr == nullptr || value == nullptr) return refuse(fmi2Error, f, "vr or value is NULL");
  for (std::size_t i = 0; i < n; ++i) {
    if (vr[i] != kCaseFileVr)
      return refuse(fmi2Error, f, "%u is not the value reference of a String", vr[i]);
    if (value[i] == nullptr) return refuse(fmi2Error, f, "case_file is NULL");
    if (!in(Mode::instantiated) && !in(Mode::initialization))
      return refuse(fmi2Error, f,
                    "case_file is a fixed parameter: set it before fmi2ExitInitializationMode");
    if (std::strlen(value[i]) > 4096)
      return refuse(fmi2Error, f, "case_file is longer than 4096 characters");
  }
  case_file_ = value[n - 1];
  dirty_ = true;
  return fmi2OK;
}

fmi2Status Instance::no_such_type(const char* function, const fmi2ValueReference vr[],
                                  std::size_t n, const void* value) {
  if (n == 0) return fmi2OK;
  if (vr == nullptr || value == nullptr) return refuse(fmi2Error, function, "vr or value is NULL");
  return refuse(fmi2Error, function, "%u: the FMU has no variable of this type", vr[0]);
}

fmi2Status Instance::do_step(double current_s, double step_s) {
  const char* f = "fmi2DoStep";
  if (!in(Mode::step_complete))
    return refuse(fmi2Error, f, "only after fmi2ExitInitializationMode and before fmi2Terminate");
  const double now = outputs_[0];
  if (!std::isfinite(current_s) || std::fabs(current_s - now) > 1e-6 * h_)
    return refuse(fmi2Error, f, "currentCommunicationPoint %.17g s is not the FMU's time %.17g s",
                  current_s, now);
  std::int64_t k = 0;
  if (!std::isfinite(step_s) || !(step_s > 0) || !host::whole_multiple(step_s, h_, k) || k < 1)
    return refuse(fmi2Error, f,
                  "communicationStepSize %.17g s is not a whole number of model steps of %g s",
                  step_s, h_);
  if (static_cast<double>(k) > host::kMaxStepsPerRun)
    return refuse(fmi2Error, f, "communicationStepSize %g s is more than %.0f model steps", step_s,
                  host::kMaxStepsPerRun);
  chutedyn_real state[CHUTEDYN_STATE_SIZE];
  for (std::int64_t j = 0; j < k; ++j) {
    if (const chutedyn_status gs = chutedyn_get_state(&sim(), state); gs != CHUTEDYN_STATUS_OK)
      return refuse(fmi2Error, f, "the simulator: %s", c_status(gs));
    const double t_end = now + static_cast<double>(j + 1) * h_;  // the step's end
    std::uint32_t flags = 0;
    const Vector3<double> at(static_cast<double>(state[CHUTEDYN_X1]),
                             static_cast<double>(state[CHUTEDYN_Y1]),
                             static_cast<double>(state[CHUTEDYN_Z1]));
    const Vector3<double> w = case_wind_(t_end, at, flags);
    const chutedyn_real sample[3] = {host::narrow<chutedyn_real>(w(0) + wind_[0]),
                                     host::narrow<chutedyn_real>(w(1) + wind_[1]),
                                     host::narrow<chutedyn_real>(w(2) + wind_[2])};
    const chutedyn_status s = chutedyn_step(&sim(), sample, nullptr);
    if (s != CHUTEDYN_STATUS_OK) {
      update_outputs();
      last_successful_time_ = outputs_[0];
      return refuse(fmi2Discard, f,
                    "the model step from t = %.17g s failed (%s): the FMU stays at that time "
                    "(fmi2LastSuccessfulTime), its state unchanged by the failed step",
                    outputs_[0], c_status(s));
    }
  }
  update_outputs();
  last_successful_time_ = outputs_[0];
  return fmi2OK;
}

fmi2Status Instance::last_successful_time(double& t_s) {
  if (!built_) return refuse(fmi2Error, "fmi2GetRealStatus", "no step yet");
  t_s = last_successful_time_;
  return fmi2OK;
}

SavedState* Instance::checked_state(fmi2FMUstate state, const char* function) {
  auto* s = static_cast<SavedState*>(state);
  if (s == nullptr || s->magic != kStateMagic) {
    refuse(fmi2Error, function, "not an FMU state of this FMU");
    return nullptr;
  }
  return s;
}

fmi2Status Instance::get_state(fmi2FMUstate* state) {
  const char* f = "fmi2GetFMUstate";
  if (state == nullptr) return refuse(fmi2Error, f, "FMUstate is NULL");
  if (!in(Mode::step_complete) && !in(Mode::terminated))
    return refuse(fmi2Error, f, "only after fmi2ExitInitializationMode");
  SavedState* s = static_cast<SavedState*>(*state);
  if (s != nullptr && checked_state(s, f) == nullptr) return fmi2Error;
  if (s == nullptr) {
    void* memory = functions_.allocateMemory(1, sizeof(SavedState));
    if (memory == nullptr) return refuse(fmi2Error, f, "allocateMemory returned NULL");
    s = new (memory) SavedState;
  }
  std::size_t written = 0;
  const chutedyn_status st = chutedyn_snapshot(&sim(), s->snapshot, sizeof s->snapshot, &written);
  if (st != CHUTEDYN_STATUS_OK) {
    if (*state == nullptr) functions_.freeMemory(s);
    return refuse(fmi2Error, f, "the snapshot failed: %s", c_status(st));
  }
  s->magic = kStateMagic;
  s->bytes = written;
  std::copy(std::begin(wind_), std::end(wind_), s->wind);
  std::copy(std::begin(command_), std::end(command_), s->command);
  s->last_successful_time = last_successful_time_;
  *state = s;
  return fmi2OK;
}

fmi2Status Instance::set_state(fmi2FMUstate state) {
  const char* f = "fmi2SetFMUstate";
  if (!in(Mode::step_complete))
    return refuse(fmi2Error, f, "only after fmi2ExitInitializationMode and before fmi2Terminate");
  const SavedState* s = checked_state(state, f);
  if (s == nullptr) return fmi2Error;
  const chutedyn_status st = chutedyn_restore(&sim(), s->snapshot, s->bytes);
  if (st != CHUTEDYN_STATUS_OK)
    return refuse(fmi2Error, f,
                  "the state was refused (%s): it is not of this case and these parameters",
                  c_status(st));
  std::copy(std::begin(s->wind), std::end(s->wind), wind_);
  std::copy(std::begin(s->command), std::end(s->command), command_);
  last_successful_time_ = s->last_successful_time;
  update_outputs();
  return fmi2OK;
}

fmi2Status Instance::free_state(fmi2FMUstate* state) {
  if (state == nullptr || *state == nullptr) return fmi2OK;
  SavedState* s = checked_state(*state, "fmi2FreeFMUstate");
  if (s == nullptr) return fmi2Error;
  s->magic = 0;
  functions_.freeMemory(s);
  *state = nullptr;
  return fmi2OK;
}

// The serialized form: the tag, the GUID, the inputs, the snapshot's size
// and bytes (chutedyn_snapshot's, in this machine's byte order), and a
// 64-bit FNV-1a of everything before it.
fmi2Status Instance::serialized_size(fmi2FMUstate state, std::size_t& size) {
  const SavedState* s = checked_state(state, "fmi2SerializedFMUstateSize");
  if (s == nullptr) return fmi2Error;
  size = sizeof kSerializedTag + kGuidBytes + sizeof(double) * (3 + kChannels + 1) +
         sizeof(std::uint64_t) + s->bytes + sizeof(std::uint64_t);
  return fmi2OK;
}

fmi2Status Instance::serialize(fmi2FMUstate state, fmi2Byte out[], std::size_t size) {
  const char* f = "fmi2SerializeFMUstate";
  std::size_t need = 0;
  if (serialized_size(state, need) != fmi2OK) return fmi2Error;
  if (out == nullptr) return refuse(fmi2Error, f, "serializedState is NULL");
  if (size != need)
    return refuse(fmi2Error, f, "size %zu is not fmi2SerializedFMUstateSize's %zu", size, need);
  const SavedState* s = static_cast<const SavedState*>(state);
  unsigned char* p = reinterpret_cast<unsigned char*>(out);
  const auto put = [&](const void* from, std::size_t n) {
    std::memcpy(p, from, n);
    p += n;
  };
  put(kSerializedTag, sizeof kSerializedTag);
  put(guid().data(), kGuidBytes);
  put(s->wind, sizeof s->wind);
  put(s->command, sizeof s->command);
  put(&s->last_successful_time, sizeof(double));
  const std::uint64_t bytes = s->bytes;
  put(&bytes, sizeof bytes);
  put(s->snapshot, s->bytes);
  const std::uint64_t sum = fnv1a(reinterpret_cast<const unsigned char*>(out), need - 8);
  put(&sum, sizeof sum);
  return fmi2OK;
}

fmi2Status Instance::deserialize(const fmi2Byte in[], std::size_t size, fmi2FMUstate* state) {
  const char* f = "fmi2DeSerializeFMUstate";
  if (in == nullptr || state == nullptr)
    return refuse(fmi2Error, f, "serializedState or FMUstate is NULL");
  const std::size_t fixed = sizeof kSerializedTag + kGuidBytes +
                            sizeof(double) * (3 + kChannels + 1) + 2 * sizeof(std::uint64_t);
  const auto* p = reinterpret_cast<const unsigned char*>(in);
  if (size < fixed || std::memcmp(p, kSerializedTag, sizeof kSerializedTag) != 0)
    return refuse(fmi2Error, f, "not a serialized state of this FMU (%zu bytes)", size);
  if (std::memcmp(p + sizeof kSerializedTag, guid().data(), kGuidBytes) != 0)
    return refuse(fmi2Error, f, "serialized by an FMU with another GUID");
  std::uint64_t sum = 0;
  std::memcpy(&sum, p + size - 8, 8);
  if (sum != fnv1a(p, size - 8))
    return refuse(fmi2Error, f, "the serialized state is damaged (its checksum differs)");
  SavedState s;
  const unsigned char* q = p + sizeof kSerializedTag + kGuidBytes;
  const auto get = [&](void* to, std::size_t n) {
    std::memcpy(to, q, n);
    q += n;
  };
  get(s.wind, sizeof s.wind);
  get(s.command, sizeof s.command);
  get(&s.last_successful_time, sizeof(double));
  std::uint64_t bytes = 0;
  get(&bytes, sizeof bytes);
  if (bytes > sizeof s.snapshot || bytes != size - fixed)
    return refuse(fmi2Error, f, "the serialized state's length does not match its size");
  for (const double x : s.wind)
    if (!std::isfinite(x)) return refuse(fmi2Error, f, "the serialized wind is not finite");
  for (const double x : s.command)
    if (!std::isfinite(x)) return refuse(fmi2Error, f, "a serialized command is not finite");
  get(s.snapshot, static_cast<std::size_t>(bytes));
  s.bytes = static_cast<std::size_t>(bytes);
  s.magic = kStateMagic;
  SavedState* target = static_cast<SavedState*>(*state);
  if (target != nullptr && checked_state(target, f) == nullptr) return fmi2Error;
  if (target == nullptr) {
    void* memory = functions_.allocateMemory(1, sizeof(SavedState));
    if (memory == nullptr) return refuse(fmi2Error, f, "allocateMemory returned NULL");
    target = new (memory) SavedState;
  }
  *target = s;
  *state = target;
  return fmi2OK;
}

}  // namespace chutedyn::fmu
