#pragma once
/// @file
/// The gripper's recent poses by time, to move a cloud from the instant its
/// frame was exposed to the instant of the model step.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

namespace femservo {

/// A ring of (utime, X_CG) samples, oldest overwritten. Not thread-safe.
class PoseHistory {
 public:
  explicit PoseHistory(size_t capacity = 4096);
  /// Adds a sample; samples must come in non-decreasing utime (an older one
  /// is ignored: LCM may reorder, the newest wins).
  void Add(int64_t utime, const Eigen::Isometry3d& X_CG);
  /// The pose at `utime`, interpolated between the two samples around it
  /// (translation linear, rotation slerp); nullopt when utime is outside the
  /// samples held.
  std::optional<Eigen::Isometry3d> At(int64_t utime) const;
  size_t size() const { return count_; }

 private:
  struct Sample {
    int64_t utime;
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
  };
  const Sample& Get(size_t i) const { return ring_[(start_ + i) % ring_.size()]; }  // i = 0: oldest
  std::vector<Sample> ring_;
  size_t start_ = 0;
  size_t count_ = 0;
};

}  // namespace femservo
