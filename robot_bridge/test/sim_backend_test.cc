#include "robot_bridge/sim_backend.h"

#include <cmath>

#include <gtest/gtest.h>

#include "robot_bridge/jerk_limiter.h"

namespace femservo {
namespace bridge {
namespace {

TEST(SimPanda, IntegratesTheVelocityRampExactly) {
  SimPanda sim{SimConfig{}};
  const Vector7d q0 = sim.state().q;
  const Vector7d v = Vector7d::Constant(0.001);
  ASSERT_TRUE(sim.Step(1e-3, v));  // ramp 0 -> v over 1 ms
  EXPECT_LT((sim.state().q - (q0 + 0.5 * v * 1e-3)).norm(), 1e-15);
  ASSERT_TRUE(sim.Step(0.1, v));  // a late wake-up: 100 ms at v
  EXPECT_LT((sim.state().q - (q0 + 0.5 * v * 1e-3 + v * 0.1)).norm(), 1e-15);
  EXPECT_EQ(sim.state().dq, v);
}

TEST(SimPanda, VelocityStepTripsTheReflex) {
  SimPanda sim{SimConfig{}};
  EXPECT_FALSE(sim.Step(1e-3, Vector7d::Constant(0.5)));  // 500 rad/s^2
  EXPECT_TRUE(sim.reflex());
  EXPECT_STREQ(sim.reflex_text(), "reflex: joint_motion_generator_velocity_discontinuity");
  EXPECT_EQ(sim.state().dq.norm(), 0.0);
  EXPECT_FALSE(sim.Step(1e-3, Vector7d::Zero()));  // latched
  sim.ClearReflex();
  EXPECT_TRUE(sim.Step(1e-3, Vector7d::Zero()));
}

TEST(SimPanda, NonFiniteCommandTripsTheReflex) {
  SimPanda sim{SimConfig{}};
  Vector7d v = Vector7d::Zero();
  v(2) = std::nan("");
  EXPECT_FALSE(sim.Step(1e-3, v));
  EXPECT_STREQ(sim.reflex_text(), "reflex: non-finite joint velocity command");
}

TEST(SimPanda, AccelerationStepTripsTheJerkReflex) {
  SimPanda sim{SimConfig{}};
  // 5 then 13 rad/s^2 on joint 1: jerk 8000 rad/s^3 > 7500.
  Vector7d v1 = Vector7d::Zero(), v2 = Vector7d::Zero();
  v1(0) = 0.005;
  v2(0) = 0.018;
  ASSERT_TRUE(sim.Step(1e-3, v1));
  EXPECT_FALSE(sim.Step(1e-3, v2));
  EXPECT_STREQ(sim.reflex_text(), "reflex: joint_motion_generator_acceleration_discontinuity");
}

TEST(SimPanda, LimiterTrajectoryNeverTripsWhateverThePeriods) {
  const JointLimits limits = JointLimits::FromMargins(LimitMargins{});
  JerkLimiter lim(limits);
  SimConfig config;
  SimPanda sim(config);
  lim.Reset(config.q0);
  const double periods[] = {1e-3, 1e-4, 0.05, 1e-3, 2e-4, 0.1, 1e-3, 1e-3};
  Vector7d target = Vector7d::Constant(0.8);
  for (int k = 0; k < 400; ++k) {
    if (k % 37 == 0) target = -target;
    const double dt = periods[k % 8];
    lim.Step(target, dt);
    ASSERT_TRUE(sim.Step(dt, lim.v())) << sim.reflex_text() << " at " << k;
  }
}

TEST(SimPanda, LatencyDelaysTheCommand) {
  SimConfig config;
  config.latency_cycles = 3;
  SimPanda sim(config);
  const Vector7d v = Vector7d::Constant(1e-3);
  for (int k = 0; k < 3; ++k) {
    sim.Step(1e-3, v);
    EXPECT_EQ(sim.state().dq.norm(), 0.0);
  }
  sim.Step(1e-3, v);
  EXPECT_EQ(sim.state().dq, v);
}

TEST(SimPanda, PacketLossIsDeterministic) {
  SimConfig config;
  config.packet_loss = 0.2;
  config.seed = 99;
  SimPanda a(config), b(config);
  const Vector7d v = Vector7d::Constant(1e-4);
  for (int k = 0; k < 1000; ++k) {
    a.Step(1e-3, v);
    b.Step(1e-3, v);
  }
  EXPECT_GT(a.lost_packets(), 150);
  EXPECT_LT(a.lost_packets(), 250);
  EXPECT_EQ(a.lost_packets(), b.lost_packets());
  EXPECT_EQ(a.state().q, b.state().q);
}

TEST(SimPanda, RejectsBadConfig) {
  SimConfig config;
  config.packet_loss = 1.5;
  EXPECT_THROW(SimPanda{config}, std::invalid_argument);
}

class CountingHandler : public CycleHandler {
 public:
  CycleCommand OnCycle(const JointMeasurement& measured, double period) override {
    ++cycles;
    if (cycles > 1) max_period = std::max(max_period, period);
    CycleCommand cmd;
    cmd.finished = cycles >= 50;
    return cmd;
  }
  int cycles = 0;
  double max_period = 0.0;
};

TEST(SimBackend, RunsAOneKilohertzLoop) {
  SimBackend backend{SimConfig{}};
  CountingHandler handler;
  EXPECT_TRUE(backend.Run(&handler));
  EXPECT_EQ(handler.cycles, 50);
  EXPECT_GT(handler.max_period, 0.0);
  EXPECT_EQ(backend.panda().cycles(), 50);
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
