#include "fem_server/physics/supernodal_factor.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "fem_server/physics/dense_reference.h"
#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

// Solves the free block of A_D with the supernodal factor and with a dense
// LLT, for each ordering.
void CheckSolve(Ordering ordering) {
  const FemModel model =
      test::MakeBar({3, 4, 7}, Eigen::Vector3d(0.03, 0.04, 0.07), test::FoamParams(), 4, true, ordering);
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
