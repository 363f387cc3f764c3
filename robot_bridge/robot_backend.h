#pragma once

#include "robot_bridge/bridge_core.h"

namespace femservo {
namespace bridge {

/// The command of one control cycle.
struct CycleCommand {
  Vector7d dq = Vector7d::Zero();  // rad/s, joint velocity
  bool finished{};                 // end the control loop (only when dq == 0)
};

/// What a backend's control loop calls once per cycle. OnCycle must not
/// block, allocate or throw (it runs in the 1 kHz thread).
class CycleHandler {
 public:
  virtual ~CycleHandler() = default;
  /// @param measured the robot's state at the start of the cycle.
  /// @param period s since the previous cycle as the backend measured it
  ///   (0 at the first cycle).
  virtual CycleCommand OnCycle(const JointMeasurement& measured, double period) = 0;
};

/// A robot behind the bridge: runs the 1 kHz loop, reads the state and sends
/// joint velocity commands. Backends: SimBackend (default) and
/// FrankaBackend (libfranka 0.9.x JointVelocities motion generator).
class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  /// Runs the control loop until the handler returns finished, Shutdown()
  /// is called, or the robot stops itself (then last_error() says why).
  /// Returns true on a clean finish.
  virtual bool Run(CycleHandler* handler) = 0;
  /// Reads the state outside a control loop (e.g. before Start()).
  virtual JointMeasurement ReadOnce() = 0;
  /// Clears a robot-side error; called only on an explicit re-arm.
  virtual bool Recover() = 0;
  /// Why the last Run() ended early ("" if it did not).
  virtual const char* last_error() const = 0;
};

}  // namespace bridge
}  // namespace femservo
