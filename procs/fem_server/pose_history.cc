#include "procs/fem_server/pose_history.h"

#include <algorithm>

namespace femservo {

PoseHistory::PoseHistory(size_t capacity) : ring_(std::max<size_t>(2, capacity)) {}

void PoseHistory::Add(int64_t utime, const Eigen::Isometry3d& X_CG) {
  if (count_ > 0 && utime < Get(count_ - 1).utime) return;
  const Sample s{utime, X_CG.translation(), Eigen::Quaterniond(X_CG.linear())};
  if (count_ < ring_.size()) {
    ring_[(start_ + count_) % ring_.size()] = s;
    ++count_;
  } else {
    ring_[start_] = s;
    start_ = (start_ + 1) % ring_.size();
  }
}

std::optional<Eigen::Isometry3d> PoseHistory::At(int64_t utime) const {
  if (count_ == 0 || utime < Get(0).utime || utime > Get(count_ - 1).utime) return std::nullopt;
  // Binary search for the first sample at or after utime.
  size_t lo = 0, hi = count_ - 1;
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (Get(mid).utime < utime) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  const Sample& b = Get(lo);
  const Sample& a = lo > 0 ? Get(lo - 1) : b;
  const double span = static_cast<double>(b.utime - a.utime);
  const double s = span > 0 ? static_cast<double>(utime - a.utime) / span : 1.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1 - s) * a.p + s * b.p;
  X.linear() = a.q.slerp(s, b.q).toRotationMatrix();
  return X;
}

}  // namespace femservo
