#include "controller/workspace_guard.h"

#include <algorithm>
#include <cmath>

namespace femservo::control {

void WorkspaceGuard::Reset() { held_since_ = -1.0; }

double WorkspaceGuard::Limit(const Eigen::Isometry3d& X_BC, const Eigen::Vector3d& p_BG,
                             Eigen::Matrix<double, 6, 1>* V_G_C) const {
  if (!limits_.enabled) return 0.0;
  static const char* const kFaces[3][2] = {{"x min", "x max"}, {"y min", "y max"}, {"z min", "z max"}};
  Eigen::Vector3d v_B = X_BC.linear() * V_G_C->head<3>();
  double removed_sq = 0.0;
  for (int a = 0; a < 3; ++a) {
    const bool at_max = p_BG[a] >= limits_.max[a] - limits_.margin && v_B[a] > 0.0;
    const bool at_min = p_BG[a] <= limits_.min[a] + limits_.margin && v_B[a] < 0.0;
    if (!at_max && !at_min) continue;
    removed_sq += v_B[a] * v_B[a];
    v_B[a] = 0.0;
    face_ = kFaces[a][at_max ? 1 : 0];
  }
  if (removed_sq == 0.0) return 0.0;
  V_G_C->head<3>() = X_BC.linear().transpose() * v_B;
  return std::sqrt(removed_sq);
}

bool WorkspaceGuard::Stuck(double now, bool held, double error) {
  if (!held) {
    held_since_ = -1.0;
    return false;
  }
  if (held_since_ < 0.0 || error < best_error_ - limits_.progress) {
    held_since_ = now;  // (re)start the clock on arrival and on each real progress
    best_error_ = error;
  }
  return now - held_since_ >= limits_.unreachable_after;
}

}  // namespace femservo::control
