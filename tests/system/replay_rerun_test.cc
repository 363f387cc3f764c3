// femservo replay --rerun on the sample session of logs/: fresh processes fed
// the recorded inputs reproduce the recorded outputs (bit for bit for the
// controller on the recorded models; within tolerance for fem_server), and a
// process that computes something else is caught.
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

const std::string kRoot = FEMSERVO_SOURCE_DIR;
const std::string kSample = kRoot + "/logs/sample_task.lcmlog";

struct Replay {
  int rc;
  std::string output;
};

Replay RunReplay(const std::string& rerun, const std::string& deploy = kRoot + "/deploy/sim-one-host.yaml") {
  TestProcess replay({BinaryPath("femservo"), "replay", kSample, "--rerun", rerun, "--deploy", deploy});
  const int rc = replay.Wait(90.0);
  return {rc, replay.output()};
}

int Field(const std::string& output, const std::string& channel, const std::string& name) {
  const std::regex re(channel + R"(\s.*\b)" + name + R"(\s+(\d+))");
  std::smatch m;
  return std::regex_search(output, m, re) ? std::stoi(m[1]) : -1;
}

TEST(ReplayRerun, AFreshControllerRepeatsTheRecordedCommandsBitForBit) {
  const Replay r = RunReplay("controller");
  ASSERT_EQ(r.rc, 0) << r.output;
  const int recorded = Field(r.output, "GRIPPER_CMD", "recorded");
  const int same = Field(r.output, "GRIPPER_CMD", "same inputs");
  const int identical = Field(r.output, "GRIPPER_CMD", "identical");
  std::printf("controller re-run: %d recorded commands, %d with the same inputs, %d identical\n", recorded, same,
              identical);
  EXPECT_GT(recorded, 200) << r.output;  // the sample holds 269: 2 s before a 15 mm task, then the task
  // Motion commands with the same frame, model and task step: every one equal.
  EXPECT_GT(same, recorded / 3) << r.output;
  EXPECT_EQ(identical, same) << r.output;
}

TEST(ReplayRerun, FreshFemServerAndControllerStayWithinTolerance) {
  const Replay r = RunReplay("fem_server,controller");
  std::printf("%s", r.output.c_str());
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("DEFORMATION_MODEL"), std::string::npos);
  EXPECT_NE(r.output.find("replay check: PASS"), std::string::npos);
}

TEST(ReplayRerun, AControllerWithAnotherGainIsCaught) {
  TempDir dir;
  {
    std::ofstream c(dir.File("controller.yaml"));
    c << "lambda: 1.0\n";  // the recorded session ran with 1.5
    std::ofstream d(dir.File("deploy.yaml"));
    d << "name: other-gain\nprocesses:\n  - {name: controller, binary: femservo_controller, config: controller.yaml}\n";
  }
  const Replay r = RunReplay("controller", dir.File("deploy.yaml"));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("with the same inputs differ"), std::string::npos) << r.output;
}

TEST(ReplayRerun, RefusesWhatItCannotReRun) {
  const Replay r = RunReplay("sim_world");
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("only fem_server and controller"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace femservo::testing
