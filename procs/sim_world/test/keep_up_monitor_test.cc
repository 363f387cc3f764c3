#include "procs/sim_world/keep_up_monitor.h"

#include <gtest/gtest.h>

namespace femservo {
namespace {

// Feeds one window of `ticks` loop periods of `period` wall s each, a
// physics step of `step_wall` / `step_cpu` s in every one, the clock going at
// `factor`, `missed` overruns spread over it; returns the verdict that closes it.
KeepUpVerdict Window(KeepUpMonitor& m, double t0, int ticks, double period, double factor, int missed,
                     double step_wall, double step_cpu, int64_t overruns0 = 0) {
  std::optional<KeepUpVerdict> v;
  for (int k = 0; k <= ticks && !v; ++k) {
    const double wall = t0 + period * k;
    if (k > 0) m.AddStep(step_wall, step_cpu);
    v = m.Tick(wall, factor * wall, overruns0 + static_cast<int64_t>(missed) * k / ticks, factor);
  }
  EXPECT_TRUE(v.has_value());
  return v.value_or(KeepUpVerdict{});
}

TEST(KeepUpMonitor, WallClockKeepingUpSaysNothing) {
  KeepUpMonitor m(0.01, 2.0, 0.05, /*simulated=*/false);
  // 200 periods of 10 ms, steps of 4 ms, 3 missed (1.5 %: tolerated).
  const KeepUpVerdict v = Window(m, 100.0, 200, 0.01, 1.0, 3, 0.004, 0.0035);
  EXPECT_TRUE(v.keeps_up);
  EXPECT_EQ(v.missed, 3);
  EXPECT_EQ(v.ticks, 201);  // the tick that opened the window and the 200 after it
  EXPECT_NEAR(v.step_wall, 0.004, 1e-12);
  EXPECT_NEAR(v.measured_factor, 1.0, 1e-9);
  EXPECT_EQ(v.Describe(), "");
}

TEST(KeepUpMonitor, WallClockFallingBehindNamesTheFiguresAndTheFix) {
  KeepUpMonitor m(0.005, 2.0, 0.05, false);
  // Steps of 9.1 ms for a 5 ms step: the loop runs every ~9.1 ms and misses the rest.
  const KeepUpVerdict v = Window(m, 0.0, 220, 0.0091, 1.0, 180, 0.0091, 0.0087);
  EXPECT_FALSE(v.keeps_up);
  EXPECT_EQ(v.missed, 180);
  // It managed ~55 % of real time; 0.8 of that, rounded down to 0.05.
  EXPECT_DOUBLE_EQ(v.suggested_factor, 0.4);
  const std::string d = v.Describe();
  EXPECT_NE(d.find("cannot keep up: true object steps take 9.1 ms (8.7 ms CPU) for a 5 ms physics step"),
            std::string::npos) << d;
  EXPECT_NE(d.find("180 of 401 steps missed in 2.0 s"), std::string::npos) << d;
  EXPECT_NE(d.find("femservo launch --time-factor 0.40"), std::string::npos) << d;
}

TEST(KeepUpMonitor, OnSimClockItSaysWhichFactorItFollows) {
  KeepUpMonitor m(0.01, 2.0, 0.05, /*simulated=*/true);
  // Time factor 0.5: a 10 ms step has 20 ms of wall time; it takes 9 ms.
  const KeepUpVerdict v = Window(m, 0.0, 100, 0.02, 0.5, 0, 0.009, 0.0085);
  EXPECT_TRUE(v.keeps_up);
  EXPECT_NEAR(v.measured_factor, 0.5, 1e-9);
  EXPECT_NEAR(v.budget(), 0.02, 1e-12);
  EXPECT_EQ(v.Describe(), "follows SIM_CLOCK at time factor 0.50 (measured 0.50); true object steps take 9 ms "
                          "(8.5 ms CPU) of a 20 ms budget");
}

TEST(KeepUpMonitor, OnSimClockTooFastItAsksForASlowerFactor) {
  KeepUpMonitor m(0.005, 2.0, 0.05, true);
  // Factor 0.5 (10 ms of wall per step) but steps take 20 ms: half are missed.
  const KeepUpVerdict v = Window(m, 0.0, 100, 0.02, 0.5, 100, 0.02, 0.019);
  EXPECT_FALSE(v.keeps_up);
  EXPECT_DOUBLE_EQ(v.suggested_factor, 0.2);  // 0.8 x min(0.5 x 0.5, 5 / 20)
  const std::string d = v.Describe();
  EXPECT_NE(d.find("cannot keep up with SIM_CLOCK at time factor 0.50"), std::string::npos) << d;
  EXPECT_NE(d.find("(10 ms of wall time at that factor)"), std::string::npos) << d;
  EXPECT_NE(d.find("--time-factor 0.20"), std::string::npos) << d;
}

TEST(KeepUpMonitor, WindowsFollowEachOtherAndCountOnlyTheirOwnOverruns) {
  KeepUpMonitor m(0.01, 1.0, 0.05, false);
  const KeepUpVerdict a = Window(m, 0.0, 100, 0.01, 1.0, 50, 0.012, 0.011);
  EXPECT_FALSE(a.keeps_up);
  // The next window starts at the tick that closed the first: 50 overruns so far, none more.
  const KeepUpVerdict b = Window(m, 1.0, 100, 0.01, 1.0, 0, 0.003, 0.003, /*overruns0=*/50);
  EXPECT_TRUE(b.keeps_up);
  EXPECT_EQ(b.missed, 0);
  EXPECT_NEAR(b.step_wall, 0.003, 1e-12);
}

TEST(KeepUpMonitor, NoStepsYetIsJudgedOnTheLoopAlone) {
  KeepUpMonitor m(0.01, 2.0, 0.05, false);
  std::optional<KeepUpVerdict> v;
  for (int k = 0; k <= 200 && !v; ++k) v = m.Tick(0.01 * k, 0.01 * k, 0, 1.0);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->keeps_up);
  EXPECT_EQ(v->steps, 0);
}

TEST(KeepUpMonitor, RejectsNonsense) {
  EXPECT_THROW(KeepUpMonitor(0.0, 2.0, 0.05, false), std::invalid_argument);
  EXPECT_THROW(KeepUpMonitor(0.01, 0.0, 0.05, false), std::invalid_argument);
  EXPECT_THROW(KeepUpMonitor(0.01, 2.0, 1.5, false), std::invalid_argument);
}

}  // namespace
}  // namespace femservo
