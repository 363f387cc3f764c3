#include "controller/feasibility.h"

#include <gtest/gtest.h>

namespace femservo::control {
namespace {

TEST(Feasibility, ReachableTargetHasNoResidual) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 6);
  J.leftCols(3).setIdentity();
  const Feasibility f = CheckFeasibility(J, Eigen::Vector3d(0.02, 0.0, -0.01));
  EXPECT_TRUE(f.feasible);
  EXPECT_FALSE(f.warning);
  EXPECT_LT(f.predicted_residual, 1e-12);
  EXPECT_NEAR(f.translation, std::sqrt(0.0005), 1e-12);
}

TEST(Feasibility, UnreachableDirectionIsRefused) {
  // Features that cannot move along z (e.g. pinned): a z error cannot be fixed.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 6);
  J(0, 0) = 1;
  J(1, 1) = 1;
  const Feasibility f = CheckFeasibility(J, Eigen::Vector3d(0.0, 0.0, 0.05));
  EXPECT_FALSE(f.feasible);
  EXPECT_NEAR(f.predicted_residual, 0.05, 1e-12);
  EXPECT_NE(f.message.find("predicted residual 50.0 mm"), std::string::npos) << f.message;
  const Feasibility w = CheckFeasibility(J, Eigen::Vector3d(0.0, 0.0, 0.01));
  EXPECT_TRUE(w.feasible);
  EXPECT_TRUE(w.warning);
}

TEST(Feasibility, TooLargeAMotionIsRefused) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 6);
  J.leftCols(3).setIdentity();
  const Feasibility f = CheckFeasibility(J, Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.message.find("500 mm"), std::string::npos) << f.message;
}

}  // namespace
}  // namespace femservo::control
