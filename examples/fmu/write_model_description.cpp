// Writes the FMU's modelDescription.xml (fmu_variables.hpp), with the
// default case's values as the parameters' start values:
//   write_model_description DEFAULT_CASE OUT.xml
// Exit 0, or 2 with a message (the case refused, the file not written).
#include <cstdio>
#include <string>

#include "case_file.hpp"
#include "fmu_variables.hpp"

int main(int argc, char** argv) {
  using namespace chutedyn;
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_model_description DEFAULT_CASE OUT.xml\n");
    return 2;
  }
  host::Case c;
  std::string error;
  if (!host::load_case(argv[1], c, error)) {
    std::fprintf(stderr, "write_model_description: %s\n", error.c_str());
    return 2;
  }
  fmu::Starts starts;
  starts.model_step_s = c.step;
  for (const fmu::ParameterVariable& p : fmu::parameter_variables())
    starts.parameters.push_back(p.field(c.params));
  starts.duration_s = c.duration;
  starts.output_interval_s = c.output_interval;
  const std::string xml = fmu::model_description(starts);
  std::FILE* out = std::fopen(argv[2], "wb");
  const bool written = out != nullptr && std::fwrite(xml.data(), 1, xml.size(), out) == xml.size();
  if (out == nullptr || std::fclose(out) != 0 || !written) {
    std::fprintf(stderr, "write_model_description: could not write %s\n", argv[2]);
    std::remove(argv[2]);
    return 2;
  }
  return 0;
}
