#pragma once
/// @file
/// Why a task failed: a fixed list, so that a lab's scripts, `femservo task`
/// and the simulator's summary can tell one failure from another. The reason
/// a failed task carries (CONTROL_STATUS.reason) starts with the name.

namespace femservo::control {

enum class TaskFailure {
  kNone,
  kNotSeen,               ///< "not seen": a task feature is not measured when the task starts
  kModelNotReady,         ///< "model invalid": no valid (aligned) model when the task starts, or for too long
  kInfeasible,            ///< "infeasible": the Jacobian cannot reach the targets
  kFeatureLost,           ///< "feature lost": a feature unmeasured for longer than the servo may predict it
  kTrackingDegraded,      ///< "tracking degraded": the model disagrees with the measured features
  kUnreachableWorkspace,  ///< "unreachable: workspace": the gripper sits at a bound and the error does not shrink
  kTimeout,               ///< "timeout": a step not reached in its time
};

/// The reason's leading words: "not seen", ..., "unreachable: workspace", "timeout" ("" for kNone).
const char* TaskFailureName(TaskFailure f);

}  // namespace femservo::control
