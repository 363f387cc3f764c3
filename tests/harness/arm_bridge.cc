#include "tests/harness/arm_bridge.h"

#include "femservo/bridge_cmd_t.hpp"
#include "procs/runtime/clock.h"

namespace femservo::testing {

int64_t ArmBridge(LcmNode& node, Collector<robot_state_t>& states, const std::string& controller, double timeout) {
  bridge_cmd_t arm{};
  arm.header.utime = WallUtime();
  arm.command = bridge_cmd_t::ARM;
  arm.controller = controller;
  const size_t before = states.size();
  node.Publish("BRIDGE_CMD", arm);
  // Any state after the request, not only the latest: a controller that
  // starts commanding at once may take the bridge on to RUNNING before this
  // thread looks.
  int64_t session = 0;
  states.WaitFor([&](const std::vector<robot_state_t>& all) {
    for (size_t i = before; i < all.size(); ++i) {
      if (all[i].mode == robot_state_t::MODE_ARMED && all[i].session > 0) {
        session = all[i].session;
        return true;
      }
    }
    return false;
  }, timeout);
  return session;
}

}  // namespace femservo::testing
