// The tracked model without LCM: it follows the gripper, aligns a misplaced
// model onto the cloud, reports untracked without a cloud, and undoes a step
// that blows up (never a non-finite J_D in DEFORMATION_MODEL).
#include "procs/fem_server/tracked_model.h"

#include <map>

#include <gtest/gtest.h>

#include "fem_server/tracking/test/synthetic_scene.h"
#include "procs/translators/fem_server_translators.h"

namespace femservo {
namespace {

// The gripper 0.5 m in front of the camera; B such that gravity is +y_C
// (the camera looks horizontally, y down).
RobotSample Robot(double now, const Eigen::Vector3d& p_CG = Eigen::Vector3d(0.05, 0.0, 0.5)) {
  RobotSample r;
  r.X_CG.setIdentity();
  r.X_CG.translation() = p_CG;
  r.X_CG.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // X_BG with X_CB = X_CG X_BG^-1 = Rx(-90 deg): z_B maps to -y_C.
  Eigen::Isometry3d X_CB = Eigen::Isometry3d::Identity();
  X_CB.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  r.X_BG = X_CB.inverse() * r.X_CG;
  r.seq = static_cast<int64_t>(now * 1000);
  r.utime = static_cast<int64_t>(now * 1e6);
  r.received = now;
  return r;
}

FemServerConfig Config() {
  FemServerConfig c;
  c.object.X_GM.setIdentity();
  c.object.X_GM.translation() = Eigen::Vector3d(-0.10, -0.03, -0.02);
  c.compute_J_S = true;
  return c;
}

/// Runs `model` for `seconds` at its rate from t0 with a fixed robot and
/// optional cloud (its receipt stamped each step).
double RunFor(TrackedModel* model, double t0, double seconds, const RobotSample& robot0, CloudSample* cloud) {
  double t = t0;
  for (; t < t0 + seconds; t += model->h()) {
    RobotSample robot = robot0;
    robot.received = t;
    if (cloud) cloud->received = t;
    model->Step(t, robot, cloud);
  }
  return t;
}

Eigen::Matrix3Xd Features(const TrackedModel& m) {
  Eigen::Matrix3Xd f(3, static_cast<Eigen::Index>(m.object().feature_nodes.size()));
  for (Eigen::Index k = 0; k < f.cols(); ++k) f.col(k) = m.data()->x.col(m.object().feature_nodes[static_cast<size_t>(k)]);
  return f;
}

TEST(TrackedModel, WaitsForTheRobotThenHangsFromTheGripperUntracked) {
  FemServerConfig c = Config();
  c.alignment.enabled = false;
  TrackedModel model(c);
  EXPECT_EQ(model.Step(0.0, RobotSample{}, nullptr).status, ModelStatus::kInvalid);
  EXPECT_EQ(model.phase(), ModelPhase::kWaitingForRobot);
  const double t = RunFor(&model, 0.0, 1.0, Robot(0.0), nullptr);
  const StepReport& r = model.Step(t, Robot(t), nullptr);
  EXPECT_EQ(model.phase(), ModelPhase::kRunning);
  EXPECT_EQ(r.status, ModelStatus::kUntracked);
  EXPECT_TRUE(r.valid);
  // It sags along gravity (+y_C) and J_D maps a gripper translation to about the same feature motion.
  deformation_model_t m{};
  DeformationModelToMessage(model, r, Robot(t), 0.001, &m);
  ASSERT_TRUE(m.valid);
  ASSERT_EQ(m.n_features, 3);
  for (int k = 0; k < m.n3; ++k) {
    for (int j = 0; j < 6; ++j) EXPECT_TRUE(std::isfinite(m.J_D[k][j]));
  }
  EXPECT_NEAR(m.J_D[0][0], 1.0, 0.3);  // x of feature 0 per v_x of the gripper
  EXPECT_GT(m.J_S[0][0], 0.5);
}

TEST(TrackedModel, AlignsAThreeCentimetreMisplacedModelOntoTheCloud) {
  // The truth: the same object hanging at rest from the gripper where X_GM says.
  FemServerConfig truth_config = Config();
  truth_config.alignment.enabled = false;
  TrackedModel truth(truth_config);
  const double t_truth = RunFor(&truth, 0.0, 2.0, Robot(0.0), nullptr);
  (void)t_truth;
  CloudSample cloud;
  cloud.p_CY = fem::test::SampleVisibleCloud(truth.data()->x, truth.surface(), 5000, 0.001, 11);
  cloud.seq = 1;

  // The model believes the grasp is 3 cm off. The synthetic cloud is clean
  // (no side-face or edge points), so no ICP trimming, which on a flat face
  // would drop the outline pairs that stop the model sliding.
  FemServerConfig c = Config();
  c.alignment.icp.trim_fraction = 0.0;
  c.object.X_GM.translation() += Eigen::Vector3d(0.02, 0.015, -0.015);
  TrackedModel model(c);
  const double before = (Features(truth) - [&] {
    TrackedModel probe(c);
    probe.Step(0.0, Robot(0.0), nullptr);
    return Features(probe);
  }()).colwise().norm().maxCoeff();
  ASSERT_GT(before, 0.02);
  double t = 0.0;
  for (; t < 3.0 && model.phase() != ModelPhase::kRunning; t += model.h()) {
    RobotSample robot = Robot(t);
    cloud.received = t;
    model.Step(t, robot, &cloud);
  }
  ASSERT_EQ(model.phase(), ModelPhase::kRunning) << "not aligned within 3 s";
  EXPECT_LT(t, 1.0) << "alignment took " << t << " s";
  t = RunFor(&model, t, 1.0, Robot(t), &cloud);
  const double after = (Features(truth) - Features(model)).colwise().norm().maxCoeff();
  EXPECT_LT(after, 0.004) << "feature error " << before << " -> " << after << " m";
  EXPECT_EQ(model.Step(t, Robot(t), &cloud).status, ModelStatus::kTracked);
}

// The object at rest, twice as stiff as the model: the cloud holds the softer
// model off its own rest shape. gamma (eq. 22), the features' velocity with
// the gripper still, must then be ~0; the object alone would spring back to
// its own sag, a phantom motion the controller would fight (gamma_from).
TEST(TrackedModel, AModelHeldOffItsRestShapeByTheCloudPredictsNoPhantomMotion) {
  FemServerConfig truth_config = Config();
  truth_config.alignment.enabled = false;
  truth_config.object.params.young_modulus *= 2.0;
  TrackedModel truth(truth_config);
  RunFor(&truth, 0.0, 2.0, Robot(0.0), nullptr);
  CloudSample cloud;
  cloud.p_CY = fem::test::SampleVisibleCloud(truth.data()->x, truth.surface(), 5000, 0.0, 11);
  cloud.seq = 1;
  std::map<std::string, double> gamma;
  for (const std::string from : {"held", "object", "tracking"}) {
    FemServerConfig c = Config();
    c.alignment.enabled = false;
    c.gamma_from = from;
    TrackedModel model(c);
    RunFor(&model, 0.0, 3.0, Robot(0.0), &cloud);
    gamma[from] = model.data()->gamma.cwiseAbs().maxCoeff();
    std::printf("gamma_from %-8s: max |gamma| %.3f mm/s at rest\n", from.c_str(), 1e3 * gamma[from]);
  }
  EXPECT_LT(gamma["held"], 0.001);                  // < 1 mm/s
  EXPECT_LT(gamma["held"], 0.2 * gamma["object"]);  // the phantom is gone
}

// The object is the model itself (same mesh and material), carried at
// 10 cm/s across the view, its cloud sampled each step from the state the
// step moves to. Springs with isotropic stiffness in A_D anchor every
// paired surface point where the step started: a drag that made the model
// trail the object. Along their pairs only (slide_along_surface), the model
// keeps up.
// The largest feature error while the gripper carries the object at 10 cm/s
// across the camera's view, the cloud sampled from a true copy each step.
double TrailWhileCarried(const FemServerConfig& base, double stiffness, bool slide) {
  FemServerConfig c = base;
  c.alignment.enabled = false;
  TrackedModel truth(c);
  c.tracking.stiffness = stiffness;
  c.tracking.slide_along_surface = slide;
  TrackedModel model(c);
  const double v = 0.1;  // m/s along x_C
  auto robot_at = [&](double t) {
    RobotSample r = Robot(t, Eigen::Vector3d(0.05 + v * std::max(0.0, t - 1.0), 0.0, 0.5));
    if (t >= 1.0) r.V_G_C(0) = v;
    return r;
  };
  CloudSample cloud;
  double worst = 0.0;
  int step = 0;
  for (double t = 0.0; t < 2.0; t += model.h(), ++step) {
    const RobotSample robot = robot_at(t);
    truth.Step(t, robot, nullptr);
    cloud.p_CY = fem::test::SampleVisibleCloud(truth.data()->x, truth.surface(), 3000, 0.0005, 100 + step);
    cloud.seq = step;
    cloud.received = t;
    model.Step(t, robot, &cloud);
    if (t > 1.3) worst = std::max(worst, (Features(truth) - Features(model)).colwise().norm().maxCoeff());
  }
  std::printf("stiffness %.0f N/m, slide_along_surface %d: feature error while carried at 10 cm/s: max %.2f mm\n",
              stiffness, slide, 1e3 * worst);
  return worst;
}

TEST(TrackedModel, ACarriedObjectIsTrackedWithoutTrailingIt) {
  // The pairs are found on the model moved with the gripper over the step,
  // where the cloud was moved. Found on the step's start state, the springs'
  // stiffness held the model one step behind: 4.4 mm of trail with
  // isotropic springs, and more the stiffer they were.
  const FemServerConfig c = Config();
  const double isotropic = TrailWhileCarried(c, c.tracking.stiffness, false);
  const double stiff = TrailWhileCarried(c, 4 * c.tracking.stiffness, false);
  const double slide = TrailWhileCarried(c, c.tracking.stiffness, true);
  EXPECT_LT(isotropic, 0.001);  // measured 0.28 mm (4.38 mm before)
  EXPECT_LT(stiff, 0.001);     // measured 0.48 mm (9.35 mm before)
  EXPECT_LT(slide, 0.002);  // measured 0.53 mm (1.15 mm before)
}

// threads: 2 splits the element pass, the factorisations and the solves of
// each step over a helper thread; the carried, tracked object must come out
// as with one thread, to the round-off of the two lanes' order of sums.
TEST(TrackedModel, TwoThreadsTrackTheCarriedObjectAsOneDoes) {
  FemServerConfig c = Config();
  c.alignment.enabled = false;
  TrackedModel truth(c);
  TrackedModel one(c);
  c.threads = 2;
  TrackedModel two(c);
  CloudSample cloud;
  int step = 0;
  for (double t = 0.0; t < 1.5; t += one.h(), ++step) {
    RobotSample robot = Robot(t, Eigen::Vector3d(0.05 + 0.1 * std::max(0.0, t - 0.5), 0.0, 0.5));
    if (t >= 0.5) robot.V_G_C(0) = 0.1;
    truth.Step(t, robot, nullptr);
    cloud.p_CY = fem::test::SampleVisibleCloud(truth.data()->x, truth.surface(), 3000, 0.0005, 100 + step);
    cloud.seq = step;
    cloud.received = t;
    const StepReport& r1 = one.Step(t, robot, &cloud);
    const StepReport& r2 = two.Step(t, robot, &cloud);
    ASSERT_EQ(r1.status, r2.status) << "step " << step;
  }
  ASSERT_NE(two.data()->worker.get(), nullptr);
  ASSERT_TRUE(two.model()->symbolic().parallel());  // the factor's two lanes ran too
  EXPECT_EQ(one.data()->worker.get(), nullptr);
  const fem::FemData& a = *one.data();
  const fem::FemData& b = *two.data();
  // Measured: 4e-17, 2e-14, 3e-15 m/s, 4e-14.
  EXPECT_LT((a.x - b.x).norm(), 1e-12 * a.x.norm());
  EXPECT_LT((a.J_D - b.J_D).norm(), 1e-11 * a.J_D.norm());
  EXPECT_LT((a.gamma - b.gamma).norm(), 1e-11 * (a.gamma.norm() + 1e-3));
  EXPECT_LT((a.J_S - b.J_S).norm(), 1e-11 * a.J_S.norm());
  EXPECT_GT(a.J_D.norm(), 0.1);  // a model that holds something
}

TEST(TrackedModel, AStepThatBlowsUpIsUndoneAndNeverPublishedAsValid) {
  FemServerConfig c = Config();
  c.alignment.enabled = false;
  TrackedModel model(c);
  double t = RunFor(&model, 0.0, 0.5, Robot(0.0), nullptr);
  // The gripper "jumps" 2 m in one step (a calibration change, a glitch):
  // the nodes it holds would move at 60 m/s.
  const RobotSample far = Robot(t, Eigen::Vector3d(2.05, 0.0, 0.5));
  bool saw_recovered = false;
  for (int k = 0; k < 6; ++k, t += model.h()) {
    RobotSample robot = far;
    robot.received = t;
    const StepReport& r = model.Step(t, robot, nullptr);
    deformation_model_t m{};
    DeformationModelToMessage(model, r, robot, 0.001, &m);
    for (int i = 0; i < m.n3; ++i) {
      EXPECT_TRUE(std::isfinite(m.gamma[i]));
      for (int j = 0; j < 6; ++j) EXPECT_TRUE(std::isfinite(m.J_D[i][j]));
    }
    if (r.status == ModelStatus::kRecovered) {
      saw_recovered = true;
      EXPECT_FALSE(m.valid);
    }
    EXPECT_TRUE(model.data()->x.allFinite());
  }
  EXPECT_TRUE(saw_recovered);
  EXPECT_GE(model.resets(), 1);
  // Put back at rest in the gripper, it runs normally from there.
  const StepReport& r = model.Step(t, [&] { RobotSample robot = far; robot.received = t; return robot; }(), nullptr);
  EXPECT_TRUE(r.valid);
  EXPECT_NEAR((model.data()->X_WG.translation() - far.X_CG.translation()).norm(), 0.0, 0.01);
}

TEST(TrackedModel, StaleRobotStateMakesTheModelInvalid) {
  FemServerConfig c = Config();
  c.alignment.enabled = false;
  TrackedModel model(c);
  const double t = RunFor(&model, 0.0, 0.3, Robot(0.0), nullptr);
  RobotSample old = Robot(0.0);
  old.received = t - 1.0;
  const StepReport& r = model.Step(t, old, nullptr);
  EXPECT_FALSE(r.valid);
  deformation_model_t m{};
  DeformationModelToMessage(model, r, old, 0.001, &m);
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(m.J_D[0][0], 0.0);
}

}  // namespace
}  // namespace femservo
