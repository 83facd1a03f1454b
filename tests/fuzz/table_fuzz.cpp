// libFuzzer: any bytes as an aerodynamic table (alpha_deg,CL,CD,CM_apex)
// and as a two-angle grid CSV. Each reader refuses them with a message
// naming the file, or gives data the core accepts in double; the reference
// drop then flies briefly with it in both scalars (fly_briefly's
// invariants: the float conversion of the data is checked there too).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace chutedyn;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  host::Case c = fuzz::reference_case();
  if (host::parse_aero_table(text, "fuzz.csv", c.table, error)) {
    fuzz::fly_briefly(c);
  } else if (error.rfind("fuzz.csv", 0) != 0) {
    fuzz::fail("a table refusal that does not name the file");
  }
  c = fuzz::reference_case();
  error.clear();
  if (host::parse_aero_grid(text, "fuzz.csv", c.grid, error)) {
    c.table.clear();
    fuzz::fly_briefly(c);
  } else if (error.rfind("fuzz.csv", 0) != 0) {
    fuzz::fail("a grid refusal that does not name the file");
  }
  return 0;
}
