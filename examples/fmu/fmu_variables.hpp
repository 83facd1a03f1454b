// The FMU's variables (lib/docs/integration.md has the table): one list
// behind both the binary's value references and modelDescription.xml, so
// the two cannot differ, and the GUID that ties them together.
//
//   vr 0        case_file         String parameter: a case file's path, or
//                                 empty for resources/ (the default case)
//   vr 1        integration.step  the model step (s); the case's if not set
//   vr 100 + i  a case-file key   the case's principal physical parameters
//                                 (model/parameter_list.h's REAL fields but
//                                 the optional apparent-mass, plane-symmetry
//                                 and atmosphere ones); the case's if not set
//   vr 200..202 wind_x1..wind_z1  input: wind in Earth axes (m/s), added to
//                                 the case's own wind
//   vr 210..213 command_0..3      input: the control channels' commands
//   vr 300..315 t ... airspeed_c  output: MODEL.md section 7's CSV columns,
//                                 SI (rad, rad/s)
//   vr 320..323 a_0..a_3          output: the channels' actuator positions
#ifndef CHUTEDYN_EXAMPLES_FMU_FMU_VARIABLES_HPP
#define CHUTEDYN_EXAMPLES_FMU_FMU_VARIABLES_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "chutedyn/chutedyn.hpp"

namespace chutedyn::fmu {

enum class Role { case_file, model_step, parameter, wind, command, output, position };

inline constexpr unsigned kCaseFileVr = 0;
inline constexpr unsigned kModelStepVr = 1;
inline constexpr unsigned kParameterVr = 100;
inline constexpr unsigned kWindVr = 200;
inline constexpr unsigned kCommandVr = 210;
inline constexpr unsigned kOutputVr = 300;
inline constexpr unsigned kPositionVr = 320;
inline constexpr int kChannels = 4;  // CHUTEDYN_MAX_CONTROL_CHANNELS
inline constexpr int kOutputs = 16;  // MODEL.md section 7's columns

struct Variable {
  unsigned vr = 0;
  std::string name;
  Role role = Role::output;
  int index = 0;  // within its role: parameter, wind axis, channel or column
  const char* unit = "";
  const char* display_unit = "";  // "" when the unit is shown as it is
  std::string description;
};

// A principal physical parameter: its case-file key and its member of
// Parameters<double>.
struct ParameterVariable {
  const char* key;
  double& (*field)(Parameters<double>&);
};
// All REAL parameters of model/parameter_list.h, in its order (vr 100 + i);
// exposed() says which the FMU offers.
const std::vector<ParameterVariable>& parameter_variables();
bool exposed(const ParameterVariable& p);

// Every variable, in the order of modelDescription.xml.
const std::vector<Variable>& variables();
// The variable with this value reference, or nullptr.
const Variable* find_variable(unsigned vr);

// The GUID: a hash of every variable's name, reference, role and unit, the
// library version and the scalar, written as a GUID.
const std::string& guid();

// 64-bit FNV-1a of n bytes, from the standard offset basis or from h.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 14695981039346656037ull);

// The start values of the description: the default case's.
struct Starts {
  double model_step_s = 0;
  std::vector<double> parameters;  // one per parameter_variables() entry
  double duration_s = 0, output_interval_s = 0;
};
// modelDescription.xml, whole.
std::string model_description(const Starts& starts);

}  // namespace chutedyn::fmu

#endif  // CHUTEDYN_EXAMPLES_FMU_FMU_VARIABLES_HPP
