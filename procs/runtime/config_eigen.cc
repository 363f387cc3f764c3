#include "procs/runtime/config_eigen.h"

namespace femservo {

void ReadVector3(ConfigNode& n, const std::string& key, Eigen::Vector3d* v) {
  std::vector<double> values;
  n.Get(key, &values);
  if (values.empty()) return;
  CheckConfig(values.size() == 3, n.KeyPath(key), "needs 3 numbers, got " + std::to_string(values.size()));
  *v = Eigen::Vector3d(values[0], values[1], values[2]);
}

void ReadPose(ConfigNode& n, Eigen::Isometry3d* pose) {
  Eigen::Vector3d t = pose->translation();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  const bool has_rpy = n.Has("rpy");
  ReadVector3(n, "translation", &t);
  ReadVector3(n, "rpy", &rpy);
  pose->translation() = t;
  if (has_rpy) {
    pose->linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
  }
}

Eigen::Isometry3d PoseFromRowMajor(const double m[16]) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) X.matrix()(r, c) = m[4 * r + c];
  }
  return X;
}

void PoseToRowMajor(const Eigen::Isometry3d& X, double m[16]) {
  const Eigen::Matrix4d& M = X.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m[4 * r + c] = M(r, c);
  }
}

}  // namespace femservo
