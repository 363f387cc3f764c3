#include "tests/reliability/hostile_bytes.h"

#include <climits>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

namespace femservo::testing {
namespace {

size_t EncodedSize(const wire::WalkValue& v) {
  switch (v.kind) {
    case wire::Kind::kInt8:
    case wire::Kind::kBool: return 1;
    case wire::Kind::kInt16: return 2;
    case wire::Kind::kInt32:
    case wire::Kind::kFloat: return 4;
    case wire::Kind::kInt64:
    case wire::Kind::kDouble: return 8;
    case wire::Kind::kString: return 4 + v.s.size() + 1;
    default: return 0;
  }
}

void PutInt32(uint8_t* p, int32_t value) {
  const uint32_t u = static_cast<uint32_t>(value);
  p[0] = static_cast<uint8_t>(u >> 24);
  p[1] = static_cast<uint8_t>(u >> 16);
  p[2] = static_cast<uint8_t>(u >> 8);
  p[3] = static_cast<uint8_t>(u);
}

}  // namespace

HostileBytes::HostileBytes(const wire::TypeSchema& type, std::vector<uint8_t> valid, std::vector<uint8_t> other,
                           uint32_t seed)
    : valid_(std::move(valid)), other_(std::move(other)), rng_(seed) {
  std::set<std::string> length_fields;
  for (const wire::Field& f : type.fields) {
    for (const wire::Dim& d : f.dims) {
      if (d.fixed < 0) length_fields.insert(d.length_field);
    }
  }
  // The walk visits leaves in wire order: their offsets follow from their sizes.
  size_t offset = 8;
  const auto err = wire::WalkEncoded(type, valid_.data(), valid_.size(),
                                     [&](const wire::WalkValue& v, int64_t, int64_t) {
                                       const bool int32 = v.kind == wire::Kind::kInt32;
                                       if (v.kind == wire::Kind::kString || (int32 && length_fields.count(v.path) > 0)) {
                                         length_offsets_.push_back(offset);
                                       }
                                       offset += EncodedSize(v);
                                       return true;
                                     });
  if (err || offset != valid_.size()) throw std::invalid_argument("HostileBytes: the valid message is not valid");
  if (length_offsets_.empty()) throw std::invalid_argument("HostileBytes: " + type.name + " has no length field");
}

const std::vector<uint8_t>& HostileBytes::Next() {
  kind_ = (kind_ + 1) % 5;
  switch (kind_) {
    case 0: {  // random bytes, 0 to 2x the valid size
      out_.resize(std::uniform_int_distribution<size_t>(0, 2 * valid_.size())(rng_));
      for (uint8_t& b : out_) b = static_cast<uint8_t>(rng_());
      break;
    }
    case 1: {  // truncated
      out_.assign(valid_.begin(), valid_.begin() + std::uniform_int_distribution<size_t>(0, valid_.size() - 1)(rng_));
      break;
    }
    case 2: {  // a length that does not fit: larger than the whole message, or negative
      out_ = valid_;
      const size_t at = length_offsets_[rng_() % length_offsets_.size()];
      const int32_t lengths[4] = {0x7fffffff, static_cast<int32_t>(valid_.size() + 1), -1, INT32_MIN};
      PutInt32(&out_[at], lengths[rng_() % 4]);
      break;
    }
    case 3: {  // corrupted fingerprint
      out_ = valid_;
      out_[rng_() % 8] ^= static_cast<uint8_t>(1 + rng_() % 255);
      break;
    }
    default: out_ = other_; break;  // another type's message
  }
  return out_;
}

}  // namespace femservo::testing
