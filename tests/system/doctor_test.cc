// femservo doctor: the preflight a lab runs on each host. It names every
// check, says what to fix, and exits 0 only when the host's part can run:
// here the simulated deployment is ready, a key readable by others is not,
// and the lab deployment in a build without libfranka is not.
#include <sys/stat.h>

#include <fstream>

#include <gtest/gtest.h>

#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

const std::string kRoot = FEMSERVO_SOURCE_DIR;

TEST(Doctor, TheSimulatedDeploymentIsReadyOnThisHost) {
  TestProcess doctor(
      {BinaryPath("femservo"), "doctor", "--deploy", kRoot + "/deploy/sim-one-host.yaml", "--lcm-url", UniqueLcmUrl()});
  EXPECT_EQ(doctor.Wait(60.0), 0) << doctor.output();
  for (const char* check : {"LCM", "loopback", "command key", "real-time limits", "CPU governor",
                            "robot_bridge backend", "camera_capture backend", "disk"}) {
    EXPECT_NE(doctor.output().find(check), std::string::npos) << check << "\n" << doctor.output();
  }
  EXPECT_NE(doctor.output().find("ready: 0 failed"), std::string::npos) << doctor.output();
}

TEST(Doctor, AKeyOthersCanReadFailsWithTheFix) {
  TempDir dir;
  const std::string key = dir.File("command.key");
  TestProcess keygen({BinaryPath("femservo"), "keygen", key});
  ASSERT_EQ(keygen.Wait(30.0), 0) << keygen.output();
  ASSERT_EQ(chmod(key.c_str(), 0644), 0);
  std::ofstream(dir.File("d.yaml")) << "name: d\nkey_file: " << key
                                    << "\nprocesses:\n  - {name: relay, binary: femservo_relay}\n";
  TestProcess doctor({BinaryPath("femservo"), "doctor", "--deploy", dir.File("d.yaml"), "--lcm-url", UniqueLcmUrl()});
  EXPECT_EQ(doctor.Wait(60.0), 1) << doctor.output();
  EXPECT_NE(doctor.output().find("FAIL  command key"), std::string::npos) << doctor.output();
  EXPECT_NE(doctor.output().find("chmod 600 " + key), std::string::npos) << doctor.output();
  EXPECT_NE(doctor.output().find("NOT ready: 1 failed"), std::string::npos) << doctor.output();
}

TEST(Doctor, TheLabDeploymentSaysWhichHardwareLibraryThisBuildLacks) {
  TestProcess version({BinaryPath("femservo"), "--version"});
  ASSERT_EQ(version.Wait(30.0), 0);
  if (version.output().find("libfranka not found") == std::string::npos) GTEST_SKIP() << version.output();
  TestProcess doctor({BinaryPath("femservo"), "doctor", "--deploy", kRoot + "/deploy/lab-two-hosts.yaml", "--host",
                      "robot-pc", "--lcm-url", UniqueLcmUrl(), "--listen", "0.5"});
  EXPECT_EQ(doctor.Wait(60.0), 1) << doctor.output();
  EXPECT_NE(doctor.output().find("FAIL  robot_bridge backend"), std::string::npos) << doctor.output();
  EXPECT_NE(doctor.output().find("needs libfranka"), std::string::npos) << doctor.output();
  // The FEM workstation has not been heard from: a warning, with what to do.
  EXPECT_NE(doctor.output().find("warn  clock of fem-workstation"), std::string::npos) << doctor.output();
}

}  // namespace
}  // namespace femservo::testing
