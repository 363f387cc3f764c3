#include "procs/closed_loop_sim/feature_errors.h"

#include <cmath>

#include <gtest/gtest.h>

namespace femservo {
namespace {

TEST(ErrorsAgainstTarget, MeasuredFromValidFeaturesTrueFromTheMarkers) {
  control::FeatureMeasurement features;
  features.ids = {1, 2, 3};
  features.p_C.resize(9);
  features.p_C << 0.11, 0.0, 0.5, 0.0, 0.2, 0.5, 9, 9, 9;
  features.valid = {1, 1, 0};
  perception::SceneTruth truth;
  truth.markers.resize(2);
  truth.markers[0].id = 3;
  truth.markers[0].p_CM = Eigen::Vector3d(0.0, 0.0, 0.7);
  truth.markers[1].id = 1;
  truth.markers[1].p_CM = Eigen::Vector3d(0.1, 0.0, 0.503);
  Eigen::VectorXd target(6);
  target << 0.1, 0.0, 0.5, 0.0, 0.0, 0.7;
  const std::vector<FeatureError> e = ErrorsAgainstTarget({1, 3}, target, features, &truth);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_TRUE(e[0].measured_error.isApprox(Eigen::Vector3d(0.01, 0.0, 0.0), 1e-12));
  EXPECT_NEAR(e[0].true_error, 0.003, 1e-12);
  EXPECT_NEAR(e[0].p_C_true.z(), 0.503, 1e-12);
  EXPECT_TRUE(e[1].measured_error.array().isNaN().all()) << "feature 3 is invalid in FEATURE_POINTS";
  EXPECT_NEAR(e[1].true_error, 0.0, 1e-12);
}

TEST(ErrorsAgainstTarget, WithoutTruthTheTrueErrorIsNaN) {
  control::FeatureMeasurement features;
  features.ids = {1};
  features.p_C = Eigen::Vector3d(0.0, 0.0, 0.5);
  features.valid = {1};
  const std::vector<FeatureError> e = ErrorsAgainstTarget({1}, Eigen::Vector3d(0.0, 0.0, 0.5), features, nullptr);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0].measured_error.norm(), 0.0);
  EXPECT_TRUE(std::isnan(e[0].true_error));
}

}  // namespace
}  // namespace femservo
