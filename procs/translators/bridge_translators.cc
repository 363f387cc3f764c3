#include "procs/translators/bridge_translators.h"

#include "procs/runtime/config_eigen.h"

namespace femservo {

static_assert(static_cast<int8_t>(bridge::Mode::kIdle) == robot_state_t::MODE_IDLE &&
                  static_cast<int8_t>(bridge::Mode::kArmed) == robot_state_t::MODE_ARMED &&
                  static_cast<int8_t>(bridge::Mode::kRunning) == robot_state_t::MODE_RUNNING &&
                  static_cast<int8_t>(bridge::Mode::kStopping) == robot_state_t::MODE_STOPPING &&
                  static_cast<int8_t>(bridge::Mode::kFault) == robot_state_t::MODE_FAULT,
              "bridge::Mode and robot_state_t::MODE_* must agree");

bridge::GripperCommand GripperCommandFromMessage(const gripper_cmd_t& m) {
  bridge::GripperCommand c;
  c.utime = m.header.utime;
  c.seq = m.header.seq;
  c.source_seq = m.source_seq;
  c.source_utime = m.source_utime;
  c.session = m.session;
  c.twist_frame = m.twist_frame;
  c.V_G << m.v[0], m.v[1], m.v[2], m.w[0], m.w[1], m.w[2];
  c.stop = m.stop;
  c.timeout = m.timeout;
  return c;
}

void RobotStateToMessage(const bridge::BridgeOutput& o, const bridge::JointMeasurement& measured, robot_state_t* m) {
  for (int i = 0; i < 7; ++i) {
    m->q[i] = measured.q(i);
    m->dq[i] = measured.dq(i);
    m->dq_cmd[i] = o.dq_cmd(i);
  }
  PoseToRowMajor(o.X_BG, m->X_BG);
  PoseToRowMajor(o.X_CG, m->X_CG);
  for (int i = 0; i < 6; ++i) m->V_G_C[i] = o.V_G_C(i);
  m->mode = static_cast<int8_t>(o.mode);
  m->fault = o.reason_text;
  m->session = o.session;
  m->last_cmd_seq = o.last_cmd_seq;
  m->cmd_age = o.cmd_age;
  m->twist_scale = o.twist_scale;
  m->command_holds = o.command_holds;
}

}  // namespace femservo
