#pragma once
// Internal to the C3D reader and writer: bounds-checked access to the bytes of a file in one of
// the three C3D processor formats, and the parameter-section codec.

#include <cstdint>
#include <cstring>
#include <map>
#include <string>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/c3d.hpp"

namespace fetrans::c3d_detail {

/// The processor type byte of the parameter section, minus 83.
enum class Processor { Intel = 1, Dec = 2, Mips = 3 };

inline std::uint16_t load_le16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint16_t load_be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}
inline std::uint32_t load_le32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}
inline std::uint32_t load_be32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}
inline float bits_to_float(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
inline std::uint32_t float_to_bits(float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}
inline void store_le16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void store_le32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
  p[2] = static_cast<std::uint8_t>(v >> 16);
  p[3] = static_cast<std::uint8_t>(v >> 24);
}

/// Decoders for one processor type, usable in tight loops (no bounds checks).
template <Processor P>
struct Decode {
  static std::int16_t i16(const std::uint8_t* p) {
    return static_cast<std::int16_t>(P == Processor::Mips ? load_be16(p) : load_le16(p));
  }
  static float f32(const std::uint8_t* p) {
    if constexpr (P == Processor::Intel) {
      return bits_to_float(load_le32(p));
    } else if constexpr (P == Processor::Mips) {
      return bits_to_float(load_be32(p));
    } else {
      // DEC (VAX F) float: the two 16-bit halves swapped relative to IEEE, exponent bias 128 and
      // a 0.1f mantissa, hence the division by 4. An exponent of 0 is zero.
      const std::uint32_t swapped = std::uint32_t(load_le16(p + 2)) | (std::uint32_t(load_le16(p)) << 16);
      if ((swapped & 0x7f800000u) == 0) return 0.0f;
      return bits_to_float(swapped) / 4.0f;
    }
  }
};

/// The bytes of one file with bounds-checked reads that throw ParseError naming the file and
/// the byte offset.
class Bytes {
 public:
  Bytes(const std::string& path, const unsigned char* data, std::size_t size)
      : path_(path), p_(data), n_(size) {}

  const std::string& path() const { return path_; }
  std::int64_t size() const { return static_cast<std::int64_t>(n_); }
  const std::uint8_t* at(std::int64_t offset) const { return p_ + offset; }
  Processor processor = Processor::Intel;

  /// Throws unless [offset, offset + length) lies inside the file.
  void need(std::int64_t offset, std::int64_t length, const char* what) const {
    if (offset < 0 || length < 0 || offset > size() || length > size() - offset)
      throw ParseError(path_, ParseError::ByteOffset{offset < 0 ? 0 : offset},
                       std::string("expected ") + what + " (" + std::to_string(length) +
                           " bytes) but the file ends at byte " + std::to_string(size()));
  }
  std::uint8_t u8(std::int64_t offset, const char* what) const {
    need(offset, 1, what);
    return p_[offset];
  }
  std::int8_t i8(std::int64_t offset, const char* what) const {
    return static_cast<std::int8_t>(u8(offset, what));
  }
  std::int16_t i16(std::int64_t offset, const char* what) const {
    need(offset, 2, what);
    return processor == Processor::Mips ? Decode<Processor::Mips>::i16(p_ + offset)
                                        : Decode<Processor::Intel>::i16(p_ + offset);
  }
  std::uint16_t u16(std::int64_t offset, const char* what) const {
    return static_cast<std::uint16_t>(i16(offset, what));
  }
  float f32(std::int64_t offset, const char* what) const {
    need(offset, 4, what);
    switch (processor) {
      case Processor::Intel: return Decode<Processor::Intel>::f32(p_ + offset);
      case Processor::Dec: return Decode<Processor::Dec>::f32(p_ + offset);
      case Processor::Mips: return Decode<Processor::Mips>::f32(p_ + offset);
    }
    return 0.0f;
  }

 private:
  std::string path_;
  const std::uint8_t* p_;
  std::size_t n_;
};

/// Byte offsets of each parameter's data ("GROUP:NAME", upper case), for error messages.
using ParameterOffsets = std::map<std::string, std::int64_t>;

/// Parses the parameter records from `offset` (just after the 4-byte section header).
C3dParameters parse_parameters(const Bytes& bytes, std::int64_t offset, ParameterOffsets& offsets);

/// Encodes the parameter section (4-byte header included), padded to whole 512-byte blocks.
std::string encode_parameters(const C3dParameters& parameters);

/// "GROUP:NAME" in upper case.
std::string key_of(const std::string& group, const std::string& name);

}  // namespace fetrans::c3d_detail
