// The robot_bridge's edge without LCM transport: a GRIPPER_CMD becomes the
// core's command field for field, and a tick's output becomes ROBOT_STATE.
#include "procs/translators/bridge_translators.h"

#include <gtest/gtest.h>

#include "procs/runtime/config_eigen.h"

namespace femservo {
namespace {

TEST(BridgeTranslators, GripperCommandKeepsEveryFieldTheGateJudges) {
  gripper_cmd_t m{};
  m.header.utime = 123;
  m.header.seq = 9;
  m.source_seq = 8;
  m.source_utime = 100;
  m.session = 77;
  m.twist_frame = gripper_cmd_t::FRAME_B;
  for (int k = 0; k < 3; ++k) {
    m.v[k] = 0.01 * (k + 1);
    m.w[k] = -0.1 * (k + 1);
  }
  m.stop = true;
  m.timeout = 0.25;
  const bridge::GripperCommand c = GripperCommandFromMessage(m);
  EXPECT_EQ(c.utime, 123);
  EXPECT_EQ(c.seq, 9);
  EXPECT_EQ(c.source_seq, 8);
  EXPECT_EQ(c.source_utime, 100);
  EXPECT_EQ(c.session, 77);
  EXPECT_EQ(c.twist_frame, gripper_cmd_t::FRAME_B);
  EXPECT_DOUBLE_EQ(c.V_G(2), 0.03);
  EXPECT_DOUBLE_EQ(c.V_G(3), -0.1);
  EXPECT_DOUBLE_EQ(c.V_G(5), -0.3);
  EXPECT_TRUE(c.stop);
  EXPECT_DOUBLE_EQ(c.timeout, 0.25);
}

TEST(BridgeTranslators, RobotStateCarriesTheTicksOutputAndMeasurement) {
  bridge::BridgeOutput o;
  bridge::JointMeasurement measured;
  for (int i = 0; i < 7; ++i) {
    measured.q(i) = 0.1 * i;
    measured.dq(i) = -0.01 * i;
    o.dq_cmd(i) = 0.02 * i;
  }
  o.X_BG.translation() = Eigen::Vector3d(0.4, 0.1, 0.3);
  o.X_CG.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  o.V_G_C << 1, 2, 3, 4, 5, 6;
  o.mode = bridge::Mode::kFault;
  o.reason_text = "joint 4 velocity limit";
  o.session = 5;
  o.last_cmd_seq = 31;
  o.cmd_age = 0.02;
  o.twist_scale = 0.5;
  o.command_holds = 2;
  robot_state_t m{};
  RobotStateToMessage(o, measured, &m);
  EXPECT_DOUBLE_EQ(m.q[6], 0.6);
  EXPECT_DOUBLE_EQ(m.dq[3], -0.03);
  EXPECT_DOUBLE_EQ(m.dq_cmd[5], 0.1);
  EXPECT_TRUE(PoseFromRowMajor(m.X_BG).isApprox(o.X_BG));
  EXPECT_TRUE(PoseFromRowMajor(m.X_CG).isApprox(o.X_CG));
  EXPECT_DOUBLE_EQ(m.V_G_C[4], 5.0);
  EXPECT_EQ(m.mode, robot_state_t::MODE_FAULT);
  EXPECT_EQ(m.fault, "joint 4 velocity limit");
  EXPECT_EQ(m.session, 5);
  EXPECT_EQ(m.last_cmd_seq, 31);
  EXPECT_DOUBLE_EQ(m.cmd_age, 0.02);
  EXPECT_DOUBLE_EQ(m.twist_scale, 0.5);
  EXPECT_EQ(m.command_holds, 2);
}

}  // namespace
}  // namespace femservo
