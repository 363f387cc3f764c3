#pragma once
/// @file
/// Hostile payloads for one channel, made from a valid encoding of its type:
/// random bytes, truncated copies, copies with a length field (an array's or
/// a string's) that does not fit, a corrupted fingerprint, and valid messages
/// of another type. None of them is a valid message of the channel's type.

#include <cstdint>
#include <random>
#include <vector>

#include "procs/runtime/wire_schema.h"

namespace femservo::testing {

class HostileBytes {
 public:
  /// `valid`: an encoded message of `type`; `other`: one of another type.
  /// Throws std::invalid_argument if `valid` does not pass the wire check.
  HostileBytes(const wire::TypeSchema& type, std::vector<uint8_t> valid, std::vector<uint8_t> other, uint32_t seed);

  /// The next payload, cycling through the five kinds.
  const std::vector<uint8_t>& Next();

  /// Offsets of the length fields (array lengths and string lengths) in `valid`.
  const std::vector<size_t>& length_offsets() const { return length_offsets_; }

 private:
  std::vector<uint8_t> valid_;
  std::vector<uint8_t> other_;
  std::vector<size_t> length_offsets_;  // each a 4-byte big-endian int32
  std::mt19937 rng_;
  std::vector<uint8_t> out_;
  int kind_ = 0;
};

}  // namespace femservo::testing
