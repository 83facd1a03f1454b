// The fmi2 functions the FMU exports (the only symbols the shared library
// shows): each checks its component and forwards to fmu_instance.hpp.
#include <cctype>
#include <cstdint>
#include <cstring>
#include <new>
#include <string>

#include "fmi2.h"
#include "fmu_instance.hpp"
#include "fmu_variables.hpp"

using chutedyn::fmu::Instance;

namespace {

// Messages before there is an instance (fmi2Instantiate's refusals).
void log_refusal(const fmi2CallbackFunctions* functions, fmi2String name, const char* message) {
  if (functions == nullptr || functions->logger == nullptr) return;
  char escaped[1024];
  chutedyn::fmu::escape_for_logger(message, escaped, sizeof escaped);
  functions->logger(functions->componentEnvironment, name == nullptr ? "" : name, fmi2Error,
                    "logStatusError", escaped);
}

// "file:///a/b" or "file:/a/b" (RFC 8089) to "/a/b", %XX decoded; "" if
// it is not a local file URI.
std::string resource_folder(const char* uri) {
  if (uri == nullptr) return "";
  std::string u = uri;
  if (u.rfind("file://", 0) == 0)
    u = u.substr(7);
  else if (u.rfind("file:", 0) == 0)
    u = u.substr(5);
  else
    return "";
  if (u.rfind("localhost/", 0) == 0) u = u.substr(9);
  std::string path;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (u[i] == '%' && i + 2 < u.size() && std::isxdigit(static_cast<unsigned char>(u[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(u[i + 2]))) {
      path += static_cast<char>(std::stoi(u.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += u[i];
    }
  }
  while (path.size() > 1 && path.back() == '/')
    path.pop_back();
  return path;
}

Instance* instance(fmi2Component c) {
  return static_cast<Instance*>(c);
}

}  // namespace

#define CHUTEDYN_FMU_EXPORT extern "C" __attribute__((visibility("default")))
#define CHUTEDYN_FMU_INSTANCE(c)        \
  if ((c) == nullptr) return fmi2Error; \
  Instance& in = *instance(c)

CHUTEDYN_FMU_EXPORT const char* fmi2GetTypesPlatform(void) {
  return "default";
}
CHUTEDYN_FMU_EXPORT const char* fmi2GetVersion(void) {
  return "2.0";
}

CHUTEDYN_FMU_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                                                  fmi2String resources,
                                                  const fmi2CallbackFunctions* functions,
                                                  fmi2Boolean /*visible*/, fmi2Boolean logging_on) {
  if (functions == nullptr) return nullptr;
  if (functions->allocateMemory == nullptr || functions->freeMemory == nullptr) {
    log_refusal(functions, name, "fmi2Instantiate: allocateMemory and freeMemory are required");
    return nullptr;
  }
  if (name == nullptr || *name == '\0') {
    log_refusal(functions, name, "fmi2Instantiate: instanceName is empty");
    return nullptr;
  }
  if (type != fmi2CoSimulation) {
    log_refusal(functions, name, "fmi2Instantiate: the FMU is for co-simulation only");
    return nullptr;
  }
  if (guid == nullptr || chutedyn::fmu::guid() != guid) {
    const std::string why = "fmi2Instantiate: fmuGUID " + std::string(guid ? guid : "NULL") +
                            " is not this FMU's " + chutedyn::fmu::guid();
    log_refusal(functions, name, why.c_str());
    return nullptr;
  }
  void* memory = functions->allocateMemory(1, sizeof(Instance));
  if (memory == nullptr) {
    log_refusal(functions, name, "fmi2Instantiate: allocateMemory returned NULL");
    return nullptr;
  }
  if (reinterpret_cast<std::uintptr_t>(memory) % alignof(Instance) != 0) {
    functions->freeMemory(memory);
    log_refusal(functions, name, "fmi2Instantiate: allocateMemory's memory is not aligned");
    return nullptr;
  }
  return new (memory) Instance(name, *functions, resource_folder(resources), logging_on != 0);
}

CHUTEDYN_FMU_EXPORT void fmi2FreeInstance(fmi2Component c) {
  if (c == nullptr) return;
  Instance* in = instance(c);
  const fmi2CallbackFreeMemory free_memory = in->functions().freeMemory;
  (void)in->reset();  // ends the simulator
  in->~Instance();
  free_memory(c);
}

CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n,
                                                   const fmi2String categories[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.set_debug_logging(on != 0, n, categories);
}

CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolerance_defined,
                                                   fmi2Real /*tolerance*/, fmi2Real start,
                                                   fmi2Boolean stop_defined, fmi2Real stop) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.setup_experiment(tolerance_defined != 0, start, stop_defined != 0, stop);
}

