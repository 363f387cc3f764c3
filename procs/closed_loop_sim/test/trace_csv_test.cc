#include "procs/closed_loop_sim/trace_csv.h"

#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace femservo {
namespace {

TEST(TraceCsv, WritesTheHeaderOnceAndOneRowPerCycle) {
  std::ostringstream out;
  TraceCsv trace(out, {3, 7});
  EXPECT_EQ(out.str(),
            "t,task_state,model_status,tracking_residual_mm,"
            "e3_x_mm,e3_y_mm,e3_z_mm,e3_norm_mm,true_e3_norm_mm,x3_C,y3_C,z3_C,"
            "e7_x_mm,e7_y_mm,e7_z_mm,e7_norm_mm,true_e7_norm_mm,x7_C,y7_C,z7_C,"
            "v_x,v_y,v_z,w_x,w_y,w_z,gripper_x_B,gripper_y_B,gripper_z_B,"
            "target_x3_C,target_y3_C,target_z3_C,target_x7_C,target_y7_C,target_z7_C\n");
  out.str("");
  TraceRow row;
  row.t = 1.5;
  row.task_state = 1;
  row.model_status = 0;
  row.tracking_residual = 0.0005;
  FeatureError a;
  a.measured_error = Eigen::Vector3d(0.003, 0.0, -0.004);
  a.true_error = 0.002;
  a.p_C_true = Eigen::Vector3d(0.1, 0.2, 0.5);
  FeatureError b;  // not measured: NaN
  b.true_error = 0.001;
  b.p_C_true = Eigen::Vector3d(0.0, 0.0, 0.6);
  row.features = {a, b};
  row.V_G_C << 0.01, 0, 0, 0, 0, -0.1;
  row.p_BG = Eigen::Vector3d(0.5, 0, 0.4);
  row.target_C = (Eigen::VectorXd(6) << 0.1, 0.19, 0.5, 0, -0.01, 0.6).finished();
  trace.Write(row);
  EXPECT_EQ(out.str(),
            "1.5,1,0,0.5,"
            "3,0,-4,5,2,0.1,0.2,0.5,"
            "nan,nan,nan,nan,1,0,0,0.6,"
            "0.01,0,0,0,0,-0.1,0.5,0,0.4,"
            "0.1,0.19,0.5,0,-0.01,0.6\n");
  out.str("");
  row.target_C.resize(0);  // no target: NaN, the columns stay
  trace.Write(row);
  EXPECT_NE(out.str().find(",0.4,nan,nan,nan,nan,nan,nan\n"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace femservo
