#pragma once
/// @file
/// A stand-in for the controller in process tests: HEARTBEAT under `name`
/// every 0.2 s and, once a session is set, a GRIPPER_CMD every 10 ms with a
/// constant twist along x in C, signed with the host key.

#include <atomic>
#include <string>
#include <thread>

#include "procs/runtime/lcm_node.h"

namespace femservo::testing {

class FakeController {
 public:
  FakeController(LcmNode& node, std::string name, int64_t session = 0);
  ~FakeController();  ///< stops (Die)
  FakeController(const FakeController&) = delete;
  FakeController& operator=(const FakeController&) = delete;
  /// Stops publishing anything, as a killed controller would.
  void Die();
  std::atomic<double> vx{0.0};        ///< m/s, along x_C
  std::atomic<int64_t> session{0};    ///< the bridge's session (0: send no commands)

 private:
  void Run();
  LcmNode& node_;
  std::string name_;
  std::atomic<bool> alive_{true};
  std::thread thread_;
};

}  // namespace femservo::testing
