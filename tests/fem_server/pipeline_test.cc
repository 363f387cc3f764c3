// The whole simulated chain with real processes: robot_bridge (sim) ->
// sim_world -> camera_capture (sim render) -> segmenter -> fem_server, and a
// fake controller moving the gripper. The model starts 3 cm off (a wrong
// grasp X_GM), must come onto the true object within 1 s of its first cloud,
// follow it within 5 mm while the gripper moves 10 cm in 1 s, go untracked
// when the clouds stop and re-lock when they come back.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/deformation_model_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/sim_object_truth_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/arm_bridge.h"
#include "tests/harness/fake_controller.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

/// The bridge's latest mode and fault, from ROBOT_STATE.
class BridgeMode {
 public:
  void Set(const robot_state_t& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    mode_ = s.mode;
    fault_ = s.fault;
  }
  bool Commandable() {
    std::lock_guard<std::mutex> lock(mutex_);
    return mode_ == robot_state_t::MODE_ARMED || mode_ == robot_state_t::MODE_RUNNING;
  }
  std::string Describe() {
    std::lock_guard<std::mutex> lock(mutex_);
    return "mode " + std::to_string(mode_) + ", fault '" + fault_ + "'";
  }

 private:
  std::mutex mutex_;
  int mode_ = -1;
  std::string fault_;
};

/// Feature error of each model message: the largest distance between a
/// model feature and the true marker of the same id, the truth interpolated
/// linearly to the model's stamp. Negative when no truth brackets it.
class FeatureErrors {
 public:
  explicit FeatureErrors(const std::vector<sim_object_truth_t>& truth) : truth_(truth) {}
  double Of(const deformation_model_t& m) const {
    auto later = std::lower_bound(truth_.begin(), truth_.end(), m.header.utime,
                                  [](const sim_object_truth_t& t, int64_t u) { return t.header.utime < u; });
    if (later == truth_.begin() || later == truth_.end()) return -1.0;
    const sim_object_truth_t& b = *later;
    const sim_object_truth_t& a = *(later - 1);
    const double s = static_cast<double>(m.header.utime - a.header.utime) /
                     static_cast<double>(std::max<int64_t>(1, b.header.utime - a.header.utime));
    double worst = 0.0;
    for (int k = 0; k < m.n_features; ++k) {
      for (int j = 0; j < a.n_markers; ++j) {
        if (a.marker_ids[j] != m.feature_ids[k]) continue;
        double d2 = 0.0;
        for (int i = 0; i < 3; ++i) {
          const double truth = (1 - s) * a.markers_C[3 * j + i] + s * b.markers_C[3 * j + i];
          d2 += std::pow(m.x_f[3 * k + i] - truth, 2);
        }
        worst = std::max(worst, std::sqrt(d2));
      }
    }
    return worst;
  }

 private:
  const std::vector<sim_object_truth_t>& truth_;
};

std::vector<deformation_model_t> Between(const std::vector<deformation_model_t>& all, int64_t from, int64_t to) {
  std::vector<deformation_model_t> out;
  for (const deformation_model_t& m : all) {
    if (m.header.utime >= from && m.header.utime <= to) out.push_back(m);
  }
  return out;
}

