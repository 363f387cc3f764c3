#include "controller/damped_pseudo_inverse.h"

#include <random>

#include <gtest/gtest.h>

namespace femservo::control {
namespace {

TEST(DampedPseudoInverse, EqualsMoorePenroseWhenWellConditioned) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd A(6, 6);
  for (int i = 0; i < A.size(); ++i) A(i) = n(rng);
  const PseudoInverse p = DampedPseudoInverse(A, 1e-6, 1e-2);
  EXPECT_EQ(p.damping, 0.0);
  EXPECT_LT((p.inverse * A - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-10);
  Eigen::MatrixXd B = A.topRows(3);  // 3 x 6: right inverse
  const PseudoInverse q = DampedPseudoInverse(B, 0.0, 0.0);
  EXPECT_LT((B * q.inverse - Eigen::Matrix3d::Identity()).norm(), 1e-10);
  EXPECT_EQ(q.singular_values.size(), 3);
}

TEST(DampedPseudoInverse, BoundedAtRankLoss) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 6);
  A(2, 2) = 1e-9;
  const PseudoInverse p = DampedPseudoInverse(A, 1e-2, 0.1);
  EXPECT_GT(p.damping, 0.09);
  // |A^+| <= 1 / (2 mu) for the damped direction.
  EXPECT_LT(p.inverse.norm(), 1.0 / (2 * 0.09) + 2.0);
  EXPECT_GT(p.condition_number, 1e8);
}

TEST(DampedPseudoInverse, SolverDoesNotReallocateForTheSameSize) {
  DampedPseudoInverseSolver solver(1e-3, 1e-2);
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(6, 6);
  solver.Compute(A);
  const double* data = solver.result().inverse.data();
  A = Eigen::MatrixXd::Random(6, 6);
  solver.Compute(A);
  EXPECT_EQ(solver.result().inverse.data(), data);
}

TEST(DampedPseudoInverse, RejectsBadInput) {
  EXPECT_THROW(DampedPseudoInverse(Eigen::MatrixXd(0, 0), 0, 0), std::invalid_argument);
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  A(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(DampedPseudoInverse(A, 0, 0), std::invalid_argument);
  EXPECT_THROW(DampedPseudoInverse(Eigen::MatrixXd::Identity(2, 2), -1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::control
