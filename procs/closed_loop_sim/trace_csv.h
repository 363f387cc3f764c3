#pragma once
/// @file
/// The closed-loop simulator's trace: one CSV row per control cycle once the
/// task has targets (femservo_sim --csv; plots.h reads it back).

#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "common/eigen_types.h"
#include "procs/closed_loop_sim/feature_errors.h"

namespace femservo {

/// One control cycle of the trace.
struct TraceRow {
  double t = 0.0;                                  ///< s, simulated
  int task_state = 0;                              ///< control::TaskState as an int
  int model_status = 0;                            ///< deformation_model_t::status
  double tracking_residual = 0.0;                  ///< m
  std::vector<FeatureError> features;              ///< in the order of the header's ids
  Vector6d V_G_C = Vector6d::Zero();               ///< the command, m/s and rad/s in C
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();  ///< m, the gripper in B
  Eigen::VectorXd target_C;                        ///< m, the current step's targets, 3 per feature (empty: NaN)
};

/// Writes the header and the rows. Columns: t, task_state, model_status,
/// tracking_residual_mm; per feature id: e<id>_x/y/z_mm, e<id>_norm_mm,
/// true_e<id>_norm_mm, x/y/z<id>_C (the true marker, m); then v_x..w_z,
/// gripper_x/y/z_B, and per feature id target_x/y/z<id>_C (m; last, so the
/// columns before keep their places). Numbers in the stream's format.
class TraceCsv {
 public:
  /// Writes the header line to `out` (which must outlive this object).
  TraceCsv(std::ostream& out, const std::vector<int>& feature_ids);
  /// One row; `row.features` must have one entry per feature id.
  void Write(const TraceRow& row);

 private:
  std::ostream& out_;
  int features_;
};

}  // namespace femservo
