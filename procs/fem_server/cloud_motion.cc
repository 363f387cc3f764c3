#include "procs/fem_server/cloud_motion.h"

namespace femservo {

void MoveCloudWithGripper(const CloudSample& cloud, const PoseHistory& history, const Eigen::Isometry3d& X_CG_now,
                          CloudSample* out) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (const std::optional<Eigen::Isometry3d> then = history.At(cloud.utime)) motion = X_CG_now * then->inverse();
  const Eigen::Isometry3f m = motion.cast<float>();
  out->p_CY.resize(3, cloud.p_CY.cols());
  out->p_CY.noalias() = m.linear() * cloud.p_CY;
  out->p_CY.colwise() += m.translation();
  out->seq = cloud.seq;
  out->utime = cloud.utime;
  out->received = cloud.received;
}

}  // namespace femservo
