// J_S (eq. 11) by CG from the last J_S, preconditioned by A_D's factor,
// against the factor of K, while the model moves and deforms.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <stdexcept>

#include "fem_server/physics/free_system.h"
#include "fem_server/physics/quasi_static_solve.h"
#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

double RelErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

// J_S of the same state by the factor of K (a copy, so the warm data is untouched).
MatrixX6d DirectJS(const FemModel& model, const FemData& data) {
  FemData ref = data;
  LinearizeOptions direct;
  direct.quasi_static = true;
  direct.quasi_static_solve.warm_start = false;
  EXPECT_TRUE(Linearize(model, &ref, direct));
  EXPECT_TRUE(ref.quasi_static);
  EXPECT_EQ(ref.quasi_static_iterations, -1);
  return ref.J_S;
}

Vector6d TwistAt(int k) {
  Vector6d twist;
  twist << 0.1 * std::sin(0.2 * k), -0.05, 0.03 * std::cos(0.3 * k), 0.6 * std::sin(0.1 * k), 0.3, -0.4;
  return twist;
}

TEST(QuasiStaticSolve, WarmStartedCGMatchesTheFactorOfKWhileTheObjectMoves) {
  const FemModel model = test::MakeBar({3, 4, 8}, Eigen::Vector3d(0.03, 0.04, 0.08), test::FoamParams(), 6);
  FemData data(model);
  int by_cg = 0;
  double worst = 0.0;
  const int steps = 60;
  for (int k = 0; k < steps; ++k) {
    // Springs on a few nodes too, as in a tracking step: the preconditioner
    // then includes them, K does not.
    data.k_ext.setZero();
    for (int n = 0; n < model.num_nodes(); n += 7) data.k_ext.middleCols<3>(3 * n) = 20.0 * Eigen::Matrix3d::Identity();
    ASSERT_TRUE(Linearize(model, &data, true));
    ASSERT_TRUE(data.quasi_static);
    if (data.quasi_static_iterations >= 0) ++by_cg;
    worst = std::max(worst, RelErr(data.J_S, DirectJS(model, data)));
    ASSERT_TRUE(Advance(model, IntegrateTwist(data.X_WG, TwistAt(k), model.params().time_step), &data));
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(data.quasi_static_direct, 1) << "only the first J_S needs the factor of K";
  EXPECT_EQ(by_cg, steps - 1);
}

TEST(QuasiStaticSolve, AStartFarFromTheSolutionConvergesOrFallsBack) {
  const FemModel model = test::MakeBar({3, 4, 8}, Eigen::Vector3d(0.03, 0.04, 0.08), test::FoamParams(), 6);
  FemData data(model);
  test::Shake(model, &data, 5, TwistAt(3));
  ASSERT_TRUE(Linearize(model, &data, true));
  // A start that has nothing to do with the solution, but in column 0,
  // which stays exact (at the same state): CG then solves the other five.
  data.js_x.rightCols<5>().setRandom();
  ASSERT_TRUE(Linearize(model, &data, true));
  EXPECT_GE(data.quasi_static_iterations, 1);
  EXPECT_LT(RelErr(data.J_S, DirectJS(model, data)), 1e-5);
  // And all six far off.
  data.js_x.setRandom();
  ASSERT_TRUE(Linearize(model, &data, true));
  EXPECT_LT(RelErr(data.J_S, DirectJS(model, data)), 1e-5);
  // With no CG iterations allowed, every J_S is the factor's.
  LinearizeOptions no_cg;
  no_cg.quasi_static = true;
  no_cg.quasi_static_solve.max_iterations = 0;
  no_cg.quasi_static_solve.tolerance = 1e-300;
  const long direct_before = data.quasi_static_direct;
  ASSERT_TRUE(Linearize(model, &data, no_cg));
  EXPECT_EQ(data.quasi_static_iterations, -1);
  EXPECT_EQ(data.quasi_static_direct, direct_before + 1);
  EXPECT_LT(RelErr(data.J_S, DirectJS(model, data)), 1e-12);
}

TEST(QuasiStaticSolve, FreeStiffnessProductIsTheFreeBlockOfK) {
  const FemModel model = test::MakeBar({2, 2, 4}, Eigen::Vector3d(0.02, 0.02, 0.04), test::FoamParams(), 2);
  FemData data(model);
  test::Shake(model, &data, 4, TwistAt(1));
  ASSERT_TRUE(Linearize(model, &data, false));
  const int n = model.num_free_dofs();
  // Every column count the CG passes (its active columns), and the column
  // blocks of a wider matrix that it passes them as.
  for (int cols = 1; cols <= 7; ++cols) {
    Eigen::MatrixXd x = Eigen::MatrixXd::Random(n, 7), y = Eigen::MatrixXd::Zero(n, 7);
    MultiplyFreeStiffness(model, data.k_values, x.leftCols(cols), y.leftCols(cols));
    // Against MultiplyStiffness on all nodes, with the non-free nodes at zero.
    for (int c = 0; c < 7; ++c) {
      Eigen::Matrix3Xd full = Eigen::Matrix3Xd::Zero(3, model.num_nodes()), out(3, model.num_nodes());
      for (int u = 0; u < model.num_free_nodes(); ++u) full.col(model.free_node(u)) = x.block<3, 1>(3 * u, c);
      MultiplyStiffness(model, data.k_values, full, &out);
      if (c >= cols) out.setZero();  // columns past `cols` untouched
      for (int u = 0; u < model.num_free_nodes(); ++u) {
        EXPECT_LT((out.col(model.free_node(u)) - y.block<3, 1>(3 * u, c)).norm(), 1e-9 * (1.0 + out.norm()))
            << cols << " columns, column " << c;
      }
    }
  }
  Eigen::MatrixXd eight(n, 8), out(n, 8), short_rows(n - 3, 2), out2(n - 3, 2);
  EXPECT_THROW(MultiplyFreeStiffness(model, data.k_values, eight, out), std::invalid_argument);
  EXPECT_THROW(MultiplyFreeStiffness(model, data.k_values, short_rows, out2), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::fem
