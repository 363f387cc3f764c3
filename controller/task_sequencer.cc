#include "controller/task_sequencer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace femservo::control {

void TaskSpec::Validate() const {
  const size_t F = feature_ids.size();
  if (F == 0) throw std::invalid_argument("task: no feature ids");
  if (targets.empty()) throw std::invalid_argument("task: no targets");
  for (size_t k = 0; k < targets.size(); ++k) {
    if (targets[k].size() != static_cast<Eigen::Index>(3 * F)) {
      throw std::invalid_argument("task: step " + std::to_string(k) + " has " + std::to_string(targets[k].size()) +
                                  " target values, need " + std::to_string(3 * F));
    }
    if (!targets[k].allFinite()) throw std::invalid_argument("task: step " + std::to_string(k) + " target not finite");
  }
  if (!(tolerance > 0.0 && tolerance < 1.0)) throw std::invalid_argument("task: tolerance must be in (0, 1) m");
  if (!(hold >= 0.0 && hold < 600.0)) throw std::invalid_argument("task: hold must be in [0, 600) s");
  if (!(timeout >= 0.0) || !std::isfinite(timeout)) throw std::invalid_argument("task: timeout must be >= 0 s");
}

void TaskSequencer::Start(const TaskSpec& spec, double now) {
  spec.Validate();
  spec_ = spec;
  state_ = TaskState::kRunning;
  step_ = 0;
  step_start_ = now;
  inside_since_ = -1.0;
  reason_.clear();
  failure_ = TaskFailure::kNone;
}

void TaskSequencer::Stop(const std::string& reason) {
  state_ = TaskState::kStopped;
  reason_ = reason;
}

void TaskSequencer::Fail(TaskFailure failure, const std::string& detail) {
  Stop(std::string(TaskFailureName(failure)) + ": " + detail);
  failure_ = failure;
}

bool TaskSequencer::active() const {
  return state_ == TaskState::kRunning || state_ == TaskState::kConverged || state_ == TaskState::kDone;
}

const Eigen::VectorXd& TaskSequencer::target() const {
  if (state_ == TaskState::kIdle || spec_.targets.empty()) return empty_;
  return spec_.targets[static_cast<size_t>(step_)];
}

TaskState TaskSequencer::Update(double now, double max_feature_error) {
  if (state_ == TaskState::kConverged) state_ = TaskState::kRunning;
  if (state_ != TaskState::kRunning) return state_;
  if (max_feature_error <= spec_.tolerance) {
    if (inside_since_ < 0.0) inside_since_ = now;
  } else {
    inside_since_ = -1.0;
  }
  if (inside_since_ >= 0.0 && now - inside_since_ >= spec_.hold) {
    inside_since_ = -1.0;
    if (step_ + 1 < static_cast<int>(spec_.targets.size())) {
      ++step_;
      step_start_ = now;
      state_ = TaskState::kConverged;
    } else {
      state_ = TaskState::kDone;
    }
    return state_;
  }
  if (spec_.timeout > 0.0 && now - step_start_ > spec_.timeout) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "step %d not reached within %.1f s", step_, spec_.timeout);
    Fail(TaskFailure::kTimeout, buf);
  }
  return state_;
}

}  // namespace femservo::control
