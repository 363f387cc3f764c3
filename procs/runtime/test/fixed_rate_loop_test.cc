#include "procs/runtime/fixed_rate_loop.h"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace femservo {
namespace {

// Drives a SimClock from a second thread so the loop runs in simulated time.
TEST(FixedRateLoop, RunsOncePerPeriodOfSimulatedTime) {
  SimClock clock(1'000'000);
  clock.Set(1'000'000);  // the first SIM_CLOCK message: the loop starts from it
  StopToken stop;
  FixedRateLoop loop(clock, 0.01, stop);
  std::vector<int64_t> times;
  std::vector<double> dts;
  std::thread driver([&] {
    for (int i = 1; i <= 100; ++i) {
      ASSERT_TRUE(clock.WaitUntilSleeping(30.0));
      clock.Set(1'000'000 + i * 1000);  // 1 ms steps, 100 ms in all
    }
    ASSERT_TRUE(clock.WaitUntilSleeping(30.0));
    stop.RequestStop();
  });
  loop.Run([&](int64_t now, double dt) {
    times.push_back(now);
    dts.push_back(dt);
  });
  driver.join();
  ASSERT_EQ(times.size(), 11u);
  for (size_t i = 1; i < times.size(); ++i) {
    EXPECT_EQ(times[i] - times[i - 1], 10'000);
    EXPECT_NEAR(dts[i], 0.01, 1e-12);
  }
  EXPECT_EQ(loop.stats().overruns.load(), 0);
}

TEST(FixedRateLoop, CountsMissedPeriodsAndDoesNotBurst) {
  SimClock clock(0);
  clock.Set(0);
  StopToken stop;
  FixedRateLoop loop(clock, 0.01, stop);
  std::vector<int64_t> times;
  std::thread driver([&] {
    auto step = [&](int64_t t) {
      ASSERT_TRUE(clock.WaitUntilSleeping(30.0));
      clock.Set(t);
    };
    for (int i = 1; i <= 50; ++i) step(i * 1000);
    step(105'000);  // time jumps 55 ms at once, as after a stalled wake-up
    for (int i = 106; i <= 130; ++i) step(i * 1000);
    ASSERT_TRUE(clock.WaitUntilSleeping(30.0));
    stop.RequestStop();
  });
  loop.Run([&](int64_t now, double) { times.push_back(now); });
  driver.join();
  // Ticks at 0, 10, ..., 50 ms; the late one at 105 ms; then the schedule
  // resumes in phase at 110, 120, 130 ms: no burst of catch-up ticks.
  const std::vector<int64_t> expected = {0, 10'000, 20'000, 30'000, 40'000, 50'000, 105'000,
                                         110'000, 120'000, 130'000};
  EXPECT_EQ(times, expected);
  // The deadlines 60..100 ms were late by a period or more: 60 ran late, 70-100 skipped.
  EXPECT_EQ(loop.stats().overruns.load(), 4);
}

TEST(FixedRateLoop, WaitsForTheFirstSimulatedTime) {
  SimClock clock(0);
  StopToken stop;
  FixedRateLoop loop(clock, 0.01, stop);
  std::vector<int64_t> times;
  std::thread driver([&] {
    ASSERT_TRUE(clock.WaitUntilSleeping(30.0));
    EXPECT_TRUE(times.empty());  // no tick before the clock has a time
    clock.Set(5'000'000);
    ASSERT_TRUE(clock.WaitUntilSleeping(30.0));
    stop.RequestStop();
  });
  loop.Run([&](int64_t now, double) { times.push_back(now); });
  driver.join();
  EXPECT_EQ(times, std::vector<int64_t>{5'000'000});
}

TEST(FixedRateLoop, StopsPromptlyOnWallClock) {
  WallClock clock;
  StopToken stop;
  FixedRateLoop loop(clock, 10.0, stop);  // a 10 s period: only a stop ends the sleep
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    stop.RequestStop();
  });
  const double t0 = MonotonicSeconds();
  int ticks = 0;
  loop.Run([&](int64_t, double) { ++ticks; });
  stopper.join();
  EXPECT_EQ(ticks, 1);
  EXPECT_LT(MonotonicSeconds() - t0, 5.0);  // far below the period; wide margin for a loaded host
}

TEST(FixedRateLoop, RejectsBadPeriod) {
  WallClock clock;
  StopToken stop;
  EXPECT_THROW(FixedRateLoop(clock, 0.0, stop), std::invalid_argument);
  EXPECT_THROW(FixedRateLoop(clock, -1.0, stop), std::invalid_argument);
}

}  // namespace
}  // namespace femservo
