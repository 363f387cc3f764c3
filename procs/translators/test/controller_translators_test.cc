// The controller's edge without LCM transport: FEATURE_POINTS,
// DEFORMATION_MODEL and TASK checked and turned into the control core's inputs.
#include "procs/translators/controller_translators.h"

#include <gtest/gtest.h>

namespace femservo {
namespace {

feature_points_t TwoFeatures() {
  feature_points_t m{};
  m.header.frame = "C";
  m.header.seq = 3;
  m.header.utime = 900;
  m.n = 2;
  m.n3 = 6;
  m.ids = {4, 9};
  m.p_C = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  m.valid = {1, 0};
  m.quality = {0.9f, 0.0f};
  return m;
}

TEST(ControllerTranslators, FeatureMeasurementKeepsIdsPositionsAndValidity) {
  const feature_points_t m = TwoFeatures();
  ASSERT_FALSE(CheckFeaturePoints(m));
  control::FeatureMeasurement f;
  FeatureMeasurementFromMessage(m, 2.5, &f);
  EXPECT_EQ(f.ids, (std::vector<int>{4, 9}));
  EXPECT_DOUBLE_EQ(f.p_C(4), 0.5);
  EXPECT_EQ(f.valid, (std::vector<char>{1, 0}));
  EXPECT_EQ(f.seq, 3);
  EXPECT_EQ(f.utime, 900);
  EXPECT_DOUBLE_EQ(f.received, 2.5);
}

TEST(ControllerTranslators, FeaturePointsWithDisagreeingSizesOrFrameAreRefused) {
  feature_points_t m = TwoFeatures();
  m.quality.pop_back();
  EXPECT_TRUE(CheckFeaturePoints(m));
  m = TwoFeatures();
  m.header.frame = "B";
  EXPECT_TRUE(CheckFeaturePoints(m));
}

deformation_model_t OneFeatureModel() {
  deformation_model_t m{};
  m.header.frame = "C";
  m.header.seq = 11;
  m.n_features = 1;
  m.n3 = 3;
  m.feature_ids = {4};
  m.J_D.assign(3, std::vector<double>(6, 0.0));
  m.J_S.assign(3, std::vector<double>(6, 0.0));
  m.J_D[1][4] = 0.7;
  m.gamma = {0.0, 0.01, 0.0};
  m.x_f = {0.1, 0.2, 0.5};
  m.status = deformation_model_t::STATUS_TRACKED;
  m.valid = true;
  m.h = 1.0 / 30;
  return m;
}

TEST(ControllerTranslators, ModelSnapshotHasTheJacobianAndSaysWhenJSIsAbsent) {
  const deformation_model_t m = OneFeatureModel();
  ASSERT_FALSE(CheckDeformationModel(m));
  control::ModelSnapshot s;
  ModelSnapshotFromMessage(m, 1.0, &s);
  EXPECT_TRUE(s.valid);
  EXPECT_TRUE(s.tracked);
  EXPECT_DOUBLE_EQ(s.J_D(1, 4), 0.7);
  EXPECT_FALSE(s.has_J_S);  // all zeros: not computed
  EXPECT_DOUBLE_EQ(s.gamma(1), 0.01);
  EXPECT_DOUBLE_EQ(s.x_f(2), 0.5);
}

TEST(ControllerTranslators, AnInvalidStatusMakesTheSnapshotInvalidAndAnUnknownOneIsRefused) {
  deformation_model_t m = OneFeatureModel();
  m.status = deformation_model_t::STATUS_INVALID;
  control::ModelSnapshot s;
  ModelSnapshotFromMessage(m, 1.0, &s);
  EXPECT_FALSE(s.valid);
  m.status = 42;
  EXPECT_TRUE(CheckDeformationModel(m));
}

TEST(ControllerTranslators, ATaskOfTwoStepsBecomesTwoTargetsAndABadOneNamesItsFault) {
  task_t m{};
  m.header.frame = "C";
  m.action = task_t::ACTION_START;
  m.n_features = 1;
  m.feature_ids = {4};
  m.n_steps = 2;
  m.n_targets = 6;
  m.targets_C = {0.1, 0.2, 0.5, 0.1, 0.25, 0.5};
  m.tolerance = 0.003;
  m.hold = 0.2;
  ASSERT_FALSE(CheckTask(m));
  const control::TaskSpec spec = TaskSpecFromMessage(m);
  ASSERT_EQ(spec.targets.size(), 2u);
  EXPECT_DOUBLE_EQ(spec.targets[1](1), 0.25);
  EXPECT_DOUBLE_EQ(spec.tolerance, 0.003);
  m.n_targets = 5;
  m.targets_C.pop_back();
  ASSERT_TRUE(CheckTask(m));
  EXPECT_NE(CheckTask(m)->find("n_targets"), std::string::npos);
}

}  // namespace
}  // namespace femservo
