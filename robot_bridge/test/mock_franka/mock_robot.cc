// Implementation of the libfranka mock (see README.md).
#include <cmath>
#include <stdexcept>
#include <string>

#include <franka/control_tools.h>
#include <franka/exception.h>
#include <franka/robot.h>

#include "franka_mock.h"

namespace franka_mock {

Script& script() {
  static Script s;
  return s;
}

void Reset(const std::array<double, 7>& q0) {
  script() = Script();
  script().state.q = q0;
  script().state.q_d = q0;
}

}  // namespace franka_mock

namespace franka {

using franka_mock::script;

bool hasRealtimeKernel() { return script().realtime_kernel; }

Robot::Robot(const std::string& franka_address, RealtimeConfig realtime_config, size_t) {
  if (script().connect_fails) {
    throw NetworkException("libfranka: Connection to FCI failed (mock)");
  }
  script().address = franka_address;
  script().realtime_config = realtime_config;
}

Robot::~Robot() noexcept = default;

RobotState Robot::readOnce() { return script().state; }

void Robot::automaticErrorRecovery() {
  ++script().recoveries;
  if (script().recovery_fails) throw CommandException("libfranka: automatic recovery failed (mock)");
}

void Robot::stop() {}

void Robot::control(
    std::function<JointVelocities(const RobotState&, franka::Duration)> motion_generator_callback,
    ControllerMode, bool limit_rate, double cutoff_frequency) {
  franka_mock::Script& s = script();
  ++s.control_calls;
  s.limit_rate = limit_rate;
  s.cutoff_frequency = cutoff_frequency;
  s.finished = false;
  std::array<double, 7> last_dq = s.state.dq;
  Duration period(0);
  for (int cycle = 0; cycle < s.max_cycles; ++cycle, ++s.cycles) {
    if (s.fail_at_cycle >= 0 && s.cycles == s.fail_at_cycle) {
      s.state.dq = {};
      throw ControlException(s.fail_what);
    }
    const JointVelocities cmd = motion_generator_callback(s.state, period);
    s.commands.push_back(cmd.dq);
    const double dt = period.toMSec() == 0 ? 0.001 : period.toSec();
    for (int i = 0; i < 7; ++i) {
      if (!std::isfinite(cmd.dq[i])) {
        throw std::invalid_argument("libfranka: Commanded values are not finite (mock)");
      }
      if (std::abs(cmd.dq[i] - last_dq[i]) / dt > s.ddq_max[i] * (1 + 1e-6)) {
        s.state.dq = {};
        throw ControlException(
            "libfranka: Move command aborted: motion aborted by reflex! "
            "[\"joint_motion_generator_velocity_discontinuity\"] (mock)");
      }
    }
    // The robot follows the command exactly over the next cycle.
    const uint64_t next_ms =
        (s.lost_every > 0 && (cycle + 1) % s.lost_every == 0) ? 2 : 1;
    for (int i = 0; i < 7; ++i) {
      s.state.q[i] += cmd.dq[i] * 1e-3 * static_cast<double>(next_ms);
      s.state.dq[i] = cmd.dq[i];
      s.state.dq_d[i] = cmd.dq[i];
    }
    s.state.time += Duration(next_ms);
    last_dq = cmd.dq;
    period = Duration(next_ms);
    if (cmd.motion_finished) {
      for (int i = 0; i < 7; ++i) {
        if (std::abs(cmd.dq[i]) > 1e-6) {
          throw ControlException(
              "libfranka: Move command aborted: motion finished with nonzero velocity (mock)");
        }
      }
      s.finished = true;
      return;
    }
  }
  throw ControlException("libfranka: mock cycle budget exhausted");
}

}  // namespace franka
