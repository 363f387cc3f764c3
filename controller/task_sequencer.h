#pragma once
/// @file
/// A task: a sequence of target sets for the feature points, each reached
/// when every feature stays within the tolerance for the hold time.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controller/task_failure.h"

namespace femservo::control {

struct TaskSpec {
  std::vector<int> feature_ids;          ///< F ids, as in FEATURE_POINTS, order of the targets
  std::vector<Eigen::VectorXd> targets;  ///< one 3F vector per step, m, in C
  double tolerance = 0.002;              ///< m, per-feature error norm (the paper's 2 mm band)
  double hold = 0.5;                     ///< s inside the band before a step is reached
  double timeout = 0.0;                  ///< s per step, 0 = none
  /// Throws std::invalid_argument naming the problem.
  void Validate() const;
};

enum class TaskState { kIdle, kRunning, kConverged, kDone, kStopped };

/// Follows the steps of a TaskSpec in time (seconds, any clock).
class TaskSequencer {
 public:
  void Start(const TaskSpec& spec, double now);
  /// Stops the task with a reason (shown in CONTROL_STATUS).
  void Stop(const std::string& reason);
  /// Ends the task as failed: reason = "<failure's name>: <detail>".
  void Fail(TaskFailure failure, const std::string& detail);

  /// Advances with the current error; `max_feature_error` in m. Returns the
  /// state: kConverged for the one cycle a step is reached (the next step is
  /// then current), kDone once the last step is reached (targets kept: the
  /// controller goes on holding them), kStopped on timeout (failure kTimeout).
  TaskState Update(double now, double max_feature_error);

  TaskState state() const { return state_; }
  int step() const { return step_; }
  const std::string& reason() const { return reason_; }
  /// Why the task failed (kNone unless Fail ended it).
  TaskFailure failure() const { return failure_; }
  /// s since the current step began.
  double StepTime(double now) const { return now - step_start_; }
  const TaskSpec& spec() const { return spec_; }
  /// Targets of the current step (3F); empty when idle.
  const Eigen::VectorXd& target() const;
  /// Whether the controller should servo (running, converged or done).
  bool active() const;

 private:
  TaskSpec spec_;
  TaskState state_ = TaskState::kIdle;
  int step_ = 0;
  double step_start_ = 0.0;
  double inside_since_ = -1.0;
  std::string reason_;
  TaskFailure failure_ = TaskFailure::kNone;
  Eigen::VectorXd empty_;
};

}  // namespace femservo::control
