// The fingerprint of a simulator's configuration: what a snapshot must match
// to be restored (sim/snapshot.hpp). FNV-1a over the bytes of every value
// that configures a run: the types (scalar, attitude form, wind source), the
// parameters (every field, model/parameter_list.h), the aerodynamic data's
// values, the wind source's configuration (its configuration() hook, every
// part of a sum), the step and the start time.
//
// Fingerprint is also the archive that configuration() hooks walk
// (detail/configuration_archive.hpp).
#ifndef CHUTEDYN_SIM_FINGERPRINT_HPP
#define CHUTEDYN_SIM_FINGERPRINT_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "chutedyn/detail/configuration_archive.hpp"
#include "chutedyn/model/parameter_fields.hpp"

namespace chutedyn {

class Fingerprint : public detail::ConfigurationArchive<Fingerprint> {
 public:
  // Every field of a Parameters (any scalar).
  template <class P>
  void parameters(const P& p) {
    for_each_parameter([&](const ParameterField& /*field*/, const auto& value) { (*this)(value); },
                       p);
  }

  std::uint64_t value() const { return hash_; }

 private:
  friend class detail::ConfigurationArchive<Fingerprint>;
  // FNV-1a over n bytes (the archive's sink).
  void add_bytes(const void* p, std::size_t n) {
    unsigned char bytes[16];
    std::memcpy(bytes, p, n);
    for (std::size_t i = 0; i < n; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 0x100000001B3ull;
    }
  }
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

}  // namespace chutedyn

#endif  // CHUTEDYN_SIM_FINGERPRINT_HPP
