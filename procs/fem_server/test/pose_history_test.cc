// The gripper's pose history: interpolation between samples, outside the
// held range nothing, old samples overwritten, reordered ones ignored.
#include "procs/fem_server/pose_history.h"

#include <gtest/gtest.h>

namespace femservo {
namespace {

Eigen::Isometry3d Pose(double x, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, 0, 0.5);
  X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

TEST(PoseHistory, InterpolatesBetweenSamples) {
  PoseHistory h(8);
  h.Add(1000, Pose(0.0, 0.0));
  h.Add(2000, Pose(0.1, 0.2));
  const std::optional<Eigen::Isometry3d> mid = h.At(1500);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->translation().x(), 0.05, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(mid->linear()).angle(), 0.1, 1e-9);
  EXPECT_TRUE(h.At(1000)->isApprox(Pose(0.0, 0.0)));
  EXPECT_TRUE(h.At(2000)->isApprox(Pose(0.1, 0.2)));
  EXPECT_FALSE(h.At(999));
  EXPECT_FALSE(h.At(2001));
}

TEST(PoseHistory, KeepsTheNewestAndIgnoresReorderedSamples) {
  PoseHistory h(4);
  for (int k = 0; k < 10; ++k) h.Add(1000 * k, Pose(0.01 * k, 0.0));
  EXPECT_EQ(h.size(), 4u);
  EXPECT_FALSE(h.At(5000));  // overwritten
  EXPECT_NEAR(h.At(7500)->translation().x(), 0.075, 1e-12);
  h.Add(8500, Pose(1.0, 0.0));  // older than the newest: ignored
  EXPECT_NEAR(h.At(8500)->translation().x(), 0.085, 1e-12);
  EXPECT_FALSE(PoseHistory().At(0));
}

}  // namespace
}  // namespace femservo