CHUTEDYN_FMU_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.enter_initialization();
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.exit_initialization();
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.terminate();
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.reset();
}

CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                           fmi2Real value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.get_real(vr, n, value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[],
                                              size_t n, fmi2Integer value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.no_such_type("fmi2GetInteger", vr, n, value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[],
                                              size_t n, fmi2Boolean value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.no_such_type("fmi2GetBoolean", vr, n, value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[],
                                             size_t n, fmi2String value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.get_string(vr, n, value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                           const fmi2Real value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.set_real(vr, n, value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[],
                                              size_t n, const fmi2Integer value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.no_such_type("fmi2SetInteger", vr, n, value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[],
                                              size_t n, const fmi2Boolean value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.no_such_type("fmi2SetBoolean", vr, n, value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[],
                                             size_t n, const fmi2String value[]) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.set_string(vr, n, value);
}

CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.get_state(state);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.set_state(state);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.free_state(state);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state,
                                                          size_t* size) {
  CHUTEDYN_FMU_INSTANCE(c);
  if (size == nullptr) return in.refuse(fmi2Error, "fmi2SerializedFMUstateSize", "size is NULL");
  return in.serialized_size(state, *size);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state,
                                                     fmi2Byte out[], size_t size) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.serialize(state, out, size);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte in_bytes[],
                                                       size_t size, fmi2FMUstate* state) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.deserialize(in_bytes, size, state);
}

CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c,
                                                            const fmi2ValueReference*, size_t,
                                                            const fmi2ValueReference*, size_t,
                                                            const fmi2Real*, fmi2Real*) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.refuse(fmi2Error, "fmi2GetDirectionalDerivative",
                   "not provided (providesDirectionalDerivative=\"false\")");
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c,
                                                           const fmi2ValueReference*, size_t,
                                                           const fmi2Integer*, const fmi2Real*) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.refuse(fmi2Error, "fmi2SetRealInputDerivatives",
                   "inputs are not interpolated (canInterpolateInputs=\"false\")");
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c,
                                                            const fmi2ValueReference*, size_t,
                                                            const fmi2Integer*, fmi2Real*) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.refuse(fmi2Error, "fmi2GetRealOutputDerivatives",
                   "not provided (maxOutputDerivativeOrder=\"0\")");
}

CHUTEDYN_FMU_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real current, fmi2Real step,
                                          fmi2Boolean /*no_set_prior*/) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.do_step(current, step);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.refuse(fmi2Error, "fmi2CancelStep", "steps are not asynchronous: none to cancel");
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.refuse(fmi2Error, "fmi2GetStatus", "steps are not asynchronous: no status to ask");
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind,
                                                 fmi2Real* value) {
  CHUTEDYN_FMU_INSTANCE(c);
  if (kind != fmi2LastSuccessfulTime || value == nullptr)
    return in.refuse(fmi2Error, "fmi2GetRealStatus",
                     "only fmi2LastSuccessfulTime, into a value that is not NULL");
  return in.last_successful_time(*value);
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind,
                                                    fmi2Integer*) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.refuse(fmi2Error, "fmi2GetIntegerStatus", "no integer status");
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind,
                                                    fmi2Boolean* value) {
  CHUTEDYN_FMU_INSTANCE(c);
  if (kind != fmi2Terminated || value == nullptr)
    return in.refuse(fmi2Error, "fmi2GetBooleanStatus",
                     "only fmi2Terminated, into a value that is not NULL");
  *value = fmi2False;  // the FMU never asks to end the simulation
  return fmi2OK;
}
CHUTEDYN_FMU_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind,
                                                   fmi2String*) {
  CHUTEDYN_FMU_INSTANCE(c);
  return in.refuse(fmi2Error, "fmi2GetStringStatus", "no string status");
}
