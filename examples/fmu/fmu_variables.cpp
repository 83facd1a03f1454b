#include "fmu_variables.hpp"

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "chutedyn/c_api.h"
#include "chutedyn/version.hpp"

namespace chutedyn::fmu {
namespace {

// The parameter's unit from its member's suffix (the library's names say
// their unit: model/parameters.hpp).
const char* unit_of(const char* path) {
  const auto ends = [&](const char* suffix) {
    const std::size_t n = std::strlen(path), k = std::strlen(suffix);
    return n >= k && std::strcmp(path + n - k, suffix) == 0;
  };
  if (ends("_kg_m2")) return "kg.m2";
  if (ends("_kg_m3")) return "kg/m3";
  if (ends("_m_s2")) return "m/s2";
  if (ends("_m2")) return "m2";
  if (ends("_kg")) return "kg";
  if (ends("_m")) return "m";
  return "1";
}

struct ParameterRow {
  ParameterVariable p;
  const char* path;
};

#define CHUTEDYN_FMU_PARAMETER_REAL(path, key) \
  {{key, [](Parameters<double>& x) -> double& { return x.path; }}, #path},
#define CHUTEDYN_FMU_PARAMETER_FLAG(path, key)
#define CHUTEDYN_FMU_PARAMETER_ENUM(path, key)
#define CHUTEDYN_FMU_PARAMETER(path, c_type, c_name, key, check, status, presence) \
  CHUTEDYN_FMU_PARAMETER_##c_type(path, key)
const ParameterRow kParameterRows[] = {CHUTEDYN_PARAMETER_LIST(CHUTEDYN_FMU_PARAMETER)};
#undef CHUTEDYN_FMU_PARAMETER
#undef CHUTEDYN_FMU_PARAMETER_REAL
#undef CHUTEDYN_FMU_PARAMETER_FLAG
#undef CHUTEDYN_FMU_PARAMETER_ENUM

struct OutputColumn {
  const char* name;
  const char* unit;
  const char* display_unit;
  const char* description;
};
// MODEL.md section 7's columns, in their order, SI.
const OutputColumn kOutputColumns[kOutputs] = {
    {"t", "s", "", "time"},
    {"x1", "m", "", "canopy centroid, Earth axes (north)"},
    {"y1", "m", "", "canopy centroid, Earth axes (east)"},
    {"z1", "m", "", "canopy centroid, Earth axes (down)"},
    {"u", "m/s", "", "velocity of the centroid, body x"},
    {"v", "m/s", "", "velocity of the centroid, body y"},
    {"w", "m/s", "", "velocity of the centroid, body z (the symmetry axis)"},
    {"p", "rad/s", "deg/s", "body rate about x"},
    {"q", "rad/s", "deg/s", "body rate about y"},
    {"r", "rad/s", "deg/s", "body rate about z"},
    {"theta", "rad", "deg", "Euler angle theta (3-2-1)"},
    {"phi", "rad", "deg", "Euler angle phi (3-2-1)"},
    {"psi", "rad", "deg", "Euler angle psi (3-2-1)"},
    {"attitude", "rad", "deg", "angle between the symmetry axis and the vertical"},
    {"alpha_c", "rad", "deg", "incidence at the canopy"},
    {"airspeed_c", "m/s", "", "canopy airspeed"},
};

std::vector<Variable> make_variables() {
  std::vector<Variable> v;
  v.push_back({kCaseFileVr, "case_file", Role::case_file, 0, "", "",
               "the case file (a path; empty: the default case in the FMU's resources)"});
  v.push_back({kModelStepVr, "integration.step", Role::model_step, 0, "s", "",
               "the model's fixed step (the case's integration.step unless set); every "
               "communication step is a whole number of them"});
  const auto& ps = parameter_variables();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!exposed(ps[i])) continue;
    v.push_back({kParameterVr + static_cast<unsigned>(i), ps[i].key, Role::parameter,
                 static_cast<int>(i), unit_of(kParameterRows[i].path), "",
                 std::string("the case-file key ") + ps[i].key + " (the case's value unless set)"});
  }
  const char* const axes[3] = {"x1", "y1", "z1"};
  for (int i = 0; i < 3; ++i)
    v.push_back({kWindVr + static_cast<unsigned>(i), std::string("wind_") + axes[i], Role::wind, i,
                 "m/s", "",
                 std::string("wind along Earth ") + axes[i] + ", added to the case's own wind"});
  for (int i = 0; i < kChannels; ++i)
    v.push_back({kCommandVr + static_cast<unsigned>(i), "command_" + std::to_string(i),
                 Role::command, i, "1", "",
                 "command of control channel " + std::to_string(i) +
                     " in [-1, 1] (the case's controls.channels order; beyond them: 0)"});
  for (int i = 0; i < kOutputs; ++i) {
    const OutputColumn& c = kOutputColumns[i];
    v.push_back({kOutputVr + static_cast<unsigned>(i), c.name, Role::output, i, c.unit,
                 c.display_unit, c.description});
  }
  for (int i = 0; i < kChannels; ++i)
    v.push_back({kPositionVr + static_cast<unsigned>(i), "a_" + std::to_string(i), Role::position,
                 i, "1", "",
                 "actuator position of control channel " + std::to_string(i) +
                     " (the CLI's a_<name> column; beyond the case's channels: 0)"});
  return v;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

const char* causality(Role r) {
  switch (r) {
    case Role::case_file:
    case Role::model_step:
    case Role::parameter:
      return "parameter";
    case Role::wind:
    case Role::command:
      return "input";
    case Role::output:
    case Role::position:
      break;
  }
  return "output";
}

}  // namespace

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

const std::vector<ParameterVariable>& parameter_variables() {
  static const std::vector<ParameterVariable> list = [] {
    std::vector<ParameterVariable> l;
    for (const ParameterRow& r : kParameterRows)
      l.push_back(r.p);
    return l;
  }();
  return list;
}

bool exposed(const ParameterVariable& p) {
  for (const char* prefix : {"canopy.apparent_mass_coefficients", "canopy.plane_symmetry",
                             "environment.origin_altitude_msl"})
    if (std::strncmp(p.key, prefix, std::strlen(prefix)) == 0) return false;
  return true;
}

const std::vector<Variable>& variables() {
  static const std::vector<Variable> list = make_variables();
  return list;
}

const Variable* find_variable(unsigned vr) {
  for (const Variable& v : variables())
    if (v.vr == vr) return &v;
  return nullptr;
}

const std::string& guid() {
  static const std::string text = [] {
    std::string what = std::string(CHUTEDYN_VERSION_STRING) + "/" +
                       std::to_string(sizeof(chutedyn_real)) + "/fmu 1";
    for (const Variable& v : variables())
      what += "|" + std::to_string(v.vr) + "," + v.name + "," +
              std::to_string(static_cast<int>(v.role)) + "," + v.unit;
    const std::uint64_t a = fnv1a(what.data(), what.size());
    const std::uint64_t b = fnv1a(what.data(), what.size(), a ^ 0x9e3779b97f4a7c15ull);
    char buf[40];
    std::snprintf(buf, sizeof buf,
                  "{%08" PRIx64 "-%04" PRIx64 "-%04" PRIx64 "-%04" PRIx64 "-%012" PRIx64 "}",
                  a >> 32, (a >> 16) & 0xffff, a & 0xffff, b >> 48, b & UINT64_C(0xffffffffffff));
    return std::string(buf);
  }();
  return text;
}

std::string model_description(const Starts& starts) {
  std::string x;
  x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"chutedyn\" guid=\"" + guid() +
       "\"\n  description=\"Six-degree-of-freedom parachute (canopy and rigidly attached "
       "payload) of chutedyn: a case file flown with the wind and the control commands as "
       "inputs\"\n  generationTool=\"chutedyn " CHUTEDYN_VERSION_STRING
       "\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n";
  x +=
      "  <CoSimulation modelIdentifier=\"chutedyn\" canHandleVariableCommunicationStepSize=\"true\""
      " canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\""
      " canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\""
      " providesDirectionalDerivative=\"false\"/>\n";
  x += "  <UnitDefinitions>\n";
  x += "    <Unit name=\"1\"/>\n";
  x += "    <Unit name=\"kg\"><BaseUnit kg=\"1\"/></Unit>\n";
  x += "    <Unit name=\"kg.m2\"><BaseUnit kg=\"1\" m=\"2\"/></Unit>\n";
  x += "    <Unit name=\"kg/m3\"><BaseUnit kg=\"1\" m=\"-3\"/></Unit>\n";
  x += "    <Unit name=\"m\"><BaseUnit m=\"1\"/></Unit>\n";
  x += "    <Unit name=\"m/s\"><BaseUnit m=\"1\" s=\"-1\"/></Unit>\n";
  x += "    <Unit name=\"m/s2\"><BaseUnit m=\"1\" s=\"-2\"/></Unit>\n";
  x += "    <Unit name=\"m2\"><BaseUnit m=\"2\"/></Unit>\n";
  x += "    <Unit name=\"rad\"><BaseUnit rad=\"1\"/>"
       "<DisplayUnit name=\"deg\" factor=\"57.295779513082323\"/></Unit>\n";
  x += "    <Unit name=\"rad/s\"><BaseUnit rad=\"1\" s=\"-1\"/>"
       "<DisplayUnit name=\"deg/s\" factor=\"57.295779513082323\"/></Unit>\n";
  x += "    <Unit name=\"s\"><BaseUnit s=\"1\"/></Unit>\n";
  x += "  </UnitDefinitions>\n";
  x += "  <LogCategories>\n"
       "    <Category name=\"logStatusError\" description=\"refused calls and failed steps\"/>\n"
       "    <Category name=\"logStatusWarning\" description=\"clamped commands\"/>\n"
       "    <Category name=\"logEvents\" description=\"the case loaded, what of it is not "
       "flown\"/>\n"
       "  </LogCategories>\n";
  x += "  <DefaultExperiment startTime=\"0\" stopTime=\"" + number(starts.duration_s) +
       "\" stepSize=\"" + number(starts.output_interval_s) + "\"/>\n";
  x += "  <ModelVariables>\n";
  std::string outputs;
  int index = 0;
  for (const Variable& v : variables()) {
    ++index;
    x += "    <!-- " + std::to_string(index) + " -->\n";
    x += "    <ScalarVariable name=\"" + escaped(v.name) + "\" valueReference=\"" +
         std::to_string(v.vr) + "\" description=\"" + escaped(v.description) + "\" causality=\"" +
         causality(v.role) + "\" variability=\"";
    switch (v.role) {
      case Role::case_file:
        x += "fixed\">\n      <String start=\"\"/>\n";
        break;
      case Role::model_step:
      case Role::parameter: {
        const double start = v.role == Role::model_step
                                 ? starts.model_step_s
                                 : starts.parameters[static_cast<std::size_t>(v.index)];
        x += "fixed\" initial=\"exact\">\n      <Real start=\"" + number(start) + "\" unit=\"" +
             v.unit + "\"/>\n";
        break;
      }
      case Role::wind:
      case Role::command:
        x += "continuous\">\n      <Real start=\"0\" unit=\"" + std::string(v.unit) + "\"/>\n";
        break;
      case Role::output:
      case Role::position:
        x += "continuous\" initial=\"calculated\">\n      <Real unit=\"" + std::string(v.unit) +
             "\"" +
             (*v.display_unit ? std::string(" displayUnit=\"") + v.display_unit + "\"" : "") +
             "/>\n";
        outputs += "      <Unknown index=\"" + std::to_string(index) + "\"/>\n";
        break;
    }
    x += "    </ScalarVariable>\n";
  }
  x += "  </ModelVariables>\n";
  x += "  <ModelStructure>\n    <Outputs>\n" + outputs + "    </Outputs>\n";
  x += "    <InitialUnknowns>\n" + outputs + "    </InitialUnknowns>\n  </ModelStructure>\n";
  x += "</fmiModelDescription>\n";
  return x;
}

}  // namespace chutedyn::fmu
