// The controller process against fake marker_tracker, fem_server and robot_bridge.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/control_status_t.hpp"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

// Publishes FEATURE_POINTS, DEFORMATION_MODEL and ROBOT_STATE at 50 Hz until stopped.
class FakeInputs {
 public:
  explicit FakeInputs(LcmNode& node) : node_(node), thread_([this] { Run(); }) {}
  ~FakeInputs() {
    stop_ = true;
    thread_.join();
  }
  std::atomic<bool> features_on{true};
  std::atomic<bool> model_valid{true};

 private:
  void Run() {
    int64_t seq = 0;
    while (!stop_) {
      const int64_t now = WallUtime();
      if (features_on) {
        feature_points_t f{};
        f.header = {now, seq, "C"};
        f.source_seq = seq;
        f.n = 1;
        f.ids = {5};
        f.n3 = 3;
        f.p_C = {0.02, 0.0, 0.5};
        f.valid = {true};
        f.quality = {1.0f};
        node_.Publish("FEATURE_POINTS", f);
      }
      deformation_model_t m{};
      m.header = {now, seq, "C"};
      m.n_features = 1;
      m.feature_ids = {5};
      m.n3 = 3;
      m.J_D.assign(3, std::vector<double>(6, 0.0));
      m.J_S.assign(3, std::vector<double>(6, 0.0));
      for (int i = 0; i < 3; ++i) m.J_D[i][i] = m.J_S[i][i] = 1.0;
      m.gamma = {0.0, 0.01, 0.0};
      m.x_f = {0.02, 0.0, 0.5};
      m.h = 1.0 / 30;
      m.status = deformation_model_t::STATUS_TRACKED;
      m.valid = model_valid;
      node_.Publish("DEFORMATION_MODEL", m);
      robot_state_t rs{};
      rs.header = {now, seq, "B"};
      rs.session = 42;
      rs.last_cmd_seq = -1;
      node_.Publish("ROBOT_STATE", rs);
      ++seq;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  LcmNode& node_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

task_t StartTask() {
  task_t t{};
  t.header = {WallUtime(), 0, "C"};
  t.task_id = 17;
  t.action = task_t::ACTION_START;
  t.n_features = 1;
  t.feature_ids = {5};
  t.n_steps = 1;
  t.n_targets = 3;
  t.targets_C = {0.0, 0.0, 0.5};
  t.tolerance = 0.002;
  t.hold = 0.5;
  return t;
}

TEST(ControllerProcess, CommandsEq26ThenStopsWhenFeaturesGoStale) {
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<gripper_cmd_t> cmds(test.node, "GRIPPER_CMD");
  Collector<control_status_t> status(test.node, "CONTROL_STATUS");
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess controller({BinaryPath("femservo_controller"), "--lcm-url", url});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 20.0)) << controller.output();
  FakeInputs inputs(test.node);

  // Without a task: explicit stops only.
  ASSERT_TRUE(cmds.WaitForCount(10, 10.0));
  for (const gripper_cmd_t& c : cmds.messages()) EXPECT_TRUE(c.stop);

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

TEST(ControllerProcess, InvalidModelAndBadMessagesNeverMove) {
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<gripper_cmd_t> cmds(test.node, "GRIPPER_CMD");
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TestProcess controller({BinaryPath("femservo_controller"), "--lcm-url", url});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 20.0)) << controller.output();
  FakeInputs inputs(test.node);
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
  test.node.Publish("TASK", nan_task);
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
