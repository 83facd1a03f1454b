// libFuzzer: any bytes as a case file (examples/cases/README.md). The
// reader refuses them with a message naming the file, or gives a case the
// core's checks accept; that case then flies briefly in both scalars with
// the reference table in place of its own (fly_briefly's invariants).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace chutedyn;
  const std::string text(reinterpret_cast<const char*>(data), size);
  host::Case c;
  std::string error;
  if (!host::parse_case(text, "fuzz.json", c, error)) {
    if (error.rfind("fuzz.json: ", 0) != 0) fuzz::fail("a refusal that does not name the file");
    return 0;
  }
  c.table = fuzz::reference_case().table;
  c.grid.clear();
  fuzz::fly_briefly(c);
  return 0;
}
