// One instance of the FMU (fmi2Instantiate's component): the case it
// flies, its settings and inputs, the C API simulator in its own storage,
// and the FMI 2.0 co-simulation state machine. fmu_functions.cpp forwards
// the fmi2 functions here. Every refused call returns fmi2Error (fmi2Discard
// for a step that fails part way) with a message through the logger, and
// changes nothing: the instance stays usable (lib/docs/integration.md).
//
// The heap is used while the case is read (fmi2EnterInitializationMode,
// and a get or an exit after a setting changed it in initialization mode),
// by fmi2DeSerializeFMUstate's state (allocateMemory) and never by
// fmi2DoStep, the getters and setters or fmi2Get/SetFMUstate on a state
// that exists.
#ifndef CHUTEDYN_EXAMPLES_FMU_FMU_INSTANCE_HPP
#define CHUTEDYN_EXAMPLES_FMU_FMU_INSTANCE_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "chutedyn/c_api.h"
#include "fmi2.h"
#include "fmu_variables.hpp"

namespace chutedyn::fmu {

// What fmi2GetFMUstate keeps: the inputs and the simulator's snapshot.
struct SavedState {
  std::uint64_t magic = 0;
  double wind[3] = {};
  double command[kChannels] = {};
  double last_successful_time = 0;
  std::size_t bytes = 0;
  unsigned char snapshot[CHUTEDYN_SNAPSHOT_MAX_BYTES] = {};
};

// The logger takes a message as a printf format, and FMI reads "#" as the
// start of a value reference: both are doubled into out (cut at capacity).
void escape_for_logger(const char* message, char* out, std::size_t capacity);

class Instance {
 public:
  Instance(const char* name, const fmi2CallbackFunctions& functions, std::string resources,
           bool logging_on);

  fmi2Status set_debug_logging(bool on, std::size_t count, const fmi2String categories[]);
  fmi2Status setup_experiment(bool tolerance_defined, double start_s, bool stop_defined,
                              double stop_s);
  fmi2Status enter_initialization();
  fmi2Status exit_initialization();
  fmi2Status terminate();
  fmi2Status reset();

  fmi2Status get_real(const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]);
  fmi2Status set_real(const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]);
  fmi2Status get_string(const fmi2ValueReference vr[], std::size_t n, fmi2String value[]);
  fmi2Status set_string(const fmi2ValueReference vr[], std::size_t n, const fmi2String value[]);
  // Integer and Boolean: the FMU has none (any reference is unknown).
  fmi2Status no_such_type(const char* function, const fmi2ValueReference vr[], std::size_t n,
                          const void* value);

  fmi2Status do_step(double current_s, double step_s);
  fmi2Status last_successful_time(double& t_s);

  fmi2Status get_state(fmi2FMUstate* state);
  fmi2Status set_state(fmi2FMUstate state);
  fmi2Status free_state(fmi2FMUstate* state);
  fmi2Status serialized_size(fmi2FMUstate state, std::size_t& size);
  fmi2Status serialize(fmi2FMUstate state, fmi2Byte out[], std::size_t size);
  fmi2Status deserialize(const fmi2Byte in[], std::size_t size, fmi2FMUstate* state);

  // A refusal: logs "function: why" (logStatusError) and returns status.
  fmi2Status refuse(fmi2Status status, const char* function, const char* format, ...)
      __attribute__((format(printf, 4, 5)));

  const fmi2CallbackFunctions& functions() const { return functions_; }

 private:
  enum class Mode { instantiated, initialization, step_complete, terminated };

  void log(fmi2Status status, const char* category, const char* message);
  fmi2Status build(const char* function);  // reads the case and starts the simulator
  void update_outputs();
  double output(const Variable& v) const;
  SavedState* checked_state(fmi2FMUstate state, const char* function);
  bool in(Mode a) const { return mode_ == a; }

  std::string name_;
  fmi2CallbackFunctions functions_;
  std::string resources_;  // the resources folder (from the URI), no trailing '/'
  bool log_events_ = false;

  Mode mode_ = Mode::instantiated;
  bool experiment_set_ = false;
  double start_s_ = 0;

  // Settings (parameters): used by the next build.
  std::string case_file_;
  bool step_set_ = false;
  double step_s_ = 0;
  std::vector<bool> parameter_set_;
  std::vector<double> parameter_value_;
  bool dirty_ = true;  // a setting changed since the last build

  // Inputs.
  double wind_[3] = {};
  double command_[kChannels] = {};

  // Built from the case.
  bool built_ = false;
  host::Case case_;
  WindMix<double> case_wind_;
  host::HostGrid<chutedyn_real> grid_;
  chutedyn_real table_[4][CHUTEDYN_TABLE_MAX_POINTS] = {};
  double h_ = 0;
  int channels_ = 0;
  double last_successful_time_ = 0;
  // Two simulators' storage: the live one (live_, -1 before the first
  // build) and the one the next build is made in.
  chutedyn_sim sims_[2] = {};
  int live_ = -1;
  chutedyn_sim& sim() { return sims_[live_ < 0 ? 0 : live_]; }
  double outputs_[kOutputs] = {};
  double positions_[kChannels] = {};
};

}  // namespace chutedyn::fmu

#endif  // CHUTEDYN_EXAMPLES_FMU_FMU_INSTANCE_HPP
