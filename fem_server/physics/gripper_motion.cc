#include "fem_server/physics/gripper_motion.h"

namespace femservo::fem {

GripperMotion IntegrateTwist(const Eigen::Isometry3d& X_WG, const Eigen::Matrix<double, 6, 1>& V_WG,
                             double h) {
  GripperMotion m;
  m.V_WG = V_WG;
  const Eigen::Vector3d w = V_WG.tail<3>();
  const double angle = h * w.norm();
  const Eigen::Matrix3d dr =
      angle > 0.0 ? Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
  m.X_WG_next.linear() = dr * X_WG.linear();
  m.X_WG_next.translation() = X_WG.translation() + h * V_WG.head<3>();
  return m;
}

Eigen::Matrix<double, 6, 1> TwistBetween(const Eigen::Isometry3d& X_WG0, const Eigen::Isometry3d& X_WG1,
                                         double h) {
  Eigen::Matrix<double, 6, 1> v;
  v.head<3>() = (X_WG1.translation() - X_WG0.translation()) / h;
  const Eigen::AngleAxisd aa(X_WG1.linear() * X_WG0.linear().transpose());
  v.tail<3>() = aa.axis() * (aa.angle() / h);
  return v;
}

}  // namespace femservo::fem
