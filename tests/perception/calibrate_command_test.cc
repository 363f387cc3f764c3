// femservo calibrate: argument parsing, solving from saved pose pairs (and,
// in CollectsPairsFromLcm, from rendered and detected tag views on LCM), and
// writing X_BC into a YAML config that keeps its other keys; robot_bridge's
// config loads the result, within 2 mm / 0.2 deg of the truth.
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "femservo/robot_state_t.hpp"
#include "perception/sim_camera.h"
#include "procs/robot_bridge/bridge_process_config.h"
#include "procs/runtime/lcm_url.h"
#include "procs/translators/rgbd_frame_translator.h"
#include "tests/harness/process_harness.h"
#include "tests/perception/hand_eye_fixtures.h"
#include "tests/perception/perception_fixtures.h"

namespace femservo::testing {
namespace {

TEST(CalibrateCommand, SolvesSavedPairsAndWritesX_BCKeepingOtherKeys) {
  TempDir dir;
  const Eigen::Isometry3d X_BC = SimX_BC(), X_GT = SimX_GT();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  YAML::Node root;
  for (const Eigen::Isometry3d& X_CT_true : TagPoses(15, 4)) {
    Eigen::Isometry3d X_CT = X_CT_true;  // a detection: 0.5 mm, 0.1 deg noise
    X_CT.translation() += 0.0005 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    X_CT.linear() = X_CT.linear() * Eigen::AngleAxisd(0.1 * M_PI / 180 * noise(rng), Eigen::Vector3d(noise(rng), noise(rng), noise(rng)).normalized()).toRotationMatrix();
    YAML::Node pair;
    pair["X_BG"] = RowMajor(X_BC * X_CT_true * X_GT.inverse());
    pair["X_CT"] = RowMajor(X_CT);
    root["pairs"].push_back(pair);
  }
  std::ofstream(dir.File("pairs.yaml")) << root;
  // A bridge config with its own keys and an old X_BC: calibrate replaces
  // X_BC, keeps the rest, and robot_bridge loads the file unchanged.
  WriteFile(dir.File("robot_bridge.yaml"), "state_rate: 500\nX_BC: {translation: [0, 0, 0], rpy: [0, 0, 0]}\n");

  TestProcess tool({BinaryPath("femservo"), "calibrate", "--pairs-in", dir.File("pairs.yaml"), "--output",
                    dir.File("robot_bridge.yaml")});
  ASSERT_EQ(tool.Wait(60.0), 0) << tool.output();
  EXPECT_NE(tool.output().find("residual"), std::string::npos) << tool.output();
  const BridgeProcessConfig bridge = LoadConfig<BridgeProcessConfig>(dir.File("robot_bridge.yaml"));
  EXPECT_EQ(bridge.state_rate, 500.0);
  const Eigen::Isometry3d got = bridge.core.X_BC;
  const double e_t = (got.translation() - X_BC.translation()).norm();
  const double e_r = Eigen::AngleAxisd(got.linear() * X_BC.linear().transpose()).angle() * 180 / M_PI;
  std::printf("femservo calibrate from 15 noisy pairs: %.2f mm, %.3f deg\n", 1e3 * e_t, e_r);
  EXPECT_LT(e_t, 0.002);
  EXPECT_LT(e_r, 0.2);  // deg: the lab-path issue's 2 mm / 0.2 deg
}

TEST(CalibrateCommand, CollectsPairsFromLcm) {
  // A fake robot (still ROBOT_STATE at each pose) and a fake camera (the tag on
  // the gripper rendered and published as CAMERA_RGBD with the same stamp).
  const std::string url = UniqueLcmUrl();
  TempDir dir;
  TestNode test(url);
  test.node.Start();
  TestNode images(ImageLcmUrl(url));
  images.node.Start();
  TestProcess tool({BinaryPath("femservo"), "calibrate", "--lcm-url", url, "--tag-id", "3", "--tag-size", "0.08",
                    "--samples", "10", "--timeout", "60", "--pairs-out", dir.File("pairs.yaml"), "--output",
                    dir.File("camera.yaml")});
  std::this_thread::sleep_for(std::chrono::seconds(2));  // its subscriptions
  const Eigen::Isometry3d X_BC = SimX_BC(), X_GT = SimX_GT();
  perception::SimCamera cam(perception::SimCameraOptions{});
  int64_t seq = 0;
  for (const Eigen::Isometry3d& X_CT : TagPoses(14, 5)) {
    const Eigen::Isometry3d X_BG = X_BC * X_CT * X_GT.inverse();
    robot_state_t state{};
    state.header.frame = "B";
    state.last_cmd_seq = -1;
    const std::vector<double> x = RowMajor(X_BG);
    std::copy(x.begin(), x.end(), state.X_BG);
    for (int k = 0; k < 4 && tool.running(); ++k) {
      const int64_t now = WallUtime();
      state.header.utime = now;
      state.header.seq = seq;
      test.node.Publish("ROBOT_STATE", state);
      perception::TagPlacement tag;
      tag.id = 3;
      tag.size = 0.08;
      tag.X_CT = X_CT;
      images.node.Publish("CAMERA_RGBD",
                          RgbdImageToMessage(cam.Render(perception::SceneTruth{}, seq++, now, {tag}), {}));
      std::this_thread::sleep_for(std::chrono::milliseconds(80));
    }
  }
  ASSERT_EQ(tool.Wait(60.0), 0) << tool.output();
  const YAML::Node pairs = YAML::LoadFile(dir.File("pairs.yaml"));
  EXPECT_EQ(pairs["pairs"].size(), 10u);
  const Eigen::Isometry3d got = LoadConfig<BridgeProcessConfig>(dir.File("camera.yaml")).core.X_BC;
  const double e_t = (got.translation() - X_BC.translation()).norm();
  const double e_r = Eigen::AngleAxisd(got.linear() * X_BC.linear().transpose()).angle() * 180 / M_PI;
  std::printf("femservo calibrate live, 10 rendered tag poses: %.2f mm, %.3f deg\n", 1e3 * e_t, e_r);
  EXPECT_LT(e_t, 0.002);
  EXPECT_LT(e_r, 0.2);  // deg: the lab-path issue's 2 mm / 0.2 deg
}

TEST(CalibrateCommand, RejectsBadArgumentsAndInputs) {
  TempDir dir;
  TestProcess no_output({BinaryPath("femservo"), "calibrate", "--pairs-in", "/etc/hostname"});
  EXPECT_EQ(no_output.Wait(30.0), 2) << no_output.output();  // --output is required
  TestProcess bad_size({BinaryPath("femservo"), "calibrate", "--tag-size", "0", "--output", dir.File("o.yaml")});
  EXPECT_EQ(bad_size.Wait(30.0), 2) << bad_size.output();
  WriteFile(dir.File("few.yaml"), "pairs:\n  - {X_BG: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], X_CT: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}\n");
  TestProcess few({BinaryPath("femservo"), "calibrate", "--pairs-in", dir.File("few.yaml"), "--output", dir.File("o.yaml")});
  EXPECT_EQ(few.Wait(30.0), 1) << few.output();
  EXPECT_NE(few.output().find("at least 3"), std::string::npos) << few.output();
  WriteFile(dir.File("skew.yaml"), "pairs:\n  - {X_BG: [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], X_CT: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}\n");
  TestProcess skew({BinaryPath("femservo"), "calibrate", "--pairs-in", dir.File("skew.yaml"), "--output", dir.File("o.yaml")});
  EXPECT_EQ(skew.Wait(30.0), 1) << skew.output();
  EXPECT_NE(skew.output().find("not a rigid transform"), std::string::npos) << skew.output();
  EXPECT_FALSE(std::filesystem::exists(dir.File("o.yaml")));
}

}  // namespace
}  // namespace femservo::testing
