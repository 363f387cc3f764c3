#pragma once
/// @file
/// The replay guard of signed operator commands (ARM, TASK): a command is
/// taken only when its stamp is within `max_age` of the receiver's wall clock
/// and newer than the last one taken. With the mac over the stamp, a
/// recorded command is refused once it is `max_age` old, and at once if a
/// newer one has been taken since.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace femservo {

class FreshnessGuard {
 public:
  explicit FreshnessGuard(double max_age) : max_age_(max_age) {}

  /// Why a command stamped `utime` (us) is not fresh at `now_utime`, or nullopt.
  std::optional<std::string> Check(int64_t utime, int64_t now_utime) const {
    const double age = 1e-6 * static_cast<double>(now_utime - utime);
    if (!(std::abs(age) <= max_age_)) {
      char text[160];
      std::snprintf(text, sizeof(text),
                    "dated %.3f s %s this host's clock (allowed: %.1f s; a replay, or hosts whose clocks are not "
                    "synchronised)",
                    std::abs(age), age >= 0.0 ? "behind" : "ahead of", max_age_);
      return std::string(text);
    }
    if (utime <= last_utime_) return std::string("not newer than the last one taken (a replay)");
    return std::nullopt;
  }
  /// Records a command taken.
  void Accept(int64_t utime) { last_utime_ = utime; }

 private:
  double max_age_;
  int64_t last_utime_ = 0;
};

}  // namespace femservo
