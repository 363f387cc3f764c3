// Every task ends: done, or failed with one of TaskFailure's reasons
// (ServoController with synthetic inputs; the closed-loop simulator's tests
// show the same on the whole system).
#include <gtest/gtest.h>

#include "controller/servo_controller.h"

namespace femservo::control {
namespace {

FeatureMeasurement Features(double t, const Eigen::Vector3d& p, bool valid = true) {
  FeatureMeasurement f;
  f.received = t;
  f.ids = {9};
  f.p_C = p;
  f.valid = {static_cast<char>(valid)};
  return f;
}

ModelSnapshot Model(double t, const Eigen::Vector3d& x_f = Eigen::Vector3d(0.0, 0.0, 0.5)) {
  ModelSnapshot m;
  m.received = t;
  m.valid = m.tracked = m.has_J_S = true;
  m.ids = {9};
  m.J_D = Eigen::MatrixXd::Zero(3, 6);
  m.J_D.leftCols(3).setIdentity();
  m.J_S = m.J_D;
  m.gamma = Eigen::Vector3d::Zero();
  m.x_f = x_f;
  return m;
}

TaskSpec Task(const Eigen::Vector3d& target = Eigen::Vector3d(0.0, 0.0, 0.5)) {
  TaskSpec s;
  s.feature_ids = {9};
  s.targets = {target};
  return s;
}

TEST(TaskEnd, AFeatureNeverSeenOrNoModelRefusesTheTaskNamingIt) {
  ServoController c(ServoParams{});
  c.StartTask(Task(), Features(0.0, {0.02, 0, 0.5}, false), Model(0.0), 0.0);
  EXPECT_EQ(c.task().failure(), TaskFailure::kNotSeen);
  EXPECT_EQ(c.task().reason(), "not seen: feature 9 is not measured (invalid)");
  FeatureMeasurement other = Features(0.0, {0.02, 0, 0.5});
  other.ids = {3};
  c.StartTask(Task(), other, Model(0.0), 0.0);
  EXPECT_EQ(c.task().reason(), "not seen: feature 9 is not in FEATURE_POINTS");
  ModelSnapshot invalid = Model(0.0);
  invalid.valid = false;
  c.StartTask(Task(), Features(0.0, {0.02, 0, 0.5}), invalid, 0.0);
  EXPECT_EQ(c.task().failure(), TaskFailure::kModelNotReady);
  EXPECT_NE(c.task().reason().find("not aligned"), std::string::npos) << c.task().reason();
}

TEST(TaskEnd, AShortLossIsBridgedByTheModelAndALongOneFails) {
  ServoParams p;
  p.max_feature_loss = 0.5;
  ServoController c(p);
  const Eigen::Vector3d node(0.01, 0.0, 0.49);  // the model's node, 1 cm from the marker
  c.StartTask(Task(), Features(0.0, {0.02, 0, 0.5}), Model(0.0, node), 0.0);
  ASSERT_TRUE(c.task().active()) << c.task().reason();
  ASSERT_TRUE(c.Cycle(0.0, 0.016, Features(0.0, {0.02, 0, 0.5}), Model(0.0, node)).motion);
  // Lost: the model's node has moved 5 mm; the stand-in moves with it.
  const Eigen::Vector3d moved = node + Eigen::Vector3d(-0.005, 0, 0);
  const ServoCommand& bridged = c.Cycle(0.3, 0.016, Features(0.3, {0, 0, 0}, false), Model(0.3, moved));
  ASSERT_TRUE(bridged.motion) << bridged.reason;
  EXPECT_NEAR(bridged.control->error(0), 0.015, 1e-12);  // (node + 5 mm move) + 1 cm offset - target
  EXPECT_NE(std::string(bridged.reason).find("predicted by the model: feature 9 (0.30 s)"), std::string::npos);
  const ServoCommand& failed = c.Cycle(0.6, 0.016, Features(0.6, {0, 0, 0}, false), Model(0.6, moved));
  EXPECT_FALSE(failed.motion);
  EXPECT_EQ(c.task().failure(), TaskFailure::kFeatureLost);
  EXPECT_EQ(c.task().reason().rfind("feature lost: feature 9 unmeasured for 0.60 s", 0), 0u) << c.task().reason();
}

TEST(TaskEnd, InputsThatStayStaleOrInvalidEndTheTask) {
  ServoParams p;
  p.input_loss_after = 0.5;
  ServoController c(p);
  c.StartTask(Task(), Features(0.0, {0.02, 0, 0.5}), Model(0.0), 0.0);
  EXPECT_STREQ(c.Cycle(0.2, 0.016, Features(0.0, {0.02, 0, 0.5}), Model(0.2)).reason, "feature points stale");
  EXPECT_TRUE(c.task().active());
  c.Cycle(0.71, 0.016, Features(0.0, {0.02, 0, 0.5}), Model(0.71));
  EXPECT_EQ(c.task().failure(), TaskFailure::kFeatureLost);
  EXPECT_EQ(c.task().reason(), "feature lost: feature points stale for 0.50 s");

  c.StartTask(Task(), Features(1.0, {0.02, 0, 0.5}), Model(1.0), 1.0);
  ModelSnapshot invalid = Model(1.0);
  for (double t = 1.0; t < 1.6; t += 0.05) {
    invalid.received = t;
    invalid.valid = false;
    c.Cycle(t, 0.05, Features(t, {0.02, 0, 0.5}), invalid);
  }
  EXPECT_EQ(c.task().failure(), TaskFailure::kModelNotReady);
  EXPECT_EQ(c.task().reason(), "model invalid: deformation model invalid for 0.50 s");
}

TEST(TaskEnd, AModelThatDriftsFromTheMeasurementIsDegradedAndEndsTheTask) {
  ServoController c(ServoParams{});  // 10 mm for 0.5 s
  c.StartTask(Task(), Features(0.0, {0.02, 0, 0.5}), Model(0.0), 0.0);
  // The object moved 25 mm; the model did not follow.
  double t = 0.0;
  for (; t < 2.0 && c.task().active(); t += 0.05) c.Cycle(t, 0.05, Features(t, {0.045, 0, 0.5}), Model(t));
  EXPECT_EQ(c.task().failure(), TaskFailure::kTrackingDegraded);
  EXPECT_NE(c.task().reason().find("feature 9 drifted 25.0 mm from the model (bound 15.1 mm)"), std::string::npos)
      << c.task().reason();
  EXPECT_NEAR(t, 1.05, 0.06);
  // The cloud residual alike, and degraded every other cycle too: half
  // speed while degraded, no stop, and the task ends.
  ServoParams no_stall;
  no_stall.stall_after = 0.0;  // no plant here: the error stays flat
  ServoController r(no_stall);
  const Eigen::Vector3d x(0.02, 0, 0.5);
  r.StartTask(Task(), Features(0.0, x), Model(0.0, x), 0.0);
  ModelSnapshot m = Model(0.0, x);
  int k = 0;
  for (t = 0.0; t < 6.0 && r.task().active(); t += 0.05, ++k) {
    m.received = t;
    m.tracking_residual = k % 2 == 0 ? 0.029 : 0.002;
    const ServoCommand& cmd = r.Cycle(t, 0.05, Features(t, x), m);
    if (!r.task().active()) break;
    ASSERT_TRUE(cmd.motion) << cmd.reason;
    EXPECT_NEAR(cmd.V_G_C(0), (k % 2 == 0 ? 0.5 : 1.0) * -1.5 * 0.02, 1e-9) << t;
  }
  EXPECT_EQ(r.task().failure(), TaskFailure::kTrackingDegraded);
  EXPECT_NEAR(t, 3.9, 0.2);  // 1 s net: 2 s degraded less 1 s of half-rate decay
}

TEST(TaskEnd, TheWorkspaceIsNeverPushedThroughAndAWallIsUnreachable) {
  ServoController c(ServoParams{});  // box x in [0.2, 0.8] in B
  RobotPose robot;
  robot.p_BG = Eigen::Vector3d(0.2, 0.0, 0.3);  // at the x min face
  robot.R_BC = Eigen::Matrix3d::Identity();
  // The target wants -x (into the face) and +y (along it).
  const Eigen::Vector3d x(0.0, 0.0, 0.5), target(-0.05, 0.02, 0.5);
  c.StartTask(Task(target), Features(0.0, x), Model(0.0, x), 0.0);
  double t = 0.0;
  for (; t < 3.0 && c.task().active(); t += 0.05) {
    robot.received = t;
    c.ObserveRobot(robot);
    const ServoCommand& cmd = c.Cycle(t, 0.05, Features(t, x), Model(t, x));
    if (!cmd.motion) break;
    EXPECT_GE(cmd.V_G_C(0), 0.0) << "pushes through the x min face at t = " << t;
    EXPECT_GT(cmd.V_G_C(1), 0.0) << "slides along it";
    EXPECT_NE(std::string(cmd.reason).find("held at the workspace's x min face"), std::string::npos);
  }
  EXPECT_EQ(c.task().failure(), TaskFailure::kUnreachableWorkspace);
  EXPECT_NEAR(t, 1.0, 0.06);
  EXPECT_EQ(c.task().reason().rfind("unreachable: workspace: the gripper is held at the workspace's x min face", 0), 0u)
      << c.task().reason();
}

TEST(TaskEnd, AFlatErrorOutsideTheBandIsInfeasible) {
  ServoController c(ServoParams{});  // 3 s within 1 mm
  const Eigen::Vector3d x(0.02, 0.0, 0.5);
  double t = 0.0;
  c.StartTask(Task(), Features(0.0, x), Model(0.0, x), 0.0);
  for (; t < 5.0 && c.task().active(); t += 0.05) c.Cycle(t, 0.05, Features(t, x), Model(t, x));
  EXPECT_EQ(c.task().failure(), TaskFailure::kInfeasible);
  EXPECT_NEAR(t, 3.05, 0.1);
  EXPECT_EQ(c.task().reason().rfind("infeasible: the error has stayed at 20.0 mm for 3.00 s", 0), 0u)
      << c.task().reason();
}

TEST(TaskEnd, AFeatureTheModelDoesNotCarryEndsTheTask) {
  ServoParams p;
  p.input_loss_after = 0.5;
  ServoController c(p);
  const Eigen::Vector3d x(0.02, 0.0, 0.5);
  c.StartTask(Task(), Features(0.0, x), Model(0.0, x), 0.0);
  ModelSnapshot other = Model(0.0, x);
  other.ids = {4};  // fem_server restarted with another feature list
  double t = 0.0;
  for (; t < 2.0 && c.task().active(); t += 0.05) {
    other.received = t;
    EXPECT_FALSE(c.Cycle(t, 0.05, Features(t, x), other).motion);
  }
  EXPECT_EQ(c.task().failure(), TaskFailure::kModelNotReady);
  EXPECT_EQ(c.task().reason(), "model invalid: feature 9 is not in the model for 0.50 s");
}

TEST(TaskEnd, AStepNotReachedInItsTimeFails) {
  ServoParams p;
  p.max_step_time = 1.0;
  ServoController c(p);
  const Eigen::Vector3d x(0.02, 0.0, 0.5);
  c.StartTask(Task(), Features(0.0, x), Model(0.0, x), 0.0);
  for (double t = 0.0; t < 1.2; t += 0.05) c.Cycle(t, 0.05, Features(t, x), Model(t, x));
  EXPECT_EQ(c.task().failure(), TaskFailure::kTimeout);
  EXPECT_EQ(c.task().reason(), "timeout: step 0 not reached within 1.00 s (max_step_time)");
}

}  // namespace
}  // namespace femservo::control
