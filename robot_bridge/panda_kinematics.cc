#include "robot_bridge/panda_kinematics.h"

#include <cmath>

namespace femservo {
namespace bridge {
namespace {

// Franka's published modified-DH parameters (a, d, alpha) of joints 1..7.
constexpr double kA[7] = {0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088};
constexpr double kD[7] = {0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};
constexpr double kAlpha[7] = {0.0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
constexpr double kFlangeD = 0.107;
constexpr double kHandZ = 0.1034;

}  // namespace

Eigen::Isometry3d ModifiedDhTransform(double a, double d, double alpha, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << ct, -st, 0.0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca;
  X.linear() = R;
  X.translation() << a, -d * sa, d * ca;
  return X;
}

Eigen::Isometry3d PandaKinematics::X_FE() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.0, 0.0, kHandZ;
  X.linear() = Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

PandaKinematics::PandaKinematics(const Eigen::Isometry3d& X_EG) : X_FG_(X_FE() * X_EG) {}

Eigen::Isometry3d PandaKinematics::CalcJointFrames(const Eigen::Ref<const Vector7d>& q,
                                                   Eigen::Isometry3d X_BJ[7]) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    X = X * ModifiedDhTransform(kA[i], kD[i], kAlpha[i], q(i));
    X_BJ[i] = X;
  }
  Eigen::Isometry3d X_J7F = Eigen::Isometry3d::Identity();
  X_J7F.translation() << 0.0, 0.0, kFlangeD;
  return X * X_J7F;
}

Eigen::Isometry3d PandaKinematics::CalcX_BF(const Eigen::Ref<const Vector7d>& q) const {
  Eigen::Isometry3d X_BJ[7];
  return CalcJointFrames(q, X_BJ);
}

Eigen::Isometry3d PandaKinematics::CalcX_BG(const Eigen::Ref<const Vector7d>& q) const {
  return CalcX_BF(q) * X_FG_;
}

void PandaKinematics::CalcPoseAndJacobian(const Eigen::Ref<const Vector7d>& q,
                                          Eigen::Isometry3d* X_BG, Matrix67d* J_BG_B) const {
  Eigen::Isometry3d X_BJ[7];
  *X_BG = CalcJointFrames(q, X_BJ) * X_FG_;
  const Eigen::Vector3d p_BG = X_BG->translation();
  for (int i = 0; i < 7; ++i) {
    // Joint i turns about z of its own frame (the Rz(theta) of its DH row).
    const Eigen::Vector3d z_B = X_BJ[i].linear().col(2);
    const Eigen::Vector3d p_JG_B = p_BG - X_BJ[i].translation();
    J_BG_B->block<3, 1>(0, i) = z_B.cross(p_JG_B);
    J_BG_B->block<3, 1>(3, i) = z_B;
  }
}

}  // namespace bridge
}  // namespace femservo
