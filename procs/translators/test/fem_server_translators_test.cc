// The fem_server's edge without LCM transport: ROBOT_STATE and OBJECT_CLOUD
// checked and turned into the samples the tracked model steps on.
#include "procs/translators/fem_server_translators.h"

#include <gtest/gtest.h>

#include "procs/runtime/config_eigen.h"

namespace femservo {
namespace {

robot_state_t SomeRobotState() {
  robot_state_t m{};
  m.header.frame = "B";
  m.header.seq = 41;
  m.header.utime = 1'000'123;
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();
  X_CG.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_CG.translation() = Eigen::Vector3d(0.1, -0.2, 0.6);
  PoseToRowMajor(X_CG, m.X_CG);
  PoseToRowMajor(Eigen::Isometry3d(Eigen::Translation3d(0.4, 0.0, 0.3)), m.X_BG);
  for (int k = 0; k < 6; ++k) m.V_G_C[k] = 0.01 * (k + 1);
  return m;
}

TEST(FemServerTranslators, RobotSampleCarriesPosesTwistAndStamps) {
  const robot_state_t m = SomeRobotState();
  ASSERT_FALSE(CheckRobotState(m));
  const RobotSample s = RobotSampleFromMessage(m, 12.5);
  EXPECT_TRUE(s.X_CG.isApprox(PoseFromRowMajor(m.X_CG)));
  EXPECT_NEAR(s.X_BG.translation().x(), 0.4, 1e-15);
  EXPECT_DOUBLE_EQ(s.V_G_C(5), 0.06);
  EXPECT_EQ(s.seq, 41);
  EXPECT_EQ(s.utime, 1'000'123);
  EXPECT_DOUBLE_EQ(s.received, 12.5);
}

TEST(FemServerTranslators, RobotStateInAnotherFrameOrWithANonRigidPoseIsRefusedByName) {
  robot_state_t m = SomeRobotState();
  m.header.frame = "C";
  ASSERT_TRUE(CheckRobotState(m));
  EXPECT_NE(CheckRobotState(m)->find("expected B"), std::string::npos);
  m = SomeRobotState();
  m.X_BG[0] = 2.0;  // a scaled rotation
  ASSERT_TRUE(CheckRobotState(m));
  EXPECT_NE(CheckRobotState(m)->find("X_BG"), std::string::npos);
}

point_cloud_t SomeCloud(int n) {
  point_cloud_t m{};
  m.header.frame = "C";
  m.header.seq = 7;
  m.header.utime = 555;
  m.n = n;
  m.n3 = 3 * n;
  for (int i = 0; i < m.n3; ++i) m.xyz.push_back(0.001f * static_cast<float>(i));
  return m;
}

TEST(FemServerTranslators, CloudSampleHoldsThePointsColumnWise) {
  const point_cloud_t m = SomeCloud(4);
  ASSERT_FALSE(CheckPointCloud(m, 10));
  CloudSample s;
  CloudSampleFromMessage(m, 3.0, &s);
  ASSERT_EQ(s.p_CY.cols(), 4);
  EXPECT_FLOAT_EQ(s.p_CY(2, 3), m.xyz[11]);
  EXPECT_EQ(s.seq, 7);
  EXPECT_EQ(s.utime, 555);
  EXPECT_DOUBLE_EQ(s.received, 3.0);
}

TEST(FemServerTranslators, CloudsThatAreEmptyTooLargeOrInconsistentAreRefused) {
  EXPECT_TRUE(CheckPointCloud(SomeCloud(0), 10));
  ASSERT_TRUE(CheckPointCloud(SomeCloud(11), 10));
  EXPECT_NE(CheckPointCloud(SomeCloud(11), 10)->find("cloud_max_points = 10"), std::string::npos);
  point_cloud_t bad = SomeCloud(4);
  bad.n3 = 9;
  EXPECT_TRUE(CheckPointCloud(bad, 10));
  bad = SomeCloud(4);
  bad.header.frame = "B";
  EXPECT_TRUE(CheckPointCloud(bad, 10));
}

TEST(FemServerTranslators, EveryModelStatusHasItsWireValue) {
  EXPECT_EQ(StatusToWire(ModelStatus::kTracked), deformation_model_t::STATUS_TRACKED);
  EXPECT_EQ(StatusToWire(ModelStatus::kUntracked), deformation_model_t::STATUS_UNTRACKED);
  EXPECT_EQ(StatusToWire(ModelStatus::kRecovered), deformation_model_t::STATUS_RECOVERED);
  EXPECT_EQ(StatusToWire(ModelStatus::kInvalid), deformation_model_t::STATUS_INVALID);
}

}  // namespace
}  // namespace femservo
