// The step without Jacobians (Simulate) and the reuse of an element pass at
// an unchanged state give what the full path gives.
#include <gtest/gtest.h>

#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

double RelErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

Vector6d Twist() {
  Vector6d twist;
  twist << 0.1, -0.05, 0.02, 0.5, 0.3, -0.4;
  return twist;
}

TEST(FemStep, SimulateMovesTheObjectAsStepDoes) {
  const FemModel model = test::MakeBar({3, 4, 8}, Eigen::Vector3d(0.03, 0.04, 0.08), test::FoamParams(), 6);
  FemData full(model), sim(model);
  const double h = model.params().time_step;
  for (int k = 0; k < 30; ++k) {
    ASSERT_TRUE(Step(model, IntegrateTwist(full.X_WG, Twist(), h), &full));
    ASSERT_TRUE(Simulate(model, IntegrateTwist(sim.X_WG, Twist(), h), &sim));
    EXPECT_FALSE(sim.jacobians);
  }
  const Eigen::Matrix3Xd moved = full.x - model.mesh().nodes;
  EXPECT_GT(moved.norm(), 1e-3);  // it did move
  EXPECT_LT((full.x - sim.x).norm(), 1e-10 * moved.norm());
  EXPECT_LT(RelErr(sim.v, full.v), 1e-9);
}

TEST(FemStep, ASecondLinearizationAtOneStateReusesTheElementPass) {
  const FemModel model = test::MakeBar({3, 4, 8}, Eigen::Vector3d(0.03, 0.04, 0.08), test::FoamParams(), 6);
  FemData data(model);
  test::Shake(model, &data, 8, Twist());
  const int feature = model.partition().feature[0];
  // An observer's step: springs on a node.
  data.f_ext.col(feature) = Eigen::Vector3d(0.01, -0.02, 0.005);
  data.k_ext.middleCols<3>(3 * feature) = 30.0 * Eigen::Matrix3d::Identity();
  ASSERT_TRUE(Linearize(model, &data, AdvanceOnly()));
  EXPECT_FALSE(data.jacobians);
  // The object alone at the same state: the element pass is not redone ...
  data.f_ext.setZero();
  data.k_ext.setZero();
  EXPECT_FALSE(EvaluateElasticForcesIfMoved(model, &data));
  ASSERT_TRUE(Linearize(model, &data, true));
  // ... and gives what a workspace that never saw the springs gives.
  FemData fresh(model);
  fresh.x = data.x;
  fresh.v = data.v;
  fresh.X_WG = data.X_WG;
  fresh.p_GP = data.p_GP;
  ASSERT_TRUE(Linearize(model, &fresh, true));
  EXPECT_LT(RelErr(data.J_D, fresh.J_D), 1e-13);
  EXPECT_LT(RelErr(data.gamma, fresh.gamma), 1e-13);
  EXPECT_LT(RelErr(data.J_S, fresh.J_S), 1e-13);
  // A moved state is evaluated again.
  ASSERT_TRUE(Advance(model, IntegrateTwist(data.X_WG, Twist(), model.params().time_step), &data));
  EXPECT_TRUE(EvaluateElasticForcesIfMoved(model, &data));
  data.x(0, 0) += 1e-9;
  EXPECT_TRUE(EvaluateElasticForcesIfMoved(model, &data));
}

}  // namespace
}  // namespace femservo::fem
