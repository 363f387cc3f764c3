// Rigid ICP of the model's visible surface to a cloud: a model placed 3 cm
// and 8 degrees away from the object comes back onto it.
#include "fem_server/tracking/rigid_alignment.h"

#include <gtest/gtest.h>

#include "fem_server/tracking/test/synthetic_scene.h"

namespace femservo::fem {
namespace {

double RmsNodeError(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return std::sqrt((a - b).colwise().squaredNorm().mean());
}

TEST(RigidAlignment, RecoversAThreeCentimetreMisplacement) {
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  const Eigen::Matrix3Xf cloud = test::SampleVisibleCloud(scene.p_CN, scene.surface, 5000, 0.001, 7);
  const Eigen::Vector3d centre = scene.p_CN.rowwise().mean();
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translate(Eigen::Vector3d(0.02, -0.015, 0.015) + centre);  // 2.9 cm
  offset.rotate(Eigen::AngleAxisd(8.0 * M_PI / 180.0, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
  offset.translate(-centre);
  const Eigen::Matrix3Xd misplaced = offset * scene.p_CN;
  ASSERT_GT(RmsNodeError(misplaced, scene.p_CN), 0.025);

  RigidAligner aligner(scene.mesh.num_nodes(), scene.surface);
  const RigidAlignmentResult r = aligner.Align(misplaced, cloud);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.converged) << r.iterations << " iterations";
  const Eigen::Matrix3Xd aligned = r.X_correction * misplaced;
  EXPECT_LT(RmsNodeError(aligned, scene.p_CN), 0.002) << "rms pairs " << r.rms_before << " -> " << r.rms_after;
  EXPECT_LT(r.rms_after, r.rms_before);
}

TEST(RigidAlignment, AlignedModelStaysPut) {
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  const Eigen::Matrix3Xf cloud = test::SampleVisibleCloud(scene.p_CN, scene.surface, 5000, 0.001, 3);
  RigidAligner aligner(scene.mesh.num_nodes(), scene.surface);
  const RigidAlignmentResult r = aligner.Align(scene.p_CN, cloud);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(RmsNodeError(r.X_correction * scene.p_CN, scene.p_CN), 0.001);
}

TEST(RigidAlignment, TooFewOrUnusablePointsGiveNoAlignment) {
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  RigidAligner aligner(scene.mesh.num_nodes(), scene.surface);
  EXPECT_FALSE(aligner.Align(scene.p_CN, Eigen::Matrix3Xf(3, 0)).ok);
  Eigen::Matrix3Xf bad = Eigen::Matrix3Xf::Constant(3, 500, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(aligner.Align(scene.p_CN, bad).ok);
  Eigen::Matrix3Xf far = Eigen::Matrix3Xf::Constant(3, 500, 5.0f);  // nothing within max_distance
  const RigidAlignmentResult r = aligner.Align(scene.p_CN, far);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.X_correction.matrix().isIdentity());
  EXPECT_THROW(aligner.Align(Eigen::Matrix3Xd::Zero(3, 5), far), std::invalid_argument);
}

TEST(RigidAlignment, RejectsBadParams) {
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  RigidAlignmentParams p;
  p.trim_fraction = 0.95;
  EXPECT_THROW(RigidAligner(scene.mesh.num_nodes(), scene.surface, p), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::fem
