#include "tests/harness/fake_controller.h"

#include <chrono>

#include "femservo/gripper_cmd_t.hpp"
#include "femservo/heartbeat_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/test_key.h"

namespace femservo::testing {

FakeController::FakeController(LcmNode& node, std::string name, int64_t session_id)
    : session(session_id), node_(node), name_(std::move(name)), thread_([this] { Run(); }) {}

FakeController::~FakeController() { Die(); }

void FakeController::Die() {
  alive_ = false;
  if (thread_.joinable()) thread_.join();
}

void FakeController::Run() {
  int64_t seq = 0;
  double next_hb = 0.0;
  while (alive_) {
    const double now = MonotonicSeconds();
    if (now >= next_hb) {
      heartbeat_t hb{};
      hb.header.utime = WallUtime();
      hb.name = name_;
      hb.state = heartbeat_t::STATE_RUNNING;
      node_.Publish("HEARTBEAT", hb);
      next_hb = now + 0.2;
    }
    if (session > 0) {
      gripper_cmd_t c{};
      c.header = {WallUtime(), seq++, "C"};
      c.source_seq = seq;
      c.source_utime = c.header.utime - 1000;
      c.model_seq = -1;
      c.session = session;
      c.twist_frame = gripper_cmd_t::FRAME_C;
      c.v[0] = vx;
      c.timeout = 0.05;
      c.mac_size = 0;
      node_.Publish("GRIPPER_CMD", SignedWithHostKey(c));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace femservo::testing
