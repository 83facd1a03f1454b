// Snapshots: the complete dynamic state of a simulator (state, compensation,
// integration history, time, diagnostics, the wind source's own state) as
// bytes in a caller's buffer, so a trainer can rewind and a flight computer
// can checkpoint. No heap; the buffer is the caller's.
//
// One function per stateful type lists its fields once:
//   template <class Archive> void serialize_state(Archive& a) { a(x_); a(y_); }
// and three archives walk it: StateWriter copies fields out, StateChecker
// reads a buffer and checks every value without writing anything, and
// StateReader copies values in. Restoring runs the checker first, so a
// buffer that fails any check changes nothing.
//
// Layout (lib/docs/snapshot.md): a 32-byte header (magic, format version,
// scalar size, byte order, payload size, configuration fingerprint, CRC-32
// of the payload), then the fields in declaration order, each in the
// machine's byte order. A snapshot restores into a simulator initialised
// with the same parameters, table, step, start time and wind type on a
// machine with the same scalar and byte order; anything else is refused
// with a status that names the mismatch.
#ifndef CHUTEDYN_SNAPSHOT_HPP
#define CHUTEDYN_SNAPSHOT_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

namespace chutedyn {

namespace snapshot_format {
inline constexpr std::uint32_t kMagic = 0x4E534443u;  // "CDSN" in little-endian bytes
// The format version (lib/docs/snapshot.md lists what each changed).
inline constexpr std::uint16_t kVersion = 3;
inline constexpr std::size_t kHeaderBytes = 32;
inline constexpr std::uint8_t kLittleEndian = 1, kBigEndian = 2;

inline std::uint8_t byte_order() {
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1 ? kLittleEndian : kBigEndian;
}

// CRC-32 (IEEE 802.3, reflected 0xEDB88320), bit by bit: no table, the same
// cost for every byte.
inline std::uint32_t crc32(const unsigned char* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) {
      const std::uint32_t mask = 0u - (crc & 1u);
      crc = (crc >> 1) ^ (0xEDB88320u & mask);
    }
  }
  return ~crc;
}
}  // namespace snapshot_format

namespace detail {
template <typename T>
inline constexpr bool is_plain_field = std::is_arithmetic<T>::value || std::is_enum<T>::value;

}  // namespace detail

// What every archive shares: a walk hands it plain fields, fixed-size Eigen
// matrices and arrays, and each of those comes down to field() on one
// plain value, which each archive defines. bounded() marks an integer that
// must lie in [0, limit), in_range() a value in [lo, hi]; only the checker
// looks at the limits.
template <class Derived>
class StateArchive {
 public:
  template <typename T>
  std::enable_if_t<detail::is_plain_field<T>> operator()(T& value) {
    derived().field(value);
  }
  template <typename S, int R, int C, int O, int MR, int MC>
  void operator()(Eigen::Matrix<S, R, C, O, MR, MC>& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i)
      derived().field(m.data()[i]);
  }
  template <typename T, std::size_t N>
  void operator()(T (&array)[N]) {
    for (T& x : array)
      (*this)(x);
  }
  template <typename T>
  void bounded(T& value, T /*limit*/) {
    derived().field(value);
  }
  // A floating-point value that must lie in [lo, hi]; only the checker
  // looks at the range.
  template <typename T>
  void in_range(T& value, T /*lo*/, T /*hi*/) {
    derived().field(value);
  }

 private:
  Derived& derived() { return static_cast<Derived&>(*this); }
};

// Counts the bytes a walk would write.
class StateSizer : public StateArchive<StateSizer> {
 public:
  static constexpr bool loading = false;
  template <typename T>
  void field(T& /*value*/) {
    size_ += sizeof(T);
  }
  std::size_t size() const { return size_; }

 private:
  std::size_t size_ = 0;
};

