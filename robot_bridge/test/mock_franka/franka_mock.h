// The test's handle on the libfranka mock: what the mock robot does, and
// what the code under test did to it. Not part of libfranka.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <franka/control_types.h>
#include <franka/robot_state.h>

namespace franka_mock {

struct Script {
  // What the mock does.
  bool realtime_kernel = false;    // hasRealtimeKernel()
  bool connect_fails = false;      // Robot() throws NetworkException
  int fail_at_cycle = -1;          // control() throws ControlException at this cycle
  std::string fail_what = "libfranka: Move command aborted: motion aborted by reflex! [\"cartesian_reflex\"]";
  int lost_every = 0;              // every n-th cycle reports period 2 ms (0: never)
  int max_cycles = 200000;         // safety bound of one control() call
  bool recovery_fails = false;
  // Datasheet limits the mock controller checks commands against.
  std::array<double, 7> ddq_max{{15, 7.5, 10, 12.5, 15, 20, 20}};

  // What the code under test did.
  std::string address;
  franka::RealtimeConfig realtime_config = franka::RealtimeConfig::kEnforce;
  bool limit_rate = false;
  double cutoff_frequency = 0.0;
  int control_calls = 0;
  int cycles = 0;
  int recoveries = 0;
  bool finished = false;
  std::vector<std::array<double, 7>> commands;  // every commanded dq
  franka::RobotState state;                     // the mock robot's state
};

/// The global script (one mock robot per test process).
Script& script();
/// Resets the script to defaults with the robot at rest at q0.
void Reset(const std::array<double, 7>& q0);

}  // namespace franka_mock
