#include "controller/control_law.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace femservo::control {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& u) {
  Eigen::Matrix3d S;
  S << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  return S;
}

// A rigid object: feature i at offset p_i from G moves as v + w x p_i = [I, -[p_i]x] V.
Eigen::MatrixXd RigidJacobian(const std::vector<Eigen::Vector3d>& offsets) {
  Eigen::MatrixXd J(3 * offsets.size(), 6);
  for (size_t i = 0; i < offsets.size(); ++i) {
    J.block<3, 3>(3 * i, 0).setIdentity();
    J.block<3, 3>(3 * i, 3) = -Skew(offsets[i]);
  }
  return J;
}

TEST(ControlLaw, ErrorDecaysExponentiallyAtLambdaWithTheFeedForward) {
  // Plant: dx/dt = J V + gamma, gamma a constant drift (gravity sag) the law must cancel.
  const Eigen::MatrixXd J = RigidJacobian({{0.1, 0.0, 0.0}});
  Eigen::VectorXd gamma(3);
  gamma << 0.0, 0.004, 0.0;
  ControlLawParams params;
  params.max_linear_speed = 10.0;
  params.max_angular_speed = 10.0;
  ControlLaw law(params);
  ControlInput in;
  in.J = J;
  in.gamma = gamma;
  in.x_star = Eigen::Vector3d(0.0, 0.0, 0.5);
  in.x_f = Eigen::Vector3d(0.05, -0.03, 0.55);
  const Eigen::VectorXd e0 = in.x_f - in.x_star;
  const double dt = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    const ControlOutput& out = law.Compute(in);
    in.x_f += dt * (J * out.V_G_C + gamma);
  }
  const double expected = std::exp(-1.5 * 2.0) * e0.norm();  // lambda = 1.5, t = 2 s
  EXPECT_NEAR((in.x_f - in.x_star).norm(), expected, 0.01 * expected);
}

TEST(ControlLaw, QuasiStaticLawLeavesTheDriftUncorrected) {
  const Eigen::MatrixXd J = RigidJacobian({{0.1, 0.0, 0.0}});
  Eigen::VectorXd gamma(3);
  gamma << 0.0, 0.004, 0.0;
  ControlLawParams params;
  params.law = Law::kQuasiStatic;
  ControlLaw law(params);
  ControlInput in;
  in.J = J;
  in.gamma = gamma;  // ignored by the quasi-static law
  in.x_star = Eigen::Vector3d(0.0, 0.0, 0.5);
  in.x_f = in.x_star;
  for (int k = 0; k < 5000; ++k) {
    const ControlOutput& out = law.Compute(in);
    in.x_f += 1e-3 * (J * out.V_G_C + gamma);
  }
  // Steady state: lambda e = gamma -> |e| = 4 mm / 1.5.
  EXPECT_NEAR((in.x_f - in.x_star).norm(), 0.004 / 1.5, 1e-4);
}

TEST(ControlLaw, TwoFeaturesNeedRotationAndConverge) {
  const std::vector<Eigen::Vector3d> offsets = {{0.1, 0.02, 0.0}, {0.1, -0.02, 0.03}};
  const Eigen::MatrixXd J = RigidJacobian(offsets);
  ControlLaw law(ControlLawParams{});
  ControlInput in;
  in.J = J;
  in.x_f.resize(6);
  in.x_f << 0.1, 0.02, 0.5, 0.1, -0.02, 0.53;
  // Targets: the pair rotated by 0.2 rad about z around G: reachable only with rotation.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  in.x_star.resize(6);
  in.x_star << R * offsets[0] + Eigen::Vector3d(0, 0, 0.5), R * offsets[1] + Eigen::Vector3d(0, 0, 0.5);
  double max_w = 0.0;
  for (int k = 0; k < 4000; ++k) {
    // Rigid plant, integrated exactly enough at 1 ms; J evaluated at the start (small motion).
    const ControlOutput& out = law.Compute(in);
    max_w = std::max(max_w, out.V_G_C.tail<3>().norm());
    in.x_f += 1e-3 * (J * out.V_G_C);
  }
  EXPECT_GT(max_w, 0.05);
  EXPECT_LT((in.x_f - in.x_star).norm(), 1e-3);
}

