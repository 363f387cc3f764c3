#include "fem_server/physics/supernodal_factor.h"

#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "fem_server/physics/dense_reference.h"
#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/front_kernels.h"
#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

// Children whose parent is the next supernode of their lane (their update
// is read where it was made) and the others (it goes through the stack).
std::pair<int, int> InPlaceAndStackedChildren(const SupernodalSymbolic& sym) {
  int in_place = 0, stacked = 0;
  for (int lane : {0, 1, SupernodalSymbolic::kTopLane}) {
    const std::vector<int>& sns = sym.lane_supernodes(lane);
    for (size_t i = 0; i < sns.size(); ++i) {
      if (sym.parent(sns[i]) < 0) continue;
      ++(i + 1 < sns.size() && sns[i + 1] == sym.parent(sns[i]) ? in_place : stacked);
    }
  }
  return {in_place, stacked};
}

// Solves the free block of A_D with the supernodal factor and with a dense
// LLT, for each ordering.
void CheckSolve(Ordering ordering) {
  const FemModel model =
      test::MakeBar({3, 4, 7}, Eigen::Vector3d(0.03, 0.04, 0.07), test::FoamParams(), 4, true, ordering);
  if (ordering != Ordering::kNatural) {  // natural: one chain, every update in place
    const auto [in_place, stacked] = InPlaceAndStackedChildren(model.symbolic());
    EXPECT_GT(in_place, 0);
    EXPECT_GT(stacked, 0);
  }
  FemData data(model);
  Vector6d twist;
  twist << 0.05, -0.02, 0.03, 0.4, -0.3, 0.2;
  test::Shake(model, &data, 5, twist);
  ASSERT_TRUE(Linearize(model, &data));
  const double h = model.params().time_step;
  const Eigen::MatrixXd a = DenseSystemMatrix(model, data, 1.0 + h * model.params().rayleigh_mass,
                                              h * model.params().rayleigh_stiffness + h * h, h * h);
  const int nf = model.num_free_dofs();
  Eigen::MatrixXd a_free(nf, nf);
  for (int u = 0; u < model.num_free_nodes(); ++u) {
    for (int w = 0; w < model.num_free_nodes(); ++w) {
      a_free.block<3, 3>(3 * u, 3 * w) = a.block<3, 3>(3 * model.free_node(u), 3 * model.free_node(w));
    }
  }
  std::srand(7);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(nf, 5);
  Eigen::MatrixXd x = b;
  data.factor_d.Solve(x.data(), nf, 5);
  const Eigen::MatrixXd x_ref = a_free.llt().solve(b);
  EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-12) << "ordering " << static_cast<int>(ordering);
  EXPECT_LT((a_free * x - b).norm() / b.norm(), 1e-12);
}

TEST(SupernodalFactor, SolvesLikeDenseCholeskyWithAmd) { CheckSolve(Ordering::kAmd); }
TEST(SupernodalFactor, SolvesLikeDenseCholeskyWithNestedDissection) { CheckSolve(Ordering::kNestedDissection); }
TEST(SupernodalFactor, SolvesLikeDenseCholeskyWithNaturalOrder) { CheckSolve(Ordering::kNatural); }

TEST(SupernodalFactor, ReportsIndefiniteMatrix) {
  const FemModel model = test::MakeBar({2, 2, 3}, Eigen::Vector3d(0.02, 0.02, 0.03), test::FoamParams(), 2);
  FemData data(model);
  EvaluateElasticForces(model, &data);
  const bool ok = data.factor_d.Factorize([&](int s, double* front, int ld) {
    for (const FemModel::FrontEntry* e = model.front_begin(s); e != model.front_end(s); ++e) {
      for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) front[e->offset + r + c * ld] -= data.k_values[9 * e->slot + r + 3 * c];
      }
    }
  });
  EXPECT_FALSE(ok);
  EXPECT_FALSE(data.factor_d.valid());
}

}  // namespace
}  // namespace femservo::fem

