#include "procs/closed_loop_sim/trace_csv.h"

namespace femservo {

TraceCsv::TraceCsv(std::ostream& out, const std::vector<int>& feature_ids)
    : out_(out), features_(static_cast<int>(feature_ids.size())) {
  out_ << "t,task_state,model_status,tracking_residual_mm";
  for (int id : feature_ids) {
    out_ << ",e" << id << "_x_mm,e" << id << "_y_mm,e" << id << "_z_mm,e" << id << "_norm_mm,true_e" << id
         << "_norm_mm,x" << id << "_C,y" << id << "_C,z" << id << "_C";
  }
  out_ << ",v_x,v_y,v_z,w_x,w_y,w_z,gripper_x_B,gripper_y_B,gripper_z_B";
  for (int id : feature_ids) out_ << ",target_x" << id << "_C,target_y" << id << "_C,target_z" << id << "_C";
  out_ << '\n';
}

void TraceCsv::Write(const TraceRow& row) {
  out_ << row.t << ',' << row.task_state << ',' << row.model_status << ',' << 1e3 * row.tracking_residual;
  for (const FeatureError& f : row.features) {
    const Eigen::Vector3d& e = f.measured_error;
    out_ << ',' << 1e3 * e.x() << ',' << 1e3 * e.y() << ',' << 1e3 * e.z() << ',' << 1e3 * e.norm() << ','
         << 1e3 * f.true_error << ',' << f.p_C_true.x() << ',' << f.p_C_true.y() << ',' << f.p_C_true.z();
  }
  const Vector6d& V = row.V_G_C;
  out_ << ',' << V(0) << ',' << V(1) << ',' << V(2) << ',' << V(3) << ',' << V(4) << ',' << V(5) << ',' << row.p_BG.x()
       << ',' << row.p_BG.y() << ',' << row.p_BG.z();
  const bool has_target = row.target_C.size() == 3 * features_;
  for (int k = 0; k < 3 * features_; ++k) {
    out_ << ',';
    if (has_target) out_ << row.target_C(k);
    else out_ << "nan";
  }
  out_ << '\n';
}

}  // namespace femservo