TEST(FemServerPipeline, AlignsTracksAMovingObjectLosesTheCloudAndRelocks) {
  const std::string root = FEMSERVO_SOURCE_DIR;
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  {
    std::ofstream cfg(dir.File("fem_server.yaml"));
    // The configured grasp is 2.9 cm off the sim's true one (config/sim_world.yaml:
    // translation [-0.10, -0.02, 0.03], the same rotation).
    cfg << "object:\n  X_GM: {translation: [-0.08, -0.005, 0.015], rpy: [-1.5707963, 0, 0]}\n";
  }
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  Collector<deformation_model_t> models(test.node, "DEFORMATION_MODEL");
  Collector<sim_object_truth_t> truth(test.node, "SIM_OBJECT_TRUTH");
  FakeController controller(test.node, "controller");
  BridgeMode bridge_mode;
  test.node.Subscribe<robot_state_t>("ROBOT_STATE", [&](const robot_state_t& s, const RxInfo&) {
    controller.session = s.session;
    bridge_mode.Set(s);
  });
  const auto receiving = test.node.StartReceiving();  // stops before `controller` dies

  TestProcess bridge({BinaryPath("femservo_robot_bridge"), "--config", root + "/config/robot_bridge.yaml", "--lcm-url", url});
  TestProcess world({BinaryPath("femservo_sim_world"), "--config", root + "/config/sim_world.yaml", "--lcm-url", url});
  TestProcess camera({BinaryPath("femservo_camera_capture"), "--lcm-url", url});
  TestProcess segmenter({BinaryPath("femservo_segmenter"), "--lcm-url", url});
  TestProcess server({BinaryPath("femservo_fem_server"), "--config", dir.File("fem_server.yaml"), "--lcm-url", url});
  auto outputs = [&] {
    return "--- fem_server\n" + server.output() + "--- segmenter\n" + segmenter.output() + "--- camera\n" +
           camera.output() + "--- sim_world\n" + world.output();
  };

  // 1. Alignment: from the first model step that used a cloud to the first
  // step from which every later one is within 5 mm.
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "fem_server", 90.0, [](const heartbeat_t& h) {
    return h.state == heartbeat_t::STATE_RUNNING;
  })) << outputs();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  {
    const std::vector<deformation_model_t> all = models.messages();
    const std::vector<sim_object_truth_t> t = truth.messages();
    const FeatureErrors errors(t);
    auto first_cloud = std::find_if(all.begin(), all.end(), [](const deformation_model_t& m) { return m.cloud_seq >= 0; });
    ASSERT_NE(first_cloud, all.end());
    int64_t locked = -1;
    for (auto it = first_cloud; it != all.end(); ++it) {
      const double e = errors.Of(*it);
      if (e < 0) continue;
      if (e > 0.005) locked = -1;
      else if (locked < 0) locked = it->header.utime;
    }
    if (locked < 0) {
      for (auto it = first_cloud; it != all.end(); ++it) {
        std::printf("model t=%.3f status %d cloud %lld residual %.2f mm error %.2f mm\n",
                    1e-6 * static_cast<double>(it->header.utime - first_cloud->header.utime), it->status,
                    static_cast<long long>(it->cloud_seq), 1e3 * it->tracking_residual, 1e3 * errors.Of(*it));
      }
    }
    ASSERT_GE(locked, 0) << "never within 5 mm\n" << outputs();
    const double recovery = 1e-6 * static_cast<double>(locked - first_cloud->header.utime);
    std::printf("FIGURE alignment from 2.9 cm: within 5 mm %.2f s after the first cloud\n", recovery);
    EXPECT_LE(recovery, 1.0);
  }

  // 2. The gripper moves 10 cm along x_C in 1 s.
  const int64_t move_start = WallUtime();
  {
    // The error at rest before it: the model's static mismatch, which the
    // errors while moving include.
    const std::vector<sim_object_truth_t> t = truth.messages();
    const FeatureErrors errors(t);
    double sum_sq = 0;
    int n = 0;
    for (const deformation_model_t& m : Between(models.messages(), move_start - 500'000, move_start)) {
      const double e = errors.Of(m);
      if (e < 0) continue;
      sum_sq += e * e;
      ++n;
    }
    std::printf("FIGURE feature error at rest before the move: rms %.2f mm over %d steps\n",
                1e3 * std::sqrt(sum_sq / std::max(1, n)), n);
  }
  // The bridge auto-armed at start; a stall of this 2-core host longer than
  // its 50 ms command timeout during the long warm-up faults it (as it
  // should), and the move would then not happen. Re-arm then, and say so.
  if (!bridge_mode.Commandable()) {
    std::printf("FIGURE the bridge stopped before the move (%s); re-arming\n", bridge_mode.Describe().c_str());
    Collector<robot_state_t> states(test.node, "ROBOT_STATE");
    ASSERT_GT(ArmBridge(test.node, states, "controller", 10.0), 0) << bridge_mode.Describe();
  }
  controller.vx = 0.1;
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  controller.vx = 0.0;
  const int64_t move_end = WallUtime();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  {
    const std::vector<deformation_model_t> moving = Between(models.messages(), move_start, move_end + 1'000'000);
    const std::vector<sim_object_truth_t> t = truth.messages();
    const FeatureErrors errors(t);
    ASSERT_GT(moving.size(), 15u);  // 60 at 30 Hz; fewer when this 2-core host is loaded
    double worst = 0, sum_sq = 0;
    double phase_worst[2] = {0, 0}, phase_sq[2] = {0, 0};
    int phase_n[2] = {0, 0};
    int n = 0;
    for (const deformation_model_t& m : moving) {
      const double e = errors.Of(m);
      if (e < 0) continue;
      EXPECT_EQ(m.status, deformation_model_t::STATUS_TRACKED);
      worst = std::max(worst, e);
      sum_sq += e * e;
      ++n;
      const int phase = m.header.utime <= move_end ? 0 : 1;  // moving, or the second after it stopped
      phase_worst[phase] = std::max(phase_worst[phase], e);
      phase_sq[phase] += e * e;
      ++phase_n[phase];
    }
    for (int phase : {0, 1}) {
      std::printf("FIGURE %s: max %.2f mm, rms %.2f mm over %d steps\n",
                  phase == 0 ? "while moving" : "the second after it stopped", 1e3 * phase_worst[phase],
                  1e3 * std::sqrt(phase_sq[phase] / std::max(1, phase_n[phase])), phase_n[phase]);
    }
    // How far the gripper really went.
    const double dx = moving.back().X_CG[3] - moving.front().X_CG[3];
    std::printf("FIGURE gripper moved %.3f m; feature error over %d steps: max %.2f mm, rms %.2f mm\n", dx, n,
                1e3 * worst, 1e3 * std::sqrt(sum_sq / std::max(1, n)));
    EXPECT_GT(dx, 0.08) << "bridge: " << bridge_mode.Describe();
    // Issue 6 asks for 5 mm. Measured 2.6-3.4 mm max, 2.3-2.9 mm RMS
    // while moving and in the second after (8 runs, 3 of them with both
    // cores loaded), on a floor of 2.1-2.9 mm at rest (the model 30 % softer than the truth). It was
    // 4.7-12 mm before the cloud was carried to the step's end pose
    // (TrackedModel::GripperPoseAfterStep), and 4.9-5.6 mm until the
    // tracking pairs were found on the model moved there too
    // (TrackedModel::ApplyTracking).
    EXPECT_LE(worst, 0.005) << outputs();
    EXPECT_LE(std::sqrt(sum_sq / std::max(1, n)), 0.004) << outputs();
  }

  // 3. The clouds stop (the segmenter stalls), then come back.
  segmenter.Signal(SIGSTOP);
  const int64_t lost = WallUtime();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  segmenter.Signal(SIGCONT);
  const int64_t back = WallUtime();
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  {
    const std::vector<deformation_model_t> all = models.messages();
    const std::vector<deformation_model_t> during = Between(all, lost + 700'000, back);
    ASSERT_FALSE(during.empty());
    for (const deformation_model_t& m : during) {
      EXPECT_EQ(m.status, deformation_model_t::STATUS_UNTRACKED);
      for (int i = 0; i < m.n3; ++i) ASSERT_TRUE(std::isfinite(m.x_f[i]) && std::isfinite(m.gamma[i]));
    }
    const std::vector<deformation_model_t> after = Between(all, back + 1'000'000, WallUtime());
    ASSERT_FALSE(after.empty());
    const std::vector<sim_object_truth_t> t = truth.messages();
    const FeatureErrors errors(t);
    for (const deformation_model_t& m : after) {
      EXPECT_EQ(m.status, deformation_model_t::STATUS_TRACKED);
      const double e = errors.Of(m);
      if (e >= 0) {
        EXPECT_LE(e, 0.005);
      }
    }
  }
  EXPECT_EQ(server.Stop(), 0) << server.output();
}

}  // namespace
}  // namespace femservo::testing