namespace femservo::fem {
namespace {

// The two-core schedule: lanes are whole subtrees, and factor + solves on two
// threads give what one thread gives, for both orderings.
void CheckTwoThreads(Ordering ordering) {
  const FemModel model =
      test::MakeBar({4, 4, 10}, Eigen::Vector3d(0.04, 0.04, 0.10), test::FoamParams(), 6, true, ordering);
  const SupernodalSymbolic& sym = model.symbolic();
  ASSERT_TRUE(sym.parallel()) << "ordering " << static_cast<int>(ordering);
  for (int s = 0; s < sym.num_supernodes(); ++s) {
    const int p = sym.parent(s);
    if (p >= 0 && sym.lane(s) != SupernodalSymbolic::kTopLane) {
      EXPECT_TRUE(sym.lane(p) == sym.lane(s) || sym.lane(p) == SupernodalSymbolic::kTopLane) << s;
    }
  }
  FemData one(model), two(model, 2);
  ASSERT_NE(two.worker.get(), nullptr);
  Vector6d twist;
  twist << 0.05, -0.02, 0.03, 0.4, -0.3, 0.2;
  for (int k = 0; k < 4; ++k) {
    const GripperMotion motion = IntegrateTwist(one.X_WG, twist, model.params().time_step);
    ASSERT_TRUE(Step(model, motion, &one, true));
    ASSERT_TRUE(Step(model, motion, &two, true));
  }
  ASSERT_TRUE(Linearize(model, &one, true));
  ASSERT_TRUE(Linearize(model, &two, true));
  EXPECT_LT((one.J_D - two.J_D).norm(), 1e-12 * one.J_D.norm());
  EXPECT_LT((one.gamma - two.gamma).norm(), 1e-12 * one.gamma.norm());
  EXPECT_LT((one.J_S - two.J_S).norm(), 1e-12 * one.J_S.norm());
  EXPECT_LT((one.x - two.x).norm(), 1e-12 * one.x.norm());
  const int nf = model.num_free_dofs();
  std::srand(11);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(nf, 7);
  Eigen::MatrixXd x1 = b, x2 = b;
  one.factor_d.Solve(x1.data(), nf, 7);
  two.factor_d.Solve(x2.data(), nf, 7, two.worker.get());
  EXPECT_LT((x1 - x2).norm(), 1e-12 * x1.norm());
}

TEST(SupernodalFactor, TwoThreadsMatchOneWithNestedDissection) { CheckTwoThreads(Ordering::kNestedDissection); }
TEST(SupernodalFactor, TwoThreadsMatchOneWithAmd) { CheckTwoThreads(Ordering::kAmd); }

TEST(SupernodalFactor, FrontKernelsMatchBlas) {
  const FemModel model =
      test::MakeBar({3, 4, 7}, Eigen::Vector3d(0.03, 0.04, 0.07), test::FoamParams(), 4, true, Ordering::kAmd);
  FemData data(model);
  ASSERT_TRUE(Linearize(model, &data));
  const Eigen::MatrixXd kernels = data.rhs;
  const int saved = SupernodalFactor::BlasMinRows();
  SupernodalFactor::SetBlasMinRows(0);
  ASSERT_TRUE(Linearize(model, &data));
  SupernodalFactor::SetBlasMinRows(saved);
  EXPECT_LT((kernels - data.rhs).norm(), 1e-12 * data.rhs.norm()) << front::KernelName();
}

// SolvePruning: columns zero off the coupled nodes' paths, forward-solved on
// those paths only, and the backward half on the features' paths only, give
// the whole solve's values where they promise them, with one and two lanes.
TEST(SupernodalFactor, PrunedSolveEqualsTheWholeOneWhereItPromises) {
  const FemModel model =
      test::MakeBar({4, 4, 10}, Eigen::Vector3d(0.04, 0.04, 0.10), test::FoamParams(), 6, true, Ordering::kAmd);
  const SupernodalSymbolic& sym = model.symbolic();
  ASSERT_TRUE(sym.parallel());
  const std::vector<char>& coupled = model.coupling_paths();
  const std::vector<char>& features = model.feature_paths();
  int skipped_forward = 0, skipped_backward = 0;
  for (int s = 0; s < sym.num_supernodes(); ++s) {
    skipped_forward += coupled[s] == 0;
    skipped_backward += features[s] == 0;
  }
  ASSERT_GT(skipped_forward, 0);
  ASSERT_GT(skipped_backward, 0);
  const int nf = model.num_free_dofs();
  // Rows of a supernode on the coupled paths (in every column) or not (only
  // in the last one).
  std::vector<char> dof_coupled(nf, 0), dof_feature(nf, 0);
  for (int s = 0; s < sym.num_supernodes(); ++s) {
    for (int d = sym.first_dof(s); d < sym.first_dof(s) + sym.num_cols(s); ++d) {
      dof_coupled[d] = coupled[s];
      dof_feature[d] = features[s];
    }
  }
  std::srand(5);
  Eigen::MatrixXd b = Eigen::MatrixXd::Random(nf, 7);
  for (int d = 0; d < nf; ++d) {
    if (dof_coupled[d] == 0) b.block<1, 6>(d, 0).setZero();
  }
  for (int threads : {1, 2}) {
    SCOPED_TRACE(::testing::Message() << threads << " threads");
    FemData data(model, threads);
    Vector6d twist;
    twist << 0.05, -0.02, 0.03, 0.4, -0.3, 0.2;
    test::Shake(model, &data, 4, twist);
    ASSERT_TRUE(Linearize(model, &data));
    Eigen::MatrixXd whole = b, forward_pruned = b, both_pruned = b;
    data.factor_d.Solve(whole.data(), nf, 7, data.worker.get());
    SolvePruning pruning;
    pruning.forward_only = coupled.data();
    pruning.sparse_cols = 6;
    data.factor_d.Solve(forward_pruned.data(), nf, 7, data.worker.get(), pruning);
    EXPECT_LE((forward_pruned - whole).norm(), 1e-14 * whole.norm());
    pruning.backward_only = features.data();
    data.factor_d.Solve(both_pruned.data(), nf, 7, data.worker.get(), pruning);
    double off_paths = 0.0;
    for (int d = 0; d < nf; ++d) {
      if (dof_feature[d] != 0) {
        EXPECT_LE((both_pruned.row(d) - whole.row(d)).norm(), 1e-14 * whole.norm()) << "row " << d;
      } else {
        off_paths += (both_pruned.row(d) - whole.row(d)).norm();
      }
    }
    EXPECT_GT(off_paths, 1e-6 * whole.norm());  // those rows were left unsolved
  }
}

}  // namespace
}  // namespace femservo::fem
