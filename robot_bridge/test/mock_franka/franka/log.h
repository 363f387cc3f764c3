// Mock of libfranka 0.9.x <franka/log.h>: Record, carried by ControlException.
#pragma once

#include <franka/robot_state.h>

namespace franka {
struct Record {
  RobotState state;
};
}  // namespace franka
