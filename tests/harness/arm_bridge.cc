#include "tests/harness/arm_bridge.h"

#include "femservo/bridge_cmd_t.hpp"
#include "procs/runtime/clock.h"

namespace femservo::testing {

int64_t ArmBridge(LcmNode& node, Collector<robot_state_t>& states, const std::string& controller, double timeout) {
  bridge_cmd_t arm{};
  arm.header.utime = WallUtime();
  arm.command = bridge_cmd_t::ARM;
  arm.controller = controller;
  node.Publish("BRIDGE_CMD", arm);
  int64_t session = 0;
  states.WaitFor([&](const std::vector<robot_state_t>& all) {
    if (all.empty() || all.back().mode != robot_state_t::MODE_ARMED) return false;
    session = all.back().session;
    return true;
  }, timeout);
  return session;
}

}  // namespace femservo::testing