TEST(ControlLaw, SaturationKeepsTheDirection) {
  ControlLawParams params;
  params.max_linear_speed = 0.05;
  ControlLaw law(params);
  ControlInput in;
  in.J = RigidJacobian({{0.0, 0.0, 0.0}}).leftCols(6);
  in.x_f = Eigen::Vector3d(0.3, -0.4, 0.0);
  in.x_star = Eigen::Vector3d::Zero();
  const ControlOutput& out = law.Compute(in);
  EXPECT_NEAR(out.V_G_C.head<3>().norm(), 0.05, 1e-12);
  EXPECT_LT(out.saturation_scale, 1.0);
  const Eigen::Vector3d dir = -Eigen::Vector3d(0.3, -0.4, 0.0).normalized();
  EXPECT_NEAR(out.V_G_C.head<3>().normalized().dot(dir), 1.0, 1e-12);
}

TEST(ControlLaw, WeightsFavourTheHeavierFeatureWhenTargetsConflict) {
  // Two features at the same point with different targets: the weighted mean wins.
  const Eigen::MatrixXd J = RigidJacobian({{0, 0, 0}, {0, 0, 0}});
  ControlLawParams params;
  params.max_linear_speed = 100;
  params.sigma_threshold = 0.0;  // J is rank 3 here by construction: plain least squares
  ControlLaw law(params);
  ControlInput in;
  in.J = J;
  in.x_f = Eigen::VectorXd::Zero(6);
  in.x_star.resize(6);
  in.x_star << 0.01, 0, 0, -0.01, 0, 0;
  in.weights = Eigen::Vector2d(3.0, 1.0);
  const ControlOutput& out = law.Compute(in);
  // Minimiser of 3 (v - 0.015)^2 + (v + 0.015)^2 (lambda e = -0.015 per target): v = 0.0075.
  EXPECT_NEAR(out.V_G_C(0), 1.5 * 0.005, 1e-12);
}

TEST(ControlLaw, NearSingularJacobianGivesABoundedTwist) {
  Eigen::MatrixXd J = RigidJacobian({{0.1, 0, 0}, {0.1 + 1e-9, 0, 0}});  // two coincident features: rank 5
  ControlLawParams params;
  params.max_linear_speed = 1e3;
  params.max_angular_speed = 1e3;
  ControlLaw law(params);
  ControlInput in;
  in.J = J;
  in.x_f = Eigen::VectorXd::Zero(6);
  in.x_star = Eigen::VectorXd::Constant(6, 0.01);
  in.x_star(3) = -0.01;  // conflicting: no rigid motion satisfies both exactly
  const ControlOutput& out = law.Compute(in);
  EXPECT_GT(out.damping, 0.0);
  EXPECT_GT(out.condition_number, 1e6);
  EXPECT_LT(out.V_G_C.norm(), 10.0);
}

TEST(ControlLaw, BadInputsThrow) {
  ControlLaw law(ControlLawParams{});
  ControlInput in;
  in.J = Eigen::MatrixXd::Identity(3, 6);
  in.x_f = Eigen::Vector3d::Zero();
  in.x_star = Eigen::Vector3d::Zero();
  in.x_f(1) = std::nan("");
  EXPECT_THROW(law.Compute(in), std::invalid_argument);
  in.x_f(1) = 0;
  in.J = Eigen::MatrixXd::Identity(6, 6);
  EXPECT_THROW(law.Compute(in), std::invalid_argument);
  in.J = Eigen::MatrixXd::Identity(3, 6);
  in.gamma = Eigen::VectorXd::Zero(6);
  EXPECT_THROW(law.Compute(in), std::invalid_argument);
  EXPECT_THROW(LawFromName("fast"), std::invalid_argument);
  ControlLawParams bad;
  bad.max_linear_speed = -1;
  EXPECT_THROW(ControlLaw{bad}, std::invalid_argument);
}

TEST(AdaptiveGain, HighNearZeroLowFarAway) {
  AdaptiveGain g{4.0, 1.0, 30.0};
  EXPECT_DOUBLE_EQ(g(0.0), 4.0);
  EXPECT_NEAR(g(1.0), 1.0, 1e-3);
  EXPECT_GT(g(0.01), g(0.05));
  AdaptiveGain constant;
  EXPECT_DOUBLE_EQ(constant(0.3), 1.5);
  EXPECT_THROW((AdaptiveGain{1.0, 2.0, 1.0}.Validate()), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::control
