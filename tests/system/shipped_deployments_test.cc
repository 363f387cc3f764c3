// The deployments and configs shipped in deploy/ and config/: each deployment
// loads and is consistent, each config it names loads in its own process, and
// the lab deployments refuse the mistakes that would start a simulation that
// cannot run, arm a real robot without an operator, or put raw images on the
// lab network — each with a message that says what to change.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

const std::string kRoot = FEMSERVO_SOURCE_DIR;

struct Outcome {
  int code = -1;
  std::string output;
};

Outcome RunTool(const std::vector<std::string>& argv) {
  TestProcess p(argv);
  Outcome o;
  o.code = p.Wait(60.0);
  o.output = p.output();
  return o;
}

std::vector<std::string> ShippedDeployments() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kRoot + "/deploy")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with every `from` replaced by `to`; fails the test when there is none.
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  EXPECT_NE(text.find(from), std::string::npos) << "'" << from << "' not in the shipped file";
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// A copy of a shipped deployment in `dir`, its relative config paths made
// absolute, with `edit` applied.
std::string EditedDeployment(const TempDir& dir, const std::string& name,
                             const std::function<std::string(std::string)>& edit) {
  const std::string path = dir.File(name + ".yaml");
  std::ofstream(path) << edit(
      Replaced(ReadFile(kRoot + "/deploy/" + name + ".yaml"), "../config/", kRoot + "/config/"));
  return path;
}

TEST(ShippedDeployments, EachLoadsAndEveryConfigItNamesLoadsInItsOwnProcess) {
  const std::vector<std::string> deployments = ShippedDeployments();
  ASSERT_GE(deployments.size(), 4u);
  for (const std::string& d : deployments) {
    const Outcome loaded = RunTool({BinaryPath("femservo"), "launch", d, "--print-config"});
    ASSERT_EQ(loaded.code, 0) << d << "\n" << loaded.output;
    const YAML::Node printed = YAML::Load(loaded.output);
    ASSERT_TRUE(printed["processes"].IsSequence()) << loaded.output;
    std::map<std::string, std::vector<double>> workspace;  // binary -> min then max, as the process reads them
    for (const YAML::Node& p : printed["processes"]) {
      const std::string binary = p["binary"].as<std::string>();
      const std::string config = p["config"].as<std::string>();
      std::vector<std::string> argv = {BinaryPath(binary), "--print-config"};
      if (!config.empty()) argv.insert(argv.end(), {"--config", config});
      const Outcome checked = RunTool(argv);
      EXPECT_EQ(checked.code, 0) << d << ": " << binary << " --config " << config << "\n" << checked.output;
      if (binary != "femservo_robot_bridge" && binary != "femservo_controller") continue;
      const YAML::Node w = YAML::Load(checked.output)["workspace"];
      ASSERT_TRUE(w["min"] && w["max"]) << binary << "\n" << checked.output;
      for (const char* k : {"min", "max"}) {
        for (const YAML::Node& x : w[k]) workspace[binary].push_back(x.as<double>());
      }
    }
    // The controller keeps the gripper in the bridge's box: the same box.
    if (workspace.count("femservo_controller") && workspace.count("femservo_robot_bridge")) {
      EXPECT_EQ(workspace["femservo_controller"], workspace["femservo_robot_bridge"]) << d;
    }
  }
}

TEST(LabDeployments, ARealRobotIsNeverArmedAtStart) {
  TempDir dir;
  const std::string config = dir.File("robot_bridge.yaml");
  std::ofstream(config) << Replaced(ReadFile(kRoot + "/config/lab/robot_bridge.yaml"), "auto_arm: false",
                                    "auto_arm: true");
  const Outcome o = RunTool({BinaryPath("femservo_robot_bridge"), "--config", config, "--print-config"});
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("auto_arm"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("femservo arm"), std::string::npos) << o.output;
}

