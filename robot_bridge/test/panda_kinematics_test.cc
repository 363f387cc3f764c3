#include "robot_bridge/panda_kinematics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace femservo {
namespace bridge {
namespace {

// An independent product of the published DH rows, written out as 4x4
// matrices with no code shared with PandaKinematics.
Eigen::Matrix4d Dh(double a, double d, double alpha, double theta) {
  Eigen::Matrix4d Rx = Eigen::Matrix4d::Identity(), Tx = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d Rz = Eigen::Matrix4d::Identity(), Tz = Eigen::Matrix4d::Identity();
  Rx(1, 1) = std::cos(alpha); Rx(1, 2) = -std::sin(alpha);
  Rx(2, 1) = std::sin(alpha); Rx(2, 2) = std::cos(alpha);
  Tx(0, 3) = a;
  Rz(0, 0) = std::cos(theta); Rz(0, 1) = -std::sin(theta);
  Rz(1, 0) = std::sin(theta); Rz(1, 1) = std::cos(theta);
  Tz(2, 3) = d;
  return Rx * Tx * Rz * Tz;
}

Eigen::Matrix4d ReferenceX_BF(const Vector7d& q) {
  const double pi = M_PI;
  Eigen::Matrix4d X = Dh(0, 0.333, 0, q(0)) * Dh(0, 0, -pi / 2, q(1)) *
                      Dh(0, 0.316, pi / 2, q(2)) * Dh(0.0825, 0, pi / 2, q(3)) *
                      Dh(-0.0825, 0.384, -pi / 2, q(4)) * Dh(0, 0, pi / 2, q(5)) *
                      Dh(0.088, 0, pi / 2, q(6)) * Dh(0, 0.107, 0, 0);
  return X;
}

Vector7d Ready() {
  return (Vector7d() << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4).finished();
}

TEST(PandaKinematics, ReadyPoseMatchesPublishedFlange) {
  const PandaKinematics kin;
  const Eigen::Isometry3d X_BF = kin.CalcX_BF(Ready());
  // Published: the flange is at about (0.307, 0, 0.590) m in the ready
  // pose, pointing down. The full transform is checked to 1e-12 against the
  // written-out DH product below; here against the published figures.
  EXPECT_NEAR(X_BF.translation().x(), 0.307, 1e-3);
  EXPECT_NEAR(X_BF.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(X_BF.translation().z(), 0.590, 1e-3);
  // z_F points down.
  EXPECT_NEAR(X_BF.linear().col(2).z(), -1.0, 1e-12);
  // With the hand: the TCP is 0.1034 m lower; the O_T_EE commonly quoted for
  // this pose with the Franka Hand is (0.306891, 0, 0.486882) m.
  const Eigen::Isometry3d X_BG = kin.CalcX_BG(Ready());
  EXPECT_NEAR(X_BG.translation().z(), X_BF.translation().z() - 0.1034, 1e-12);
  EXPECT_NEAR(X_BG.translation().x(), 0.306891, 1e-5);
  EXPECT_NEAR(X_BG.translation().z(), 0.486882, 1e-5);
  // In the ready pose the hand's x axis is B's x axis (flange x turned by
  // q7 = pi/4, the hand by -pi/4), and its y axis is -y_B.
  EXPECT_NEAR(X_BG.linear()(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(X_BG.linear()(1, 1), -1.0, 1e-12);
}

TEST(PandaKinematics, ZeroPoseClosedForm) {
  // q = 0: x = a4 - a5 + a7 = 0.088; z = 0.333 + 0.316 + 0.384 - 0.107.
  const PandaKinematics kin;
  const Eigen::Isometry3d X_BF = kin.CalcX_BF(Vector7d::Zero());
  EXPECT_NEAR(X_BF.translation().x(), 0.088, 1e-12);
  EXPECT_NEAR(X_BF.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(X_BF.translation().z(), 0.333 + 0.316 + 0.384 - 0.107, 1e-12);
}

TEST(PandaKinematics, MatchesWrittenOutDhProduct) {
  std::srand(7);
  const PandaKinematics kin;
  for (int trial = 0; trial < 200; ++trial) {
    const Vector7d r = Vector7d::Random();
    const Vector7d q = 0.5 * (PandaDatasheet::q_min() + PandaDatasheet::q_max()) +
                       0.5 * r.cwiseProduct(PandaDatasheet::q_max() - PandaDatasheet::q_min());
    const Eigen::Matrix4d ref = ReferenceX_BF(q);
    EXPECT_LT((kin.CalcX_BF(q).matrix() - ref).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(PandaKinematics, GripperOffsetIsApplied) {
  Eigen::Isometry3d X_EG = Eigen::Isometry3d::Identity();
  X_EG.translation() << 0.0, 0.0, 0.05;
  const PandaKinematics kin(X_EG);
  const Eigen::Isometry3d X_BG = kin.CalcX_BG(Ready());
  EXPECT_NEAR(X_BG.translation().z(), 0.590 - 0.1034 - 0.05, 2e-3);
}

TEST(PandaKinematics, JacobianMatchesFiniteDifferences) {
  std::srand(11);
  Eigen::Isometry3d X_EG = Eigen::Isometry3d::Identity();
  X_EG.translation() << 0.01, -0.02, 0.04;
  X_EG.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const PandaKinematics kin(X_EG);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7d q = Ready() + 0.8 * Vector7d::Random();
    Eigen::Isometry3d X_BG;
    Matrix67d J;
    kin.CalcPoseAndJacobian(q, &X_BG, &J);
    for (int i = 0; i < 7; ++i) {
      Vector7d qp = q, qm = q;
      qp(i) += h;
      qm(i) -= h;
      const Eigen::Isometry3d Xp = kin.CalcX_BG(qp), Xm = kin.CalcX_BG(qm);
      const Eigen::Vector3d v_fd = (Xp.translation() - Xm.translation()) / (2 * h);
      // w^ = dR/dq R^T.
      const Eigen::Matrix3d W = (Xp.linear() - Xm.linear()) / (2 * h) * X_BG.linear().transpose();
      const Eigen::Vector3d w_fd(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((J.block<3, 1>(0, i) - v_fd).norm(), 1e-7) << "joint " << i;
      EXPECT_LT((J.block<3, 1>(3, i) - w_fd).norm(), 1e-7) << "joint " << i;
    }
  }
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
