#include "procs/runtime/wire_schema.h"

#include <cmath>
#include <cstring>
#include <map>

namespace femservo::wire {
namespace {

size_t PrimitiveSize(Kind kind) {
  switch (kind) {
    case Kind::kInt8:
    case Kind::kBool: return 1;
    case Kind::kInt16: return 2;
    case Kind::kInt32:
    case Kind::kFloat: return 4;
    case Kind::kInt64:
    case Kind::kDouble: return 8;
    default: return 0;
  }
}

uint64_t ReadBigEndian(const uint8_t* p, size_t n) {
  uint64_t v = 0;
  for (size_t i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

class Walker {
 public:
  Walker(const uint8_t* data, size_t size, const WalkVisitor& visitor, bool require_finite)
      : data_(data), size_(size), visitor_(visitor), require_finite_(require_finite) {}

  std::optional<std::string> Struct(const TypeSchema& type, const std::string& prefix, int depth) {
    if (depth > 8) return "types nested too deeply";
    std::map<std::string, int64_t> ints;  // integer fields of this struct, for lengths
    for (const Field& f : type.fields) {
      int64_t count = 1;
      for (const Dim& d : f.dims) {
        int64_t n = d.fixed;
        if (n < 0) {
          auto it = ints.find(d.length_field);
          if (it == ints.end()) return "length field '" + d.length_field + "' of " + f.name + " not found";
          n = it->second;
        }
        if (n < 0) return prefix + f.name + ": negative length " + std::to_string(n);
        if (n > static_cast<int64_t>(size_)) {
          return prefix + f.name + ": length " + std::to_string(n) + " exceeds the " +
                 std::to_string(size_) + "-byte message";
        }
        count *= n;
        if (count > static_cast<int64_t>(size_) * 8 + 8) {
          return prefix + f.name + ": array of " + std::to_string(count) + " elements exceeds the message";
        }
      }
      const std::string path = prefix + f.name;
      if (f.kind == Kind::kStruct) {
        const TypeSchema* sub = FindType(f.struct_type);
        if (sub == nullptr) return "unknown nested type " + f.struct_type;
        for (int64_t k = 0; k < count; ++k) {
          const std::string p = f.dims.empty() ? path + "." : path + "[" + std::to_string(k) + "].";
          if (auto err = Struct(*sub, p, depth + 1)) return err;
        }
        continue;
      }
      if (f.kind != Kind::kString) {
        const size_t bytes = PrimitiveSize(f.kind) * static_cast<size_t>(count);
        if (bytes > size_ - pos_) {
          return path + ": needs " + std::to_string(bytes) + " bytes, " + std::to_string(size_ - pos_) + " left";
        }
        if (!visitor_ && !f.dims.empty()) {
          // Fast path for receivers: bulk-skip arrays, checking floats when asked.
          if (require_finite_ && (f.kind == Kind::kFloat || f.kind == Kind::kDouble)) {
            for (int64_t k = 0; k < count; ++k) {
              WalkValue v;
              Leaf(f.kind, path, &v);
              if (!std::isfinite(v.d)) return path + "[" + std::to_string(k) + "] is not finite";
            }
          } else {
            pos_ += bytes;
          }
          continue;
        }
      }
      for (int64_t k = 0; k < count; ++k) {
        WalkValue v;
        v.kind = f.kind;
        if (auto err = Leaf(f.kind, path, &v)) return err;
        if (require_finite_ && (f.kind == Kind::kFloat || f.kind == Kind::kDouble) && !std::isfinite(v.d)) {
          return f.dims.empty() ? path + " is not finite" : path + "[" + std::to_string(k) + "] is not finite";
        }
        if (f.dims.empty() && (f.kind == Kind::kInt8 || f.kind == Kind::kInt16 ||
                               f.kind == Kind::kInt32 || f.kind == Kind::kInt64)) {
          ints[f.name] = v.i;
        }
        if (visitor_ && visiting_) {
          v.path = f.dims.empty() ? path : path + "[" + std::to_string(k) + "]";
          visiting_ = visitor_(v, f.dims.empty() ? -1 : k, f.dims.empty() ? 1 : count);
        }
      }
    }
    return std::nullopt;
  }

  size_t pos() const { return pos_; }
  void Skip(size_t n) { pos_ += n; }

 private:
  std::optional<std::string> Leaf(Kind kind, const std::string& path, WalkValue* v) {
    if (kind == Kind::kString) {
      if (size_ - pos_ < 4) return path + ": truncated string length";
      const int64_t len = static_cast<int32_t>(ReadBigEndian(data_ + pos_, 4));
      pos_ += 4;
      if (len < 1 || static_cast<size_t>(len) > size_ - pos_) {
        return path + ": string length " + std::to_string(len) + " invalid (" + std::to_string(size_ - pos_) + " bytes left)";
      }
      if (data_[pos_ + len - 1] != 0) return path + ": string not NUL-terminated";
      if (visitor_ && visiting_) v->s.assign(reinterpret_cast<const char*>(data_ + pos_), len - 1);
      pos_ += len;
      return std::nullopt;
    }
    const size_t n = PrimitiveSize(kind);
    if (size_ - pos_ < n) return path + ": truncated";
    const uint64_t raw = ReadBigEndian(data_ + pos_, n);
    pos_ += n;
    switch (kind) {
      case Kind::kInt8: v->i = static_cast<int8_t>(raw); break;
      case Kind::kBool: v->i = raw != 0; break;
      case Kind::kInt16: v->i = static_cast<int16_t>(raw); break;
      case Kind::kInt32: v->i = static_cast<int32_t>(raw); break;
      case Kind::kInt64: v->i = static_cast<int64_t>(raw); break;
      case Kind::kFloat: {
        const uint32_t r32 = static_cast<uint32_t>(raw);
        float f;
        std::memcpy(&f, &r32, 4);
        v->d = f;
        break;
      }
      case Kind::kDouble: std::memcpy(&v->d, &raw, 8); break;
      default: break;
    }
    return std::nullopt;
  }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  const WalkVisitor& visitor_;
  bool require_finite_;
  bool visiting_ = true;
};

}  // namespace

const TypeSchema* FindType(const std::string& name) {
  for (const TypeSchema& t : AllTypes()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const TypeSchema* FindTypeByFingerprint(uint64_t fingerprint) {
  for (const TypeSchema& t : AllTypes()) {
    if (t.fingerprint == fingerprint) return &t;
  }
  return nullptr;
}

std::optional<uint64_t> ReadFingerprint(const void* data, size_t size) {
  if (data == nullptr || size < 8) return std::nullopt;
  return ReadBigEndian(static_cast<const uint8_t*>(data), 8);
}

namespace {
std::optional<std::string> Check(const TypeSchema& type, const void* data, size_t size,
                                 const WalkVisitor& visitor, bool require_finite) {
  const std::optional<uint64_t> fp = ReadFingerprint(data, size);
  if (!fp) return "message of " + std::to_string(size) + " bytes is shorter than a fingerprint";
  if (*fp != type.fingerprint) return "fingerprint mismatch: not a " + type.name;
  Walker walker(static_cast<const uint8_t*>(data), size, visitor, require_finite);
  walker.Skip(8);
  if (auto err = walker.Struct(type, "", 0)) return err;
  if (walker.pos() != size) {
    return std::to_string(size - walker.pos()) + " bytes after the end of the " + type.name;
  }
  return std::nullopt;
}
}  // namespace

std::optional<std::string> CheckEncoded(const TypeSchema& type, const void* data, size_t size,
                                        bool require_finite) {
  return Check(type, data, size, nullptr, require_finite);
}

std::optional<std::string> WalkEncoded(const TypeSchema& type, const void* data, size_t size,
                                       const WalkVisitor& visitor) {
  return Check(type, data, size, visitor, false);
}

}  // namespace femservo::wire
