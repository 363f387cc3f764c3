#include "tests/harness/arm_bridge.h"

#include "procs/runtime/clock.h"
#include "procs/runtime/message_auth.h"
#include "tests/harness/test_key.h"

namespace femservo::testing {

bridge_cmd_t SignedArm(const CommandKey& key, int64_t nonce, const std::string& controller) {
  bridge_cmd_t arm{};
  arm.header.utime = WallUtime();
  arm.command = bridge_cmd_t::ARM;
  arm.controller = controller;
  arm.nonce = nonce;
  arm.mac_size = 0;
  SignMessage(key, &arm);
  return arm;
}

int64_t ArmBridge(LcmNode& node, Collector<robot_state_t>& states, const std::string& controller, double timeout,
                  const CommandKey* key) {
  if (!states.WaitForCount(1, timeout)) return 0;
  const robot_state_t before = states.messages().back();
  const size_t count = states.size();
  node.Publish("BRIDGE_CMD", SignedArm(key != nullptr ? *key : HostKey(), before.arm_nonce, controller));
  // Any state after the request, not only the latest: a controller that
  // starts commanding at once may take the bridge on to RUNNING before this
  // thread looks.
  int64_t session = 0;
  states.WaitFor([&](const std::vector<robot_state_t>& all) {
    for (size_t i = count; i < all.size(); ++i) {
      if (all[i].mode == robot_state_t::MODE_ARMED && all[i].session > 0 && all[i].session != before.session) {
        session = all[i].session;
        return true;
      }
    }
    return false;
  }, timeout);
  return session;
}

}  // namespace femservo::testing
