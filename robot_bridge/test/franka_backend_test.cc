// FrankaBackend through the libfranka mock (robot_bridge/test/mock_franka).
#include "robot_bridge/franka_backend.h"

#include <cmath>
#include <string>

#include <franka/exception.h>
#include <gtest/gtest.h>

#include "franka_mock.h"
#include "robot_bridge/bridge_core.h"

namespace femservo {
namespace bridge {
namespace {

std::array<double, 7> ReadyArray() {
  return {0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4};
}

// What the process does in the 1 kHz callback: advance the clock by the
// period libfranka reports, feed the commands that arrived, tick the core.
class CoreHandler : public CycleHandler {
 public:
  explicit CoreHandler(BridgeCore* core) : core_(core) {}
  CycleCommand OnCycle(const JointMeasurement& measured, double period) override {
    now_ += period;
    if (cycles_ == 0) core_->Start(now_, measured);
    if (cycles_ == 1) core_->Arm(7, now_);
    if (cycles_ >= 2 && cycles_ < 500 && cycles_ % 16 == 2) {
      GripperCommand c;
      c.seq = ++seq_;
      c.session = 7;
      c.utime = kWall0 + static_cast<int64_t>(now_ * 1e6);
      c.source_utime = c.utime;
      c.twist_frame = 1;
      c.V_G << 0.1, 0.0, -0.05, 0.0, 0.0, 0.2;
      core_->OnCommand(c, now_, c.utime);
    }
    if (cycles_ == 500) core_->Stop();
    ++cycles_;
    const BridgeOutput& out = core_->Tick(now_, measured);
    CycleCommand cmd;
    cmd.dq = out.dq_cmd;
    cmd.finished = cycles_ > 520 && out.mode == Mode::kArmed && out.dq_cmd.norm() == 0.0;
    return cmd;
  }
  static constexpr int64_t kWall0 = 1'700'000'000'000'000;
  BridgeCore* core_;
  double now_ = 0.0;
  int cycles_ = 0;
  int64_t seq_ = 0;
};

BridgeConfig Config() {
  BridgeConfig config;
  config.heartbeat_timeout = 0.0;
  return config;
}

TEST(FrankaBackend, OpensWithRealtimeConfigFromTheKernel) {
  franka_mock::Reset(ReadyArray());
  franka_mock::script().realtime_kernel = false;
  FrankaConfig config;
  config.address = "172.16.0.2";
  {
    FrankaBackend backend(config);
    EXPECT_FALSE(backend.realtime());
    EXPECT_EQ(franka_mock::script().realtime_config, franka::RealtimeConfig::kIgnore);
    EXPECT_EQ(franka_mock::script().address, "172.16.0.2");
  }
  franka_mock::script().realtime_kernel = true;
  FrankaBackend backend(config);
  EXPECT_TRUE(backend.realtime());
  EXPECT_EQ(franka_mock::script().realtime_config, franka::RealtimeConfig::kEnforce);
}

TEST(FrankaBackend, ConnectionFailureThrowsFrankaException) {
  franka_mock::Reset(ReadyArray());
  franka_mock::script().connect_fails = true;
  FrankaConfig config;
  config.address = "10.0.0.1";
  EXPECT_THROW(FrankaBackend{config}, franka::NetworkException);
  config.address = "";
  EXPECT_THROW(FrankaBackend{config}, std::invalid_argument);
}

TEST(FrankaBackend, RunsTheCoreThroughJointVelocitiesAndFinishesAtRest) {
  franka_mock::Reset(ReadyArray());
  franka_mock::script().lost_every = 97;  // libfranka reports 2 ms periods now and then
  FrankaConfig config;
  config.address = "robot";
  FrankaBackend backend(config);
  BridgeCore core(Config());
  CoreHandler handler(&core);
  ASSERT_TRUE(backend.Run(&handler)) << backend.last_error();
  const franka_mock::Script& s = franka_mock::script();
  EXPECT_TRUE(s.finished);
  EXPECT_TRUE(s.limit_rate);
  EXPECT_DOUBLE_EQ(s.cutoff_frequency, 100.0);
  EXPECT_EQ(s.recoveries, 0);  // never without an explicit re-arm
  ASSERT_GT(s.commands.size(), 500u);
  double peak = 0.0;
  for (const auto& dq : s.commands) {
    for (double v : dq) peak = std::max(peak, std::abs(v));
  }
  EXPECT_GT(peak, 0.05);  // it moved
  for (double v : s.commands.back()) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(core.mode(), Mode::kArmed);
  EXPECT_STREQ(backend.last_error(), "");
}

TEST(FrankaBackend, ReflexEndsRunAndRecoveryIsExplicit) {
  franka_mock::Reset(ReadyArray());
  franka_mock::script().fail_at_cycle = 200;
  FrankaConfig config;
  config.address = "robot";
  FrankaBackend backend(config);
  BridgeCore core(Config());
  CoreHandler handler(&core);
  EXPECT_FALSE(backend.Run(&handler));
  EXPECT_NE(std::string(backend.last_error()).find("cartesian_reflex"), std::string::npos);
  EXPECT_EQ(franka_mock::script().recoveries, 0);
  // The process reports the error to the core, which latches a fault.
  core.OnBackendError(backend.ReadOnce());
  core.Tick(handler.now_ + 1e-3, backend.ReadOnce());
  EXPECT_EQ(core.mode(), Mode::kFault);
  EXPECT_EQ(core.output().reason, StopReason::kBackendError);
  // Re-arm: the process calls Recover() first, then Arm().
  EXPECT_TRUE(backend.Recover());
  EXPECT_EQ(franka_mock::script().recoveries, 1);
  EXPECT_TRUE(core.Arm(8, handler.now_ + 2e-3));
  franka_mock::script().recovery_fails = true;
  EXPECT_FALSE(backend.Recover());
  EXPECT_NE(std::string(backend.last_error()).find("recovery failed"), std::string::npos);
}

class StepHandler : public CycleHandler {
 public:
  CycleCommand OnCycle(const JointMeasurement&, double) override {
    CycleCommand cmd;
    cmd.dq(0) = ++cycles > 3 ? 1.0 : 0.0;  // a velocity step: what the bridge never sends
    return cmd;
  }
  int cycles = 0;
};

TEST(FrankaBackend, AVelocityStepIsRejectedByTheController) {
  franka_mock::Reset(ReadyArray());
  FrankaConfig config;
  config.address = "robot";
  FrankaBackend backend(config);
  StepHandler handler;
  EXPECT_FALSE(backend.Run(&handler));
  EXPECT_NE(std::string(backend.last_error()).find("velocity_discontinuity"), std::string::npos);
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
