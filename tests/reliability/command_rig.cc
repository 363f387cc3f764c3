#include "tests/reliability/command_rig.h"

#include "tests/harness/arm_bridge.h"
#include "tests/harness/fake_servo_inputs.h"
#include "tests/harness/test_key.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <sys/stat.h>

#include "femservo/bridge_cmd_t.hpp"
#include "procs/runtime/clock.h"

namespace femservo::testing {

std::string WriteKeyFile(const TempDir& dir, const std::string& name, unsigned mode) {
  const std::string path = dir.File(name);
  CommandKey::Generate().SaveNew(path);
  if (chmod(path.c_str(), static_cast<mode_t>(mode)) != 0) throw std::runtime_error("chmod " + path);
  return path;
}

gripper_cmd_t MotionCmd(int64_t session, int64_t seq) {
  gripper_cmd_t c{};
  c.header = {WallUtime(), seq, "C"};
  c.source_seq = seq;
  c.source_utime = c.header.utime - 1000;
  c.model_seq = -1;
  c.session = session;
  c.twist_frame = gripper_cmd_t::FRAME_C;
  c.v[0] = 0.02;
  c.timeout = 0.05;
  c.mac_size = 0;
  return c;
}

task_t TaskSignedWith(const std::string& key_file) {
  task_t t = FakeServoInputs::StartTask();
  t.mac_size = 0;
  t.mac.clear();
  SignMessage(CommandKey::LoadFile(key_file), &t);
  return t;
}

double MaxDqCmd(const robot_state_t& s) {
  double m = 0.0;
  for (double v : s.dq_cmd) m = std::max(m, std::abs(v));
  return m;
}

bool NeverMoved(const std::vector<robot_state_t>& states) {
  for (const robot_state_t& s : states) {
    if (MaxDqCmd(s) != 0.0 || s.mode == robot_state_t::MODE_RUNNING) return false;
  }
  return true;
}

BridgeRig::BridgeRig(const std::string& key_file, double state_rate)
    : key(key_file.empty() ? HostKey() : CommandKey::LoadFile(key_file)),
      url(UniqueLcmUrl()),
      test(url),
      states(test.node, "ROBOT_STATE"),
      heartbeats(test.node, "HEARTBEAT") {
  test.node.Start();
  std::ofstream cfg(dir.File("bridge.yaml"));
  cfg << "state_rate: " << state_rate << "\ncontroller: controller\n"
      << "workspace: {min: [0.1, -0.6, 0.05], max: [0.9, 0.6, 0.9]}\n";
  if (!key_file.empty()) cfg << "key_file: " << key_file << "\n";
  cfg.close();
  bridge = std::make_unique<TestProcess>(std::vector<std::string>{
      BinaryPath("femservo_robot_bridge"), "--config", dir.File("bridge.yaml"), "--lcm-url", url});
}

int64_t BridgeRig::Arm() {
  if (!states.WaitForCount(10, 20.0)) return 0;
  return ArmBridge(test.node, states, "controller", 20.0, &*key);
}

heartbeat_t BridgeRig::Heartbeat() {
  const int64_t after = WallUtime();
  const std::optional<heartbeat_t> h = WaitForHeartbeat(heartbeats, "robot_bridge", 10.0,
                                                        [after](const heartbeat_t& m) { return m.header.utime > after; });
  if (!h) throw std::runtime_error("no HEARTBEAT from robot_bridge within 10 s:\n" + bridge->output());
  return *h;
}

std::unique_ptr<TestProcess> BridgeRig::StartController(const std::string& key_file) {
  std::vector<std::string> argv = {BinaryPath("femservo_controller"), "--lcm-url", url};
  if (!key_file.empty()) argv.insert(argv.end(), {"--key-file", key_file});
  return std::make_unique<TestProcess>(argv);
}

}  // namespace femservo::testing
