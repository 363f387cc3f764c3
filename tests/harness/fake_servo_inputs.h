#pragma once
/// @file
/// Stand-ins for marker_tracker and fem_server in process tests: every 20 ms,
/// FEATURE_POINTS with feature 5 at p_C = (0.02, 0, 0.5) m and a valid
/// DEFORMATION_MODEL with J_D = J_S = [I 0] and gamma = (0, 0.01, 0); with
/// `robot_session` > 0, also a ROBOT_STATE of that session (when no real
/// robot_bridge runs). StartTask() is the TASK that makes the real
/// controller move towards (0, 0, 0.5).

#include <atomic>
#include <thread>

#include "femservo/task_t.hpp"
#include "procs/runtime/lcm_node.h"

namespace femservo::testing {

class FakeServoInputs {
 public:
  explicit FakeServoInputs(LcmNode& node, int64_t robot_session = 0);
  ~FakeServoInputs();
  FakeServoInputs(const FakeServoInputs&) = delete;
  FakeServoInputs& operator=(const FakeServoInputs&) = delete;
  std::atomic<bool> features_on{true};
  std::atomic<bool> model_valid{true};
  /// false: feature 5 measured invalid (the marker lost), the message still sent.
  std::atomic<bool> feature_valid{true};
  /// false: J_S all zero, as fem_server sends it with compute_J_S: false.
  std::atomic<bool> with_J_S{true};

  /// TASK 17: feature 5 to (0, 0, 0.5) m in C, tolerance 2 mm; dated now
  /// and signed with the host key (test_key.h), as `femservo task` sends it.
  static task_t StartTask();

 private:
  void Run();
  LcmNode& node_;
  int64_t robot_session_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace femservo::testing