// Copies fields out into a buffer of the size StateSizer gave (it never
// writes past the capacity it was given).
class StateWriter : public StateArchive<StateWriter> {
 public:
  static constexpr bool loading = false;
  StateWriter(unsigned char* out, std::size_t capacity) : out_(out), capacity_(capacity) {}
  template <typename T>
  void field(T& value) {
    if (capacity_ - size_ < sizeof(T)) return;
    std::memcpy(out_ + size_, &value, sizeof(T));
    size_ += sizeof(T);
  }
  std::size_t size() const { return size_; }

 private:
  unsigned char* out_;
  std::size_t capacity_;
  std::size_t size_ = 0;
};

// Reads a buffer as a walk would and checks every value (floating-point
// values finite, bools 0 or 1, bounded integers in range), writing nothing.
class StateChecker : public StateArchive<StateChecker> {
 public:
  static constexpr bool loading = false;
  StateChecker(const unsigned char* in, std::size_t size) : in_(in), size_(size) {}
  template <typename T>
  void field(T& /*field*/) {
    T value{};
    if (!get(&value, sizeof(T))) return;
    if constexpr (std::is_floating_point<T>::value) {
      if (!std::isfinite(value)) bad_ = true;
    } else if constexpr (std::is_same<T, bool>::value) {
      unsigned char raw = 0;
      std::memcpy(&raw, &value, 1);
      if (raw > 1u) bad_ = true;
    }
  }
  template <typename T>
  void bounded(T& /*field*/, T limit) {
    T value{};
    if (!get(&value, sizeof(T))) return;
    if (value < T(0) || !(value < limit)) bad_ = true;
  }
  template <typename T>
  void in_range(T& /*field*/, T lo, T hi) {
    T value{};
    if (!get(&value, sizeof(T))) return;
    if (!(value >= lo && value <= hi)) bad_ = true;
  }
  // Every value was present and valid, and the buffer had nothing left.
  bool ok() const { return !bad_ && used_ == size_; }

 private:
  bool get(void* p, std::size_t n) {
    if (bad_ || size_ - used_ < n) {
      bad_ = true;
      return false;
    }
    std::memcpy(p, in_ + used_, n);
    used_ += n;
    return true;
  }
  const unsigned char* in_;
  std::size_t size_;
  std::size_t used_ = 0;
  bool bad_ = false;
};

// Copies values in. Run only on a buffer StateChecker accepted.
class StateReader : public StateArchive<StateReader> {
 public:
  static constexpr bool loading = true;
  explicit StateReader(const unsigned char* in) : in_(in) {}
  template <typename T>
  void field(T& value) {
    std::memcpy(&value, in_ + used_, sizeof(T));
    used_ += sizeof(T);
  }

 private:
  const unsigned char* in_;
  std::size_t used_ = 0;
};

// The header, field by field (written with memcpy: no alignment needed).
struct SnapshotHeader {
  std::uint32_t magic = snapshot_format::kMagic;
  std::uint16_t version = snapshot_format::kVersion;
  std::uint8_t scalar_bytes = 0;
  std::uint8_t byte_order = 0;
  std::uint32_t payload_bytes = 0;
  std::uint32_t crc32 = 0;
  std::uint64_t config_fingerprint = 0;
  std::uint64_t reserved = 0;

  void write(unsigned char* out) const {
    std::size_t at = 0;
    const auto put = [&](const auto& v) {
      std::memcpy(out + at, &v, sizeof(v));
      at += sizeof(v);
    };
    put(magic);
    put(version);
    put(scalar_bytes);
    put(byte_order);
    put(payload_bytes);
    put(crc32);
    put(config_fingerprint);
    put(reserved);
  }
  void read(const unsigned char* in) {
    std::size_t at = 0;
    const auto get = [&](auto& v) {
      std::memcpy(&v, in + at, sizeof(v));
      at += sizeof(v);
    };
    get(magic);
    get(version);
    get(scalar_bytes);
    get(byte_order);
    get(payload_bytes);
    get(crc32);
    get(config_fingerprint);
    get(reserved);
  }
};
static_assert(4 + 2 + 1 + 1 + 4 + 4 + 8 + 8 == snapshot_format::kHeaderBytes,
              "snapshot header is 32 bytes");

}  // namespace chutedyn

#endif  // CHUTEDYN_SNAPSHOT_HPP
