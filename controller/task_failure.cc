#include "controller/task_failure.h"

namespace femservo::control {

const char* TaskFailureName(TaskFailure f) {
  switch (f) {
    case TaskFailure::kNone: return "";
    case TaskFailure::kNotSeen: return "not seen";
    case TaskFailure::kModelNotReady: return "model invalid";
    case TaskFailure::kInfeasible: return "infeasible";
    case TaskFailure::kFeatureLost: return "feature lost";
    case TaskFailure::kTrackingDegraded: return "tracking degraded";
    case TaskFailure::kUnreachableWorkspace: return "unreachable: workspace";
    case TaskFailure::kTimeout: return "timeout";
  }
  return "";
}

}  // namespace femservo::control
