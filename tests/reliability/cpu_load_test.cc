// Issues 9 and 20: both cores loaded by busy loops at normal priority for
// 60 s of tasks on the whole simulated system. The bridge and the controller
// report their late ticks and overruns; every ROBOT_STATE stays within the
// velocity, acceleration, joint and workspace limits of
// config/robot_bridge.yaml even when ticks are late; a stream that arrives
// late is a hold (brake, then resume), never a fault; and every task is done.
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>

#include "procs/runtime/clock.h"
#include "tests/reliability/system_rig.h"

namespace femservo::testing {
namespace {

constexpr int kBusyLoops = 3;        // on 2 cores: every process competes
constexpr double kLoadedTime = 60.0; // s of tasks under load

int64_t Overruns(SystemRig& rig, const std::string& name) {
  const std::optional<heartbeat_t> h = rig.Latest(name);
  return h ? h->overruns : -1;
}

// With real-time scheduling (root, or a user with rtprio) and without (a lab
// user on a default install: the busy loops take the cores from the bridge
// and the controller too).
class CpuLoad : public ::testing::TestWithParam<bool> {};

TEST_P(CpuLoad, LimitsHoldWhenTicksAreLate) {
  const bool realtime = GetParam();
  SystemRig rig(0.0, realtime);
  ASSERT_EQ(rig.Launch(), "") << rig.launcher_output();
  const int64_t bridge_before = Overruns(rig, "robot_bridge");
  const int64_t controller_before = Overruns(rig, "controller");
  const int64_t late_before = rig.robot.figures().late_ticks;
  const int64_t holds_before = rig.robot.Latest() ? rig.robot.Latest()->command_holds : 0;
  const double max_period_before = rig.robot.figures().max_period;

  std::vector<std::unique_ptr<TestProcess>> load;
  for (int i = 0; i < kBusyLoops; ++i) {
    load.push_back(std::make_unique<TestProcess>(std::vector<std::string>{"/bin/sh", "-c", "while :; do :; done"}));
  }
  const double t_load = MonotonicSeconds();
  int tasks = 0, done = 0;
  double dy = -0.015;
  while (MonotonicSeconds() - t_load < kLoadedTime) {
    std::unique_ptr<TestProcess> task = rig.StartTask(dy, 20.0);
    ++tasks;
    if (task->Wait(30.0) == 0) ++done;
    dy = -dy;
  }
  for (std::unique_ptr<TestProcess>& p : load) {
    EXPECT_TRUE(p->running()) << "a busy loop ended: the load was not there";
    p->Stop(1.0);
  }
  const LimitFigures f = rig.robot.figures();
  const std::vector<RobotSample> loaded = rig.robot.Since(t_load);
  double v_loaded = 0.0;
  for (const RobotSample& s : loaded) v_loaded = std::max(v_loaded, s.linear_speed);
  int faults = 0;  // latches under load (a fault already there at the start counts)
  for (size_t i = 0; i < loaded.size(); ++i) {
    const bool before = i > 0 && loaded[i - 1].mode == robot_state_t::MODE_FAULT;
    faults += loaded[i].mode == robot_state_t::MODE_FAULT && !before ? 1 : 0;
  }
  const int64_t holds = (loaded.empty() ? holds_before : loaded.back().command_holds) - holds_before;
  const int64_t bridge_after = Overruns(rig, "robot_bridge");
  const int64_t controller_after = Overruns(rig, "controller");
  std::printf("LOAD %s real-time scheduling, %d busy loops on %u cores for %.0f s: %d task(s), %d done\n",
              realtime ? "with" : "without", kBusyLoops, std::thread::hardware_concurrency(),
              MonotonicSeconds() - t_load, tasks, done);
  std::printf("LOAD robot_bridge: late ticks (> 1.5 ms) %lld -> %lld, worst tick period %.1f -> %.1f ms, "
              "HEARTBEAT overruns %lld -> %lld\n",
              static_cast<long long>(late_before), static_cast<long long>(f.late_ticks), 1e3 * max_period_before,
              1e3 * f.max_period, static_cast<long long>(bridge_before), static_cast<long long>(bridge_after));
  std::printf("LOAD controller: HEARTBEAT overruns %lld -> %lld\n", static_cast<long long>(controller_before),
              static_cast<long long>(controller_after));
  std::printf("LOAD command timeouts: %lld hold(s) (brake to rest, resumed by the next command), %d fault(s); "
              "tasks %d of %d done\n",
              static_cast<long long>(holds), faults, done, tasks);
  std::printf("LOAD limits over %lld ROBOT_STATE (%zu under load): breaches %lld; max |dq|/limit %.3f, "
              "max mean |ddq|/limit %.3f, |v_G| %.4f of %.3f m/s (%.4f under load), |w_G| %.4f of %.3f rad/s, "
              "workspace margin %.3f m, joint margin %.3f rad\n",
              static_cast<long long>(f.states), loaded.size(), static_cast<long long>(f.breaches), f.max_dq_ratio,
              f.max_ddq_ratio, f.max_v, f.v_max, v_loaded, f.max_w, f.w_max, f.min_workspace_margin,
              f.min_joint_margin);
  EXPECT_EQ(f.breaches, 0) << f.first_breach;
  EXPECT_EQ(faults, 0) << "a fault under load: '" << rig.robot.fault() << "'\n" << rig.Describe();
  EXPECT_EQ(done, tasks) << rig.Describe();
  EXPECT_GE(tasks, 2);
  EXPECT_GT(v_loaded, 0.003) << "the robot hardly moved under load: the limits were not exercised";
  EXPECT_GT(loaded.size(), 1000u) << "ROBOT_STATE barely arrived under load";
  EXPECT_GE(bridge_after, bridge_before);
  EXPECT_GE(controller_after, controller_before);
  EXPECT_GE(f.late_ticks, late_before);
}

INSTANTIATE_TEST_SUITE_P(Scheduling, CpuLoad, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? std::string("RealTime") : std::string("NotRealTime");
                         });

}  // namespace
}  // namespace femservo::testing
