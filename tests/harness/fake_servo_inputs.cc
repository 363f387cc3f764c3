#include "tests/harness/fake_servo_inputs.h"

#include <chrono>

#include <Eigen/Geometry>

#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/runtime/clock.h"
#include "procs/runtime/config_eigen.h"
#include "tests/harness/test_key.h"

namespace femservo::testing {

FakeServoInputs::FakeServoInputs(LcmNode& node, int64_t robot_session)
    : node_(node), robot_session_(robot_session), thread_([this] { Run(); }) {}

FakeServoInputs::~FakeServoInputs() {
  stop_ = true;
  thread_.join();
}

task_t FakeServoInputs::StartTask() {
  task_t t{};
  t.header = {WallUtime(), 0, "C"};
  t.task_id = 17;
  t.action = task_t::ACTION_START;
  t.n_features = 1;
  t.feature_ids = {5};
  t.n_steps = 1;
  t.n_targets = 3;
  t.targets_C = {0.0, 0.0, 0.5};
  t.tolerance = 0.002;
  t.hold = 0.5;
  t.mac_size = 0;
  return SignedWithHostKey(t);
}

void FakeServoInputs::Run() {
  int64_t seq = 0;
  while (!stop_) {
    const int64_t now = WallUtime();
    if (features_on) {
      feature_points_t f{};
      f.header = {now, seq, "C"};
      f.source_seq = seq;
      f.n = 1;
      f.ids = {5};
      f.n3 = 3;
      f.p_C = {0.02, 0.0, 0.5};
      f.valid = {feature_valid.load()};
      f.quality = {1.0f};
      node_.Publish("FEATURE_POINTS", f);
    }
    deformation_model_t m{};
    m.header = {now, seq, "C"};
    m.n_features = 1;
    m.feature_ids = {5};
    m.n3 = 3;
    m.J_D.assign(3, std::vector<double>(6, 0.0));
    m.J_S.assign(3, std::vector<double>(6, 0.0));
    for (int i = 0; i < 3; ++i) {
      m.J_D[i][i] = 1.0;
      m.J_S[i][i] = with_J_S ? 1.0 : 0.0;
    }
    m.gamma = {0.0, 0.01, 0.0};
    m.x_f = {0.02, 0.0, 0.5};
    m.h = 1.0 / 30;
    m.status = deformation_model_t::STATUS_TRACKED;
    m.valid = model_valid;
    node_.Publish("DEFORMATION_MODEL", m);
    if (robot_session_ > 0) {
      robot_state_t rs{};
      rs.header = {now, seq, "B"};
      rs.session = robot_session_;
      rs.last_cmd_seq = -1;
      // The gripper mid-workspace (0.5, 0, 0.4) m in B; the camera 1 m in
      // front of it looking back along -x_B.
      Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity(), X_BG = Eigen::Isometry3d::Identity();
      X_BC.linear() << 0, 0, -1, -1, 0, 0, 0, 1, 0;
      X_BC.translation() << 1.5, 0.0, 0.4;
      X_BG.translation() << 0.5, 0.0, 0.4;
      PoseToRowMajor(X_BG, rs.X_BG);
      PoseToRowMajor(X_BC.inverse() * X_BG, rs.X_CG);
      node_.Publish("ROBOT_STATE", rs);
    }
    ++seq;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace femservo::testing
