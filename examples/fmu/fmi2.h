/* The C interface of FMI 2.0 for co-simulation, as the standard (Functional
 * Mock-up Interface 2.0.x, chapters 2 and 4) defines it: its platform types,
 * status codes, callbacks and the signatures of the functions an FMU
 * exports. Written here from the standard's text because Debian packages no
 * FMI headers; an importer compiled with the standard's own headers calls
 * the same symbols with the same types (the "default" types platform). */
#ifndef CHUTEDYN_EXAMPLES_FMU_FMI2_H
#define CHUTEDYN_EXAMPLES_FMU_FMI2_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void* fmi2Component;
typedef void* fmi2ComponentEnvironment;
typedef void* fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
  fmi2DoStepStatus,
  fmi2PendingStatus,
  fmi2LastSuccessfulTime,
  fmi2Terminated
} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment environment, fmi2String instance_name,
                                   fmi2Status status, fmi2String category, fmi2String message, ...);
typedef void* (*fmi2CallbackAllocateMemory)(size_t count, size_t size);
typedef void (*fmi2CallbackFreeMemory)(void* object);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment environment, fmi2Status status);

typedef struct {
  const fmi2CallbackLogger logger;
  const fmi2CallbackAllocateMemory allocateMemory;
  const fmi2CallbackFreeMemory freeMemory;
  const fmi2StepFinished stepFinished;
  const fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define CHUTEDYN_FMI2_FUNCTIONS(X)                                                                \
  X(const char*, fmi2GetTypesPlatform, (void))                                                    \
  X(const char*, fmi2GetVersion, (void))                                                          \
  X(fmi2Status, fmi2SetDebugLogging,                                                              \
    (fmi2Component c, fmi2Boolean logging_on, size_t categories_count,                            \
     const fmi2String categories[]))                                                              \
  X(fmi2Component, fmi2Instantiate,                                                               \
    (fmi2String instance_name, fmi2Type type, fmi2String guid, fmi2String resource_location,      \
     const fmi2CallbackFunctions* functions, fmi2Boolean visible, fmi2Boolean logging_on))        \
  X(void, fmi2FreeInstance, (fmi2Component c))                                                    \
  X(fmi2Status, fmi2SetupExperiment,                                                              \
    (fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance, fmi2Real start_time,     \
     fmi2Boolean stop_time_defined, fmi2Real stop_time))                                          \
  X(fmi2Status, fmi2EnterInitializationMode, (fmi2Component c))                                   \
  X(fmi2Status, fmi2ExitInitializationMode, (fmi2Component c))                                    \
  X(fmi2Status, fmi2Terminate, (fmi2Component c))                                                 \
  X(fmi2Status, fmi2Reset, (fmi2Component c))                                                     \
  X(fmi2Status, fmi2GetReal,                                                                      \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, fmi2Real value[]))             \
  X(fmi2Status, fmi2GetInteger,                                                                   \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, fmi2Integer value[]))          \
  X(fmi2Status, fmi2GetBoolean,                                                                   \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, fmi2Boolean value[]))          \
  X(fmi2Status, fmi2GetString,                                                                    \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, fmi2String value[]))           \
  X(fmi2Status, fmi2SetReal,                                                                      \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, const fmi2Real value[]))       \
  X(fmi2Status, fmi2SetInteger,                                                                   \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, const fmi2Integer value[]))    \
  X(fmi2Status, fmi2SetBoolean,                                                                   \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, const fmi2Boolean value[]))    \
  X(fmi2Status, fmi2SetString,                                                                    \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, const fmi2String value[]))     \
  X(fmi2Status, fmi2GetFMUstate, (fmi2Component c, fmi2FMUstate * state))                         \
  X(fmi2Status, fmi2SetFMUstate, (fmi2Component c, fmi2FMUstate state))                           \
  X(fmi2Status, fmi2FreeFMUstate, (fmi2Component c, fmi2FMUstate * state))                        \
  X(fmi2Status, fmi2SerializedFMUstateSize, (fmi2Component c, fmi2FMUstate state, size_t * size)) \
  X(fmi2Status, fmi2SerializeFMUstate,                                                            \
    (fmi2Component c, fmi2FMUstate state, fmi2Byte serialized[], size_t size))                    \
  X(fmi2Status, fmi2DeSerializeFMUstate,                                                          \
    (fmi2Component c, const fmi2Byte serialized[], size_t size, fmi2FMUstate* state))             \
  X(fmi2Status, fmi2GetDirectionalDerivative,                                                     \
    (fmi2Component c, const fmi2ValueReference unknown[], size_t unknown_count,                   \
     const fmi2ValueReference known[], size_t known_count, const fmi2Real dv_known[],             \
     fmi2Real dv_unknown[]))                                                                      \
  X(fmi2Status, fmi2SetRealInputDerivatives,                                                      \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, const fmi2Integer order[],     \
     const fmi2Real value[]))                                                                     \
  X(fmi2Status, fmi2GetRealOutputDerivatives,                                                     \
    (fmi2Component c, const fmi2ValueReference vr[], size_t count, const fmi2Integer order[],     \
     fmi2Real value[]))                                                                           \
  X(fmi2Status, fmi2DoStep,                                                                       \
    (fmi2Component c, fmi2Real current_communication_point, fmi2Real communication_step_size,     \
     fmi2Boolean no_set_fmu_state_prior_to_current_point))                                        \
  X(fmi2Status, fmi2CancelStep, (fmi2Component c))                                                \
  X(fmi2Status, fmi2GetStatus, (fmi2Component c, const fmi2StatusKind kind, fmi2Status* value))   \
  X(fmi2Status, fmi2GetRealStatus, (fmi2Component c, const fmi2StatusKind kind, fmi2Real* value)) \
  X(fmi2Status, fmi2GetIntegerStatus,                                                             \
    (fmi2Component c, const fmi2StatusKind kind, fmi2Integer* value))                             \
  X(fmi2Status, fmi2GetBooleanStatus,                                                             \
    (fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value))                             \
  X(fmi2Status, fmi2GetStringStatus,                                                              \
    (fmi2Component c, const fmi2StatusKind kind, fmi2String* value))

/* The functions' pointer types (fmi2GetRealTYPE, ...), for importers. */
#define CHUTEDYN_FMI2_DETAIL_TYPE(result, name, parameters) typedef result(*name##TYPE) parameters;
CHUTEDYN_FMI2_FUNCTIONS(CHUTEDYN_FMI2_DETAIL_TYPE)
#undef CHUTEDYN_FMI2_DETAIL_TYPE

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_EXAMPLES_FMU_FMI2_H */
