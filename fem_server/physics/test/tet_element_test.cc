#include "fem_server/physics/tet_element.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

Eigen::Matrix<double, 3, 4> UnitTet() {
  Eigen::Matrix<double, 3, 4> x;
  x << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  return 0.01 * x;
}

TEST(TetElement, PolarRotationRecoversRotationOfStretch) {
  const Eigen::Matrix3d q = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d s;
  s << 1.2, 0.1, 0.0, 0.1, 0.9, 0.05, 0.0, 0.05, 1.1;
  EXPECT_LT((PolarRotation(q * s) - q).norm(), 1e-12);
}

TEST(TetElement, InvertedElementGetsProperRotationAndFlag) {
  const TetRest rest = MakeTetRest(UnitTet());
  Eigen::Matrix<double, 3, 4> x = UnitTet();
  x(2, 3) = -0.005;  // node 3 pushed through the opposite face
  TetState st;
  EvaluateTet(rest, x, LameParameters(1e4, 0.3), RotationMethod::kPolar, &st);
  EXPECT_TRUE(st.inverted);
  EXPECT_NEAR(st.rotation.determinant(), 1.0, 1e-12);
  EXPECT_LT((st.rotation * st.rotation.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_TRUE(st.force.allFinite());
}

TEST(TetElement, RigidMotionGivesZeroElasticForce) {
  FemParams params = test::FoamParams();
  for (RotationMethod method : {RotationMethod::kPolar, RotationMethod::kGramSchmidt}) {
    params.rotation = method;
    const FemModel model = test::MakeBar({3, 3, 6}, Eigen::Vector3d(0.03, 0.03, 0.06), params, 3, false);
    FemData data(model);
    Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
    X_WM.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(-1, 0.4, 2).normalized()).toRotationMatrix();
    X_WM.translation() = Eigen::Vector3d(0.3, -1.2, 0.7);
    SetRestState(model, X_WM, &data);
    EvaluateElasticForces(model, &data);
    // Scale: a 1 % strain on one element gives E * 0.01 * (1 cm)^2 = 0.05 N.
    // Round-off: coordinates ~1.2 m are 120 element sizes, so the strain of a
    // rigid motion is ~120 * 1e-16 * (a few operations); 1e-10 of the scale.
    EXPECT_LT(data.f_el.cwiseAbs().maxCoeff(), 1e-10 * 0.05) << "method " << static_cast<int>(method);
    EXPECT_EQ(data.num_inverted, 0);
  }
}

TEST(TetElement, StiffnessBlocksMatchFiniteDifferenceOfForceForSmallRotation) {
  // At rest (R = I) the corotational tangent is the exact Jacobian of f.
  const TetRest rest = MakeTetRest(UnitTet());
  const Eigen::Vector2d lame = LameParameters(2e4, 0.3);
  TetState st0, st1;
  EvaluateTet(rest, UnitTet(), lame, RotationMethod::kPolar, &st0);
  const double eps = 1e-9;
  for (int b = 0; b < 4; ++b) {
    for (int d = 0; d < 3; ++d) {
      Eigen::Matrix<double, 3, 4> x = UnitTet();
      x(d, b) += eps;
      EvaluateTet(rest, x, lame, RotationMethod::kPolar, &st1);
      for (int a = 0; a < 4; ++a) {
        const Eigen::Vector3d fd = (st1.force.col(a) - st0.force.col(a)) / eps;
        const Eigen::Vector3d k = TetStiffnessBlock(st0.rotated_grad, a, b, rest.volume, lame).col(d);
        EXPECT_LT((fd - k).norm(), 1e-5 * (1.0 + k.norm()));
      }
    }
  }
}

}  // namespace
}  // namespace femservo::fem
