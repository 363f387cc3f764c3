#include "controller/broyden_jacobian.h"

#include <random>

#include <gtest/gtest.h>

namespace femservo::control {
namespace {

TEST(BroydenJacobian, ConvergesToTheTrueJacobianUnderExcitation) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd J_true(3, 6);
  for (int i = 0; i < J_true.size(); ++i) J_true(i) = n(rng);
  BroydenJacobian b(0.5, 1e-6);
  b.Reset(Eigen::MatrixXd::Zero(3, 6));
  const double e0 = J_true.norm();
  for (int k = 0; k < 400; ++k) {
    Eigen::VectorXd dr(6);
    for (int i = 0; i < 6; ++i) dr(i) = 1e-3 * n(rng);
    ASSERT_TRUE(b.Update(J_true * dr, dr));
  }
  EXPECT_LT((b.J() - J_true).norm(), 1e-3 * e0);
}

TEST(BroydenJacobian, SkipsTinyOrBadUpdates) {
  BroydenJacobian b(0.1, 1e-4);
  b.Reset(Eigen::MatrixXd::Identity(3, 6));
  EXPECT_FALSE(b.Update(Eigen::Vector3d(1, 0, 0), Eigen::VectorXd::Constant(6, 1e-6)));
  Eigen::VectorXd dr = Eigen::VectorXd::Constant(6, 0.01);
  dr(2) = std::nan("");
  EXPECT_FALSE(b.Update(Eigen::Vector3d(1, 0, 0), dr));
  EXPECT_FALSE(b.Update(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Constant(6, 0.01)));
  EXPECT_EQ(b.J(), Eigen::MatrixXd::Identity(3, 6));
  EXPECT_THROW(b.Reset(Eigen::MatrixXd::Identity(4, 6)), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::control
