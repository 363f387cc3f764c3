// J_D, gamma (eq. 21-25) and J_S (eq. 11) of the sparse path against the
// paper's dense Schur formulas, and against the real step.
#include <gtest/gtest.h>

#include "fem_server/physics/dense_reference.h"
#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

double RelErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

class JacobianTest : public ::testing::TestWithParam<MassType> {};

TEST_P(JacobianTest, SparseEqualsDenseSchur) {
  FemParams params = test::FoamParams();
  params.mass_type = GetParam();
  const FemModel model = test::MakeBar({3, 4, 8}, Eigen::Vector3d(0.03, 0.04, 0.08), params, 6);
  FemData data(model);
  Vector6d twist;
  twist << 0.1, -0.05, 0.02, 0.5, 0.3, -0.4;
  test::Shake(model, &data, 8, twist);
  data.f_ext.col(model.partition().feature[0]) = Eigen::Vector3d(0.01, -0.02, 0.005);
  data.k_ext.middleCols<3>(3 * model.partition().feature[0]) = 30.0 * Eigen::Matrix3d::Identity();
  ASSERT_TRUE(Linearize(model, &data, true));
  ASSERT_TRUE(data.quasi_static);
  const DenseJacobians ref = DenseSchurReference(model, data);
  EXPECT_LT(RelErr(data.J_D, ref.J_D), 1e-9);
  EXPECT_LT(RelErr(data.gamma, ref.gamma), 1e-9);
  EXPECT_LT(RelErr(data.J_S, ref.J_S), 1e-9);
  EXPECT_GT(data.gamma.norm(), 1e-6);  // the state is moving: gamma is not trivially 0
}

INSTANTIATE_TEST_SUITE_P(Mass, JacobianTest, ::testing::Values(MassType::kLumped, MassType::kConsistent));

// feature_rows_only: the backward solve over the feature nodes' paths to the
// root gives the same J_D and gamma as the whole solve (the same operations
// on those rows), hence the dense reference's; J_S still comes; rows off the
// paths are left unsolved, and no Advance may follow. With one and two threads.
TEST(Jacobian, FeatureRowsOnlyEqualTheWholeSolveAndTheDenseSchur) {
  const FemModel model = test::MakeBar({3, 4, 8}, Eigen::Vector3d(0.03, 0.04, 0.08), test::FoamParams(), 6);
  const SupernodalSymbolic& sym = model.symbolic();
  const std::vector<char>& paths = model.feature_paths();
  int on_paths = 0;
  for (int s = 0; s < sym.num_supernodes(); ++s) {
    if (paths[s] == 0) continue;
    ++on_paths;
    if (sym.parent(s) >= 0) {
      EXPECT_EQ(paths[sym.parent(s)], 1) << "supernode " << s;  // closed under parent
    }
  }
  ASSERT_LT(on_paths, sym.num_supernodes());  // something is pruned
  for (int threads : {1, 2}) {
    SCOPED_TRACE(::testing::Message() << threads << " threads");
    FemData data(model, threads);
    Vector6d twist;
    twist << 0.1, -0.05, 0.02, 0.5, 0.3, -0.4;
    test::Shake(model, &data, 8, twist);
    FemData whole = data;
    ASSERT_TRUE(Linearize(model, &whole, true));
    LinearizeOptions options;
    options.quasi_static = true;
    options.feature_rows_only = true;
    ASSERT_TRUE(Linearize(model, &data, options));
    EXPECT_TRUE(data.jacobians);
    EXPECT_TRUE(data.quasi_static);
    EXPECT_LE((data.J_D - whole.J_D).norm(), 1e-14 * whole.J_D.norm());
    EXPECT_LE((data.gamma - whole.gamma).norm(), 1e-14 * whole.gamma.norm());
    EXPECT_LT(RelErr(data.J_S, whole.J_S), 1e-12);
    const DenseJacobians ref = DenseSchurReference(model, data);
    EXPECT_LT(RelErr(data.J_D, ref.J_D), 1e-9);
    EXPECT_LT(RelErr(data.gamma, ref.gamma), 1e-9);
    EXPECT_GT((data.rhs - whole.rhs).norm(), 1e-6 * whole.rhs.norm());  // the other rows were not solved
    EXPECT_FALSE(Advance(model, IntegrateTwist(data.X_WG, twist, model.params().time_step), &data));
  }
}

