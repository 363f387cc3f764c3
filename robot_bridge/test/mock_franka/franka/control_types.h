// Mock of libfranka 0.9.x <franka/control_types.h>: the types femservo uses.
#pragma once

#include <array>
#include <initializer_list>
#include <stdexcept>

namespace franka {

enum class ControllerMode { kJointImpedance, kCartesianImpedance };

enum class RealtimeConfig { kEnforce, kIgnore };

struct Finishable {
  bool motion_finished = false;
};

class JointVelocities : public Finishable {
 public:
  JointVelocities(const std::array<double, 7>& joint_velocities) noexcept  // NOLINT
      : dq(joint_velocities) {}
  JointVelocities(std::initializer_list<double> joint_velocities) {
    if (joint_velocities.size() != 7) throw std::invalid_argument("Invalid number of elements in dq.");
    int i = 0;
    for (double v : joint_velocities) dq[i++] = v;
  }
  std::array<double, 7> dq{};
};

template <typename T>
inline T MotionFinished(T command) noexcept {
  command.motion_finished = true;
  return command;
}

}  // namespace franka
