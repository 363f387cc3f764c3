// Mock of libfranka 0.9.x <franka/robot_state.h>: the fields femservo reads.
#pragma once

#include <array>

#include <franka/duration.h>

namespace franka {

struct RobotState {
  std::array<double, 7> q{};      // rad, measured joint positions
  std::array<double, 7> q_d{};    // rad, desired joint positions
  std::array<double, 7> dq{};     // rad/s, measured joint velocities
  std::array<double, 7> dq_d{};   // rad/s, desired joint velocities
  std::array<double, 7> ddq_d{};  // rad/s^2, desired joint accelerations
  Duration time{};                // strictly monotonic robot time
};

}  // namespace franka
