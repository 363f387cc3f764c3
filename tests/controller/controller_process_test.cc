// The controller process against fake marker_tracker, fem_server and robot_bridge.
#include <atomic>
#include <string>
#include <vector>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/control_status_t.hpp"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/fake_servo_inputs.h"
#include "tests/harness/test_key.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

task_t StartTask() { return FakeServoInputs::StartTask(); }

/// A real controller on a fresh URL and collectors of what it sends; the
/// process is stopped before the node and the collectors go.
class ControllerProcess : public ::testing::Test {
 protected:
  ControllerProcess() { test.node.Start(); }
  void SetUp() override { ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 20.0)) << controller.output(); }
  const std::string url = UniqueLcmUrl();
  TestNode test{url};
  Collector<gripper_cmd_t> cmds{test.node, "GRIPPER_CMD"};
  Collector<control_status_t> status{test.node, "CONTROL_STATUS"};
  Collector<heartbeat_t> heartbeats{test.node, "HEARTBEAT"};
  TestProcess controller{{BinaryPath("femservo_controller"), "--lcm-url", url}};
};

TEST_F(ControllerProcess, CommandsEq26ThenStopsWhenFeaturesGoStale) {
  FakeServoInputs inputs(test.node, /*robot_session=*/42);

  // Without a task: explicit stops only.
  ASSERT_TRUE(cmds.WaitForCount(10, 10.0));
  for (const gripper_cmd_t& c : cmds.messages()) EXPECT_TRUE(c.stop);
  // A task whose features are not measured yet would be refused ("not seen").
  ASSERT_TRUE(status.WaitForCount(1, 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  test.node.Publish("TASK", StartTask());
  ASSERT_TRUE(cmds.WaitFor([](const std::vector<gripper_cmd_t>& all) { return !all.empty() && !all.back().stop; }, 10.0))
      << controller.output();
  const gripper_cmd_t moving = cmds.messages().back();
  EXPECT_NEAR(moving.v[0], -1.5 * 0.02, 1e-9);  // -lambda e
  EXPECT_NEAR(moving.v[1], -0.01, 1e-9);        // -gamma
  EXPECT_EQ(moving.session, 42);
  EXPECT_GE(moving.source_seq, 0);
  EXPECT_EQ(moving.twist_frame, gripper_cmd_t::FRAME_C);
  ASSERT_TRUE(status.WaitFor([](const std::vector<control_status_t>& s) {
    return !s.empty() && s.back().task_id == 17 && s.back().state == control_status_t::STATE_RUNNING;
  }, 10.0));
  EXPECT_NEAR(status.messages().back().error_norm, 0.02, 1e-9);

  // The marker tracker dies: within max_feature_age (0.15 s) plus margins, explicit stops.
  inputs.features_on = false;
  const double t0 = MonotonicSeconds();
  ASSERT_TRUE(status.WaitFor([](const std::vector<control_status_t>& s) {
    return !s.empty() && s.back().reason == "feature points stale";
  }, 10.0));
  EXPECT_LT(MonotonicSeconds() - t0, 2.0);
  cmds.Clear();
  ASSERT_TRUE(cmds.WaitForCount(5, 5.0));
  for (const gripper_cmd_t& c : cmds.messages()) {
    EXPECT_TRUE(c.stop);
    EXPECT_EQ(c.v[0], 0.0);
  }
  EXPECT_TRUE(WaitForHeartbeat(heartbeats, "controller", 5.0,
                               [](const heartbeat_t& h) { return h.state == heartbeat_t::STATE_DEGRADED; }));
  EXPECT_EQ(controller.Stop(), 0);
}

TEST_F(ControllerProcess, AMarkerLostForHalfASecondMidTaskNeitherStopsNorEndsTheTask) {
  // The feature sits at its target (the fakes do not move): the task holds
  // 1.5 s; 0.3 s into it the marker is lost for 0.5 s. The model stands in
  // for it: no stop, and the task is done.
  FakeServoInputs inputs(test.node, /*robot_session=*/42);
  ASSERT_TRUE(status.WaitForCount(1, 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  task_t hold = StartTask();
  hold.targets_C = {0.021, 0.0, 0.5};  // 1 mm from the feature
  hold.hold = 1.5;
  test.node.Publish("TASK", SignedWithHostKey(hold));
  ASSERT_TRUE(status.WaitFor(
      [](const std::vector<control_status_t>& s) {
        return !s.empty() && s.back().task_id == 17 && s.back().state == control_status_t::STATE_RUNNING;
      },
      10.0))
      << controller.output();
  cmds.Clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  inputs.feature_valid = false;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  inputs.feature_valid = true;
  ASSERT_TRUE(status.WaitFor(
      [](const std::vector<control_status_t>& s) {
        return !s.empty() && s.back().task_id == 17 && s.back().state == control_status_t::STATE_DONE;
      },
      10.0))
      << controller.output();
  bool predicted = false;
  for (const control_status_t& s : status.messages()) {
    predicted |= s.reason.find("predicted by the model: feature 5") != std::string::npos;
  }
  EXPECT_TRUE(predicted) << "the status never said the model stood in";
  int stops = 0;
  for (const gripper_cmd_t& c : cmds.messages()) stops += c.stop;
  EXPECT_EQ(stops, 0) << "of " << cmds.messages().size() << " commands while the task ran";
  EXPECT_EQ(controller.Stop(), 0);
}

TEST_F(ControllerProcess, AModelWithoutJSRunsTheTaskUnchecked) {
  // fem_server with compute_J_S: false sends J_S all zero. A task 5 cm off
  // then runs, its feasibility not checked; a zero J_S used to predict that
  // no gripper motion reaches it and refuse it.
  FakeServoInputs inputs(test.node, /*robot_session=*/42);
  inputs.with_J_S = false;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the controller has the model
  task_t far = StartTask();
  far.targets_C[0] = 0.07;  // 5 cm from the feature at x = 0.02
  test.node.Publish("TASK", SignedWithHostKey(far));
  ASSERT_TRUE(cmds.WaitFor([](const std::vector<gripper_cmd_t>& all) { return !all.empty() && !all.back().stop; }, 10.0))
      << controller.output();
  EXPECT_NEAR(cmds.messages().back().v[0], 1.5 * 0.05, 1e-9);  // -lambda e
  ASSERT_TRUE(status.WaitFor([](const std::vector<control_status_t>& s) {
    return !s.empty() && s.back().task_id == 17 && s.back().state == control_status_t::STATE_RUNNING;
  }, 10.0)) << controller.output();
  EXPECT_EQ(status.messages().back().predicted_residual, -1.0);
  EXPECT_EQ(controller.Stop(), 0);
}

TEST_F(ControllerProcess, InvalidModelAndBadMessagesNeverMove) {
  FakeServoInputs inputs(test.node, /*robot_session=*/42);
  inputs.model_valid = false;
  test.node.Publish("TASK", StartTask());
  // A model whose sizes disagree, a task with a NaN target, a wrong frame.
  deformation_model_t bad{};
  bad.header = {WallUtime(), 0, "C"};
  bad.n_features = 2;
  bad.n3 = 3;
  bad.feature_ids = {5, 6};
  bad.J_D.assign(3, std::vector<double>(6, 0.0));
  bad.J_S.assign(3, std::vector<double>(6, 0.0));
  bad.gamma = {0, 0, 0};
  bad.x_f = {0, 0, 0};
  bad.h = 0.03;
  test.node.Publish("DEFORMATION_MODEL", bad);
  task_t nan_task = StartTask();
  nan_task.targets_C[1] = std::nan("");
  test.node.Publish("TASK", SignedWithHostKey(nan_task));
  feature_points_t wrong_frame{};
  wrong_frame.header = {WallUtime(), 0, "B"};
  test.node.Publish("FEATURE_POINTS", wrong_frame);
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 10.0, [](const heartbeat_t& h) { return h.rejected >= 3; }))
      << controller.output();
  cmds.Clear();
  ASSERT_TRUE(cmds.WaitForCount(20, 10.0));
  for (const gripper_cmd_t& c : cmds.messages()) EXPECT_TRUE(c.stop);
  EXPECT_TRUE(controller.running());
  EXPECT_EQ(controller.Stop(), 0);
}

}  // namespace
}  // namespace femservo::testing
