#include "robot_bridge/differential_ik.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace femservo {
namespace bridge {
namespace {

Vector7d Ready() {
  return (Vector7d() << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4).finished();
}

class DifferentialIkTest : public ::testing::Test {
 protected:
  JointLimits limits_ = JointLimits::FromMargins(LimitMargins{});
  DifferentialIk dik_{limits_, DifferentialIkConfig{}};
  PandaKinematics kin_;
};

TEST_F(DifferentialIkTest, ExactAwayFromSingularities) {
  Eigen::Isometry3d X;
  Matrix67d J;
  kin_.CalcPoseAndJacobian(Ready(), &X, &J);
  Vector6d V;
  V << 0.1, -0.05, 0.02, 0.3, -0.2, 0.1;
  const DikSolution sol = dik_.Solve(Ready(), J, V, false);
  EXPECT_GT(sol.manipulability, 0.02);
  EXPECT_EQ(sol.damping, 0.0);
  EXPECT_LT((J * sol.dq_task - V).norm(), 1e-9);
  EXPECT_EQ(sol.dq_null.norm(), 0.0);
}

TEST_F(DifferentialIkTest, DampingGrowsNearSingularity) {
  // Elbow stretched (q4 -> 0) and wrist aligned (q6 -> 0): singular.
  Vector7d q = Vector7d::Zero();
  q(3) = -0.07;
  q(5) = 0.0;
  Eigen::Isometry3d X;
  Matrix67d J;
  kin_.CalcPoseAndJacobian(q, &X, &J);
  Vector6d V;
  V << 0.0, 0.0, 0.1, 0, 0, 0;  // up along the stretched arm: unreachable
  const DikSolution sol = dik_.Solve(q, J, V, false);
  EXPECT_LT(sol.manipulability, 0.02);
  EXPECT_GT(sol.damping, 0.0);
  EXPECT_TRUE(sol.dq_task.allFinite());
  EXPECT_LT(sol.dq_task.norm(), 5.0);  // bounded, unlike the plain pseudo-inverse
  // Damping is a decreasing function of the manipulability, 0 above w0.
  std::vector<std::pair<double, double>> w_and_damping;
  for (double q4 : {-1.5, -1.0, -0.5, -0.3, -0.2, -0.1, -0.07}) {
    q(3) = q4;
    kin_.CalcPoseAndJacobian(q, &X, &J);
    const DikSolution s = dik_.Solve(q, J, V, false);
    w_and_damping.emplace_back(s.manipulability, s.damping);
    if (s.manipulability >= 0.02) {
      EXPECT_EQ(s.damping, 0.0);
    }
  }
  std::sort(w_and_damping.begin(), w_and_damping.end());
  for (size_t k = 1; k < w_and_damping.size(); ++k) {
    EXPECT_LE(w_and_damping[k].second, w_and_damping[k - 1].second);
  }
}

TEST_F(DifferentialIkTest, NullSpacePushesAwayFromLimitsWithoutMovingG) {
  Vector7d q = Ready();
  q(0) = limits_.q_hi(0) - 0.1;  // joint 1 near its upper limit
  Eigen::Isometry3d X;
  Matrix67d J;
  kin_.CalcPoseAndJacobian(q, &X, &J);
  const DikSolution sol = dik_.Solve(q, J, Vector6d::Zero(), true);
  EXPECT_LT(sol.dq_null(0), -1e-3);
  EXPECT_LT((J * sol.dq_null).norm(), 1e-9);
  // Mid-range: nothing to avoid.
  kin_.CalcPoseAndJacobian(Ready(), &X, &J);
  EXPECT_EQ(dik_.Solve(Ready(), J, Vector6d::Zero(), true).dq_null.norm(), 0.0);
}

TEST_F(DifferentialIkTest, RejectsBadConfig) {
  DifferentialIkConfig config;
  config.damping_max = -1.0;
  EXPECT_THROW(DifferentialIk(limits_, config), std::invalid_argument);
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
