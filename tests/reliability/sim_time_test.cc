// Issue 6: the whole simulated system under `femservo launch --time-factor 0.5`
// runs on SIM_CLOCK at half of real time: simulated time goes at about half
// the wall rate, sim_world publishes its truth at its rate in simulated time
// and says which factor it follows, ROBOT_STATE flows in simulated time, and a
// task still completes. Margins are wide: the host is a loaded 2-core VM.
#include <algorithm>
#include <cstdio>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "femservo/sim_clock_t.hpp"
#include "femservo/sim_object_truth_t.hpp"
#include "procs/runtime/clock.h"
#include "tests/harness/shipped_sim_world.h"
#include "tests/reliability/system_rig.h"

namespace femservo::testing {
namespace {

constexpr double kTimeFactor = 0.5;

// (wall receipt, stamp) of the first and newest message of a channel, and a count.
struct Span {
  std::mutex mutex;
  double first_wall = -1.0, last_wall = -1.0;
  int64_t first_utime = 0, last_utime = 0, count = 0;
  void Add(double wall, int64_t utime) {
    std::lock_guard<std::mutex> lock(mutex);
    if (first_wall < 0.0) {
      first_wall = wall;
      first_utime = utime;
    }
    last_wall = wall;
    last_utime = utime;
    ++count;
  }
  struct Snapshot {
    double wall;
    int64_t utime, count;
  };
  Snapshot Now() {
    std::lock_guard<std::mutex> lock(mutex);
    return {last_wall, last_utime, count};
  }
};

TEST(SimTime, WholeSystemAtHalfRealTimeCompletesATask) {
  Span clock, truth, robot;  // before the rig: its node stops before they die
  SystemRig rig(kTimeFactor);
  rig.test.node.Subscribe<sim_clock_t>("SIM_CLOCK", [&](const sim_clock_t& m, const RxInfo& rx) {
    clock.Add(rx.recv_mono, m.header.utime);
  });
  rig.test.node.Subscribe<sim_object_truth_t>("SIM_OBJECT_TRUTH", [&](const sim_object_truth_t& m, const RxInfo& rx) {
    truth.Add(rx.recv_mono, m.header.utime);
  });
  rig.test.node.Subscribe<robot_state_t>("ROBOT_STATE", [&](const robot_state_t& m, const RxInfo& rx) {
    robot.Add(rx.recv_mono, m.header.utime);
  });
  ASSERT_EQ(rig.Launch(150.0), "") << rig.launcher_output() << "\n" << rig.Describe();

  // (a)-(b): over 6 s of wall time, simulated time and what is stamped in it.
  const Span::Snapshot c0 = clock.Now(), t0 = truth.Now(), r0 = robot.Now();
  std::this_thread::sleep_for(std::chrono::seconds(6));
  const Span::Snapshot c1 = clock.Now(), t1 = truth.Now(), r1 = robot.Now();
  const double wall = c1.wall - c0.wall;
  const double sim = 1e-6 * static_cast<double>(c1.utime - c0.utime);
  const double factor = sim / wall;
  const double truth_sim = 1e-6 * static_cast<double>(t1.utime - t0.utime);
  const double truth_rate = static_cast<double>(t1.count - t0.count) / truth_sim;
  const double robot_sim = 1e-6 * static_cast<double>(r1.utime - r0.utime);
  const double robot_rate = static_cast<double>(r1.count - r0.count) / robot_sim;
  std::printf("FIGURE time factor %.2f asked: %.3f measured (%.2f s of SIM_CLOCK over %.2f s of wall time, "
              "%lld messages)\n",
              kTimeFactor, factor, sim, wall, static_cast<long long>(c1.count - c0.count));
  std::printf("FIGURE SIM_OBJECT_TRUTH %.1f Hz in simulated time (%.1f Hz wall); ROBOT_STATE %.0f Hz in simulated "
              "time (%.0f Hz wall)\n",
              truth_rate, static_cast<double>(t1.count - t0.count) / (t1.wall - t0.wall), robot_rate,
              static_cast<double>(r1.count - r0.count) / (r1.wall - r0.wall));
  // A loaded host drops the clock below the factor asked (a late tick is
  // published once, not caught up), never above it.
  EXPECT_GT(factor, 0.3);
  EXPECT_LT(factor, 0.56);
  const double expected_truth = ShippedTruthRate();  // Hz in simulated time; a late tick skips one
  EXPECT_GT(truth_rate, 0.6 * expected_truth);
  EXPECT_LT(truth_rate, 1.05 * expected_truth);
  EXPECT_GT(robot_rate, 500.0);  // state_rate 1 kHz in simulated time; a late tick skips one
  EXPECT_LT(robot_rate, 1050.0);
  // Stamps are simulated time: they follow SIM_CLOCK, not the wall clock.
  const int64_t wall_now = WallUtime();
  EXPECT_LT(r1.utime, wall_now - 1'000'000) << "ROBOT_STATE is stamped in wall time";
  EXPECT_LE(r1.utime, c1.utime + 2000);

  const std::optional<heartbeat_t> world = rig.Latest("sim_world");
  ASSERT_TRUE(world);
  std::printf("FIGURE sim_world: '%s'\n", world->detail.c_str());
  EXPECT_NE(world->detail.find("SIM_CLOCK at time factor 0.50"), std::string::npos) << world->detail;
  const std::optional<heartbeat_t> source = rig.Latest("sim_clock");
  ASSERT_TRUE(source);
  std::printf("FIGURE sim_clock: '%s'\n", source->detail.c_str());

  // (c): a short task (feature 1 by 15 mm) still completes.
  const double task_start = MonotonicSeconds();
  const int64_t task_sim_start = clock.Now().utime;
  std::unique_ptr<TestProcess> task = rig.StartTask(-0.015, 60.0);
  const int rc = task->Wait(150.0);
  const double task_wall = MonotonicSeconds() - task_start;
  const double task_sim = 1e-6 * static_cast<double>(clock.Now().utime - task_sim_start);
  std::printf("FIGURE task at time factor %.2f: exit %d after %.1f s wall, %.1f s simulated\n", kTimeFactor, rc,
              task_wall, task_sim);
  EXPECT_EQ(rc, 0) << task->output() << "\n" << rig.Describe();
  const LimitFigures f = rig.robot.figures();
  EXPECT_EQ(f.breaches, 0) << f.first_breach;
}

}  // namespace
}  // namespace femservo::testing