TEST(LabDeployments, AControllerWithAnotherWorkspaceThanTheBridgesIsRefused) {
  TempDir dir;
  // The shipped sim controller config: the default box, not the lab bridge's.
  const std::string deploy = EditedDeployment(dir, "lab-one-host", [](std::string s) {
    return Replaced(s, kRoot + "/config/lab/controller.yaml", kRoot + "/config/controller.yaml");
  });
  const Outcome o = RunTool({BinaryPath("femservo"), "launch", deploy, "--print-config"});
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("controller's workspace {min: [0.2, -0.6, 0.05], max: [0.8, 0.6, 0.8]} is not "
                          "robot_bridge's {min: [0.25, -0.45, 0.1], max: [0.75, 0.45, 0.7]}"),
            std::string::npos)
      << o.output;
}

TEST(LabDeployments, ASimulatedCameraWithoutSimWorldIsRefused) {
  TempDir dir;
  const std::string deploy = EditedDeployment(dir, "lab-one-host", [](std::string s) {
    return Replaced(s, ", config: " + kRoot + "/config/lab/camera_capture.yaml", "");  // the default: backend sim
  });
  const Outcome o = RunTool({BinaryPath("femservo"), "launch", deploy, "--print-config"});
  EXPECT_EQ(o.code, 1) << o.output;  // femservo: 1 for a deployment it refuses, 2 for a bad command line
  EXPECT_NE(o.output.find("no sim_world"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("backend: realsense"), std::string::npos) << o.output;
}

TEST(LabDeployments, SimulatedTimeIsRefusedForTheRealRobotAndCamera) {
  const Outcome o =
      RunTool({BinaryPath("femservo"), "launch", kRoot + "/deploy/lab-one-host.yaml", "--time-factor", "0.5"});
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("real time"), std::string::npos) << o.output;
}

TEST(LabDeployments, ImagesLeaveTheCameraHostOnlyWhenTheDeploymentSaysSo) {
  TempDir dir;
  auto segmenter_elsewhere = [](std::string s) {
    return Replaced(s, "segmenter.yaml, host: robot-pc", "segmenter.yaml, host: fem-workstation");
  };
  const std::string refused = EditedDeployment(dir, "lab-two-hosts", segmenter_elsewhere);
  Outcome o = RunTool({BinaryPath("femservo"), "launch", refused, "--print-config"});
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("image_lcm_url"), std::string::npos) << o.output;

  TempDir dir2;
  const std::string allowed = EditedDeployment(dir2, "lab-two-hosts", [&](std::string s) {
    return Replaced(segmenter_elsewhere(s), "processes:\n",
                    "image_lcm_url: \"udpm://239.255.76.67:7668?ttl=1\"\nprocesses:\n");
  });
  o = RunTool({BinaryPath("femservo"), "launch", allowed, "--print-config"});
  EXPECT_EQ(o.code, 0) << o.output;
}

TEST(LabDeployments, AConfigThatIsNotAFileIsRefusedNotRead) {
  TempDir dir;
  const std::string deploy = EditedDeployment(dir, "lab-one-host", [](std::string s) {
    return Replaced(s, kRoot + "/config/lab/camera_capture.yaml", "/dev/zero");  // reading it would never end
  });
  const Outcome o = RunTool({BinaryPath("femservo"), "launch", deploy, "--print-config"});
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("not a regular file"), std::string::npos) << o.output;
}

TEST(LabDeployments, TheFrankaBackendSaysWhatThisBuildLacks) {
  const Outcome version = RunTool({BinaryPath("femservo_robot_bridge"), "--version"});
  ASSERT_EQ(version.code, 0) << version.output;
  if (version.output.find("libfranka not found") == std::string::npos) {
    GTEST_SKIP() << "built with libfranka: " << version.output;
  }
  TempDir dir;
  const std::string key = dir.File("command.key");
  ASSERT_EQ(RunTool({BinaryPath("femservo"), "keygen", key}).code, 0);
  const Outcome o = RunTool({BinaryPath("femservo_robot_bridge"), "--config", kRoot + "/config/lab/robot_bridge.yaml",
                             "--key-file", key, "--lcm-url", UniqueLcmUrl()});
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("needs libfranka 0.9"), std::string::npos) << o.output;
}

}  // namespace
}  // namespace femservo::testing
