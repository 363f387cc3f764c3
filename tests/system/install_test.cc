// The installed tree (`cmake --install` into a fresh prefix) is a tool of its
// own: its femservo finds its processes beside itself and its meshes in
// share/femservo, runs the default deployment to a finished task, and writes
// systemd units that `systemd-analyze verify` accepts.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

namespace fs = std::filesystem;

bool Running(const heartbeat_t& h) { return h.state == heartbeat_t::STATE_RUNNING; }

class Installed : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    prefix_ = new TempDir();
    TestProcess install(
        {FEMSERVO_CMAKE_COMMAND, "--install", FEMSERVO_BUILD_DIR, "--prefix", prefix_->path(), "--strip"});
    install_code_ = install.Wait(600.0);
    install_output_ = install.output();
  }
  static void TearDownTestSuite() {
    delete prefix_;
    prefix_ = nullptr;
  }
  void SetUp() override { ASSERT_EQ(install_code_, 0) << install_output_; }

  static std::string Bin(const std::string& name) { return prefix_->path() + "/bin/" + name; }
  static std::string Share(const std::string& path) { return prefix_->path() + "/share/femservo/" + path; }

  static TempDir* prefix_;
  static int install_code_;
  static std::string install_output_;
};
TempDir* Installed::prefix_ = nullptr;
int Installed::install_code_ = -1;
std::string Installed::install_output_;

TEST_F(Installed, HoldsTheBinariesConfigsDeploymentsAndMeshes) {
  for (const char* b : {"femservo", "femservo_robot_bridge", "femservo_controller", "femservo_fem_server",
                        "femservo_sim_world", "femservo_camera_capture", "femservo_segmenter",
                        "femservo_marker_tracker", "femservo_relay", "femservo_sim", "fem_solve"}) {
    EXPECT_TRUE(fs::exists(Bin(b))) << b;
  }
  for (const char* f : {"deploy/sim-one-host.yaml", "deploy/lab-two-hosts.yaml", "config/robot_bridge.yaml",
                        "config/lab/robot_bridge.yaml", "config/scenarios/exp2.yaml",
                        "fem_server/objects/foam_block.msh", "fem_server/objects/foam_block_fine.msh"}) {
    EXPECT_TRUE(fs::exists(Share(f))) << f;
  }
}

TEST_F(Installed, RunsTheDefaultDeploymentToAFinishedTask) {
  const std::string url = UniqueLcmUrl();
  TestNode test(url);
  Collector<heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  test.node.Start();
  TempDir logs;
  // From a folder with no data in it: everything must come from the prefix.
  TestProcess launch({Bin("femservo"), "launch", Share("deploy/sim-one-host.yaml"), "--quiet", "--lcm-url", url,
                      "--log-dir", logs.path()});
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "controller", 90.0, Running)) << launch.output();
  ASSERT_TRUE(WaitForHeartbeat(heartbeats, "fem_server", 60.0, Running)) << launch.output();
  TestProcess task({Bin("femservo"), "task", "--lcm-url", url, "--features", "1", "--target", "0,-0.015,0",
                    "--relative", "--hold", "0.3", "--wait", "60"});
  EXPECT_EQ(task.Wait(120.0), 0) << task.output() << "\n" << launch.output();
  EXPECT_EQ(launch.Stop(), 0) << launch.output();
}

TEST_F(Installed, ItsSystemdUnitsVerify) {
  const std::string analyze = "/usr/bin/systemd-analyze";
  if (!fs::exists(analyze)) GTEST_SKIP() << "systemd-analyze not installed (scripts/install-deps installs systemd)";
  TempDir units;
  for (const char* d : {"sim-one-host", "lab-two-hosts"}) {
    TestProcess emit({Bin("femservo"), "launch", Share(std::string("deploy/") + d + ".yaml"), "--emit-systemd",
                      units.path(), "--user", "root"});
    ASSERT_EQ(emit.Wait(30.0), 0) << emit.output();
  }
  int services = 0;
  for (const auto& host : fs::directory_iterator(units.path())) {
    for (const auto& unit : fs::directory_iterator(host.path())) {
      if (unit.path().extension() != ".service") continue;
      ++services;
      TestProcess verify({analyze, "verify", unit.path().string()});
      EXPECT_EQ(verify.Wait(60.0), 0) << unit.path() << "\n" << verify.output();
    }
  }
  EXPECT_EQ(services, 7 + 6);  // sim-one-host's seven processes, lab-two-hosts' six
}

}  // namespace
}  // namespace femservo::testing