TEST(Jacobian, FreeFloatingObjectWithoutOtherNodes) {
  // No static nodes; also checks J_D when every free node is a feature (o empty).
  FemParams params = test::FoamParams();
  TetMesh mesh = MakeBoxMesh({1, 1, 2}, Eigen::Vector3d(0.02, 0.02, 0.04));
  NodePartition part;
  part.manipulated = mesh.node_groups["z_max"];
  part.feature = mesh.node_groups["z_min"];
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (mesh.nodes(2, n) > 0.01 && mesh.nodes(2, n) < 0.03) part.feature.push_back(n);
  }
  std::sort(part.feature.begin(), part.feature.end());
  const FemModel model(std::move(mesh), params, std::move(part));
  FemData data(model);
  Vector6d twist;
  twist << 0.0, 0.2, 0.0, 1.0, 0.0, 0.0;
  test::Shake(model, &data, 3, twist);
  ASSERT_TRUE(Linearize(model, &data, true));
  const DenseJacobians ref = DenseSchurReference(model, data);
  EXPECT_LT(RelErr(data.J_D, ref.J_D), 1e-9);
  EXPECT_LT(RelErr(data.gamma, ref.gamma), 1e-9);
  EXPECT_LT(RelErr(data.J_S, ref.J_S), 1e-9);
}

TEST(Jacobian, PredictsNextStepFeatureVelocities) {
  const FemModel model = test::MakeBar({3, 4, 8}, Eigen::Vector3d(0.03, 0.04, 0.08), test::FoamParams(), 6);
  FemData data(model);
  Vector6d twist;
  twist << 0.1, 0.0, -0.05, 0.0, 0.6, 0.2;
  test::Shake(model, &data, 6, twist);
  ASSERT_TRUE(Linearize(model, &data));
  const MatrixX6d j_d = data.J_D;
  const Eigen::VectorXd gamma = data.gamma;
  const double h = model.params().time_step;
  auto feature_velocities = [&](const Vector6d& v) {
    FemData copy = data;
    EXPECT_TRUE(Advance(model, IntegrateTwist(copy.X_WG, v, h), &copy));
    Eigen::VectorXd out(3 * model.num_features());
    for (int k = 0; k < model.num_features(); ++k) {
      out.segment<3>(3 * k) = copy.v.col(model.partition().feature[k]);
    }
    return out;
  };
  Vector6d v0;
  v0 << 0.02, -0.03, 0.01, 0.3, -0.2, 0.5;
  const Eigen::VectorXd vf0 = feature_velocities(v0);
  EXPECT_LT((vf0 - (j_d * v0 + gamma)).norm() / vf0.norm(), 1e-10);  // eq. (25)
  const double eps = 1e-4;
  for (int c = 0; c < 6; ++c) {
    const Vector6d v1 = v0 + eps * Vector6d::Unit(c);
    const Eigen::VectorXd column = (feature_velocities(v1) - vf0) / eps;
    EXPECT_LT((column - j_d.col(c)).norm(), 1e-8 * (1.0 + j_d.col(c).norm())) << "column " << c;
  }
  // And the positions: x_f^{t+h} = x_f^t + h v_f^{t+h} (eq. 13).
  FemData copy = data;
  ASSERT_TRUE(Advance(model, IntegrateTwist(copy.X_WG, v0, h), &copy));
  const int n = model.partition().feature[0];
  EXPECT_LT((copy.x.col(n) - data.x.col(n) - h * copy.v.col(n)).norm(), 1e-15);
}

TEST(Jacobian, OrderingsAgree) {
  FemParams params = test::FoamParams();
  Eigen::MatrixXd first;
  for (Ordering o : {Ordering::kAmd, Ordering::kNestedDissection, Ordering::kNatural}) {
    const FemModel model = test::MakeBar({3, 3, 6}, Eigen::Vector3d(0.03, 0.03, 0.06), params, 4, true, o);
    FemData data(model);
    Vector6d twist;
    twist << 0.1, 0.0, 0.0, 0.0, 0.0, 0.5;
    test::Shake(model, &data, 4, twist);
    ASSERT_TRUE(Linearize(model, &data));
    if (first.size() == 0) {
      first = data.J_D;
    } else {
      EXPECT_LT(RelErr(data.J_D, first), 1e-11);
    }
  }
}

}  // namespace
}  // namespace femservo::fem
