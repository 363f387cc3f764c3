#pragma once
/// @file
/// The wire layout of femservo's LCM types, generated from lcmtypes/*.lcm by
/// lcmtypes/tools/lcm_schema_gen.py, and a walker over encoded messages.
///
/// Why: lcm-gen's decoders resize each array to the length read from the wire
/// before checking that the bytes are there, so one hostile length field makes
/// a receiver allocate gigabytes. CheckEncoded() walks a buffer and checks every
/// length against the bytes left, allocating nothing, before the generated
/// decoder runs. The same walk prints any message field by field (femservo dump).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace femservo::wire {

enum class Kind { kInt8, kBool, kInt16, kInt32, kInt64, kFloat, kDouble, kString, kStruct };

/// One array dimension: a fixed size, or the name of an integer field before it.
struct Dim {
  int fixed;              ///< >= 0: fixed size; -1: variable, see `length_field`
  std::string length_field;
};

struct Field {
  std::string name;
  Kind kind;
  std::string struct_type;  ///< type name when kind == kStruct
  std::vector<Dim> dims;    ///< empty for a scalar
};

struct TypeSchema {
  std::string name;         ///< e.g. "heartbeat_t"
  uint64_t fingerprint;     ///< the 8-byte hash that starts an encoded message
  std::vector<Field> fields;
};

/// Every femservo type (generated table).
const std::vector<TypeSchema>& AllTypes();

/// The type with this name or fingerprint; nullptr when unknown.
const TypeSchema* FindType(const std::string& name);
const TypeSchema* FindTypeByFingerprint(uint64_t fingerprint);

/// Reads the big-endian fingerprint at the start of an encoded message.
std::optional<uint64_t> ReadFingerprint(const void* data, size_t size);

/// A value met by the walk: `path` like "header.seq" or "xyz[12]".
struct WalkValue {
  std::string path;
  Kind kind;
  int64_t i = 0;      ///< integer kinds and bool
  double d = 0.0;     ///< float and double
  std::string s;      ///< string
};

/// Called for each leaf value; return false to stop visiting (the walk still
/// checks the whole buffer). `array_index` is the flat index inside its array
/// (-1 for scalars), `array_size` the flat array size.
using WalkVisitor = std::function<bool(const WalkValue&, int64_t array_index, int64_t array_size)>;

/// Checks that `data` is a complete message of `type`: the fingerprint matches,
/// every length is non-negative and fits in the bytes left, strings are
/// NUL-terminated, no byte is left over, and (when `require_finite`) every
/// float and double is finite. Returns the error, or nullopt. Allocates
/// nothing proportional to the lengths read.
std::optional<std::string> CheckEncoded(const TypeSchema& type, const void* data, size_t size,
                                        bool require_finite = true);

/// The same check, calling `visitor` for every leaf value in order (slow: for
/// tools such as femservo dump, not for receivers).
std::optional<std::string> WalkEncoded(const TypeSchema& type, const void* data, size_t size,
                                       const WalkVisitor& visitor);

}  // namespace femservo::wire
