#include "robot_bridge/jerk_limiter.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace femservo {
namespace bridge {
namespace {

constexpr double kTol = 1e-7;

Vector7d Ready() {
  return (Vector7d() << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4).finished();
}

// Checks the commanded state against the limits, and the change since the
// previous sample against what acceleration and jerk limits allow.
struct EnvelopeChecker {
  explicit EnvelopeChecker(const JointLimits& l) : limits(l) {}
  void Check(const JerkLimiter& lim, double dt) {
    for (int i = 0; i < 7; ++i) {
      ASSERT_GE(lim.q()(i), limits.q_lo(i) - kTol) << "joint " << i;
      ASSERT_LE(lim.q()(i), limits.q_hi(i) + kTol) << "joint " << i;
      ASSERT_LE(std::abs(lim.v()(i)), limits.dq_max(i) + kTol) << "joint " << i;
      ASSERT_LE(std::abs(lim.a()(i)), limits.ddq_max(i) + kTol) << "joint " << i;
      if (have_previous && dt > 0) {
        ASSERT_LE(std::abs(lim.v()(i) - v(i)), limits.ddq_max(i) * dt + kTol) << "joint " << i;
        ASSERT_LE(std::abs(lim.a()(i) - a(i)), limits.dddq_max(i) * dt + kTol) << "joint " << i;
      }
    }
    v = lim.v();
    a = lim.a();
    have_previous = true;
  }
  JointLimits limits;
  Vector7d v, a;
  bool have_previous = false;
};

TEST(StopPlan, EndsAtRestWithinLimits) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const double A = 4.5, J = 750;
  for (int trial = 0; trial < 2000; ++trial) {
    const double v0 = 1.5 * u(rng), a0 = A * u(rng);
    AxisState s{0.0, v0, a0};
    const StopPlan plan = PlanStop(s, A, J);
    AxisExtremes ex{s.q, s.q, s.v, s.v};
    FollowStop(plan, plan.total_duration() + 1e-3, &s, &ex);
    EXPECT_EQ(s.v, 0.0);
    EXPECT_EQ(s.a, 0.0);
    EXPECT_LE(std::abs(plan.peak_a), A + 1e-12);
    // Along the stop the velocity never goes past the zero-acceleration
    // velocity f = v + a|a| / 2J of the start, nor past zero.
    const double f = v0 + a0 * std::abs(a0) / (2 * J);
    EXPECT_LE(ex.v_hi, std::max({f, v0, 0.0}) + 1e-12);
    EXPECT_GE(ex.v_lo, std::min({f, v0, 0.0}) - 1e-12);
  }
}

TEST(StopPlan, DistanceMatchesFineIntegration) {
  const double A = 3.0, J = 500;
  AxisState s{0.0, 1.2, 1.0};
  const StopPlan plan = PlanStop(s, A, J);
  AxisState coarse = s;
  AxisExtremes ex{0, 0, 0, 0};
  FollowStop(plan, 10.0, &coarse, &ex);
  // Euler integration of the same jerk profile with 1 us steps.
  double q = 0, v = 1.2, a = 1.0, t = 0;
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const double end = t + plan.duration[k];
    for (; t < end; t += h) {
      q += v * h;
      v += a * h;
      a += plan.jerk[k] * h;
    }
  }
  EXPECT_NEAR(coarse.q, q, 1e-4);
  EXPECT_NEAR(v, 0.0, 1e-3);
}

TEST(JerkLimiter, ReachesTargetWithoutBreakingLimits) {
  const JointLimits limits = JointLimits::FromMargins(LimitMargins{});
  JerkLimiter lim(limits);
  ASSERT_TRUE(lim.Reset(Ready()));
  EnvelopeChecker check(limits);
  Vector7d target;
  target << 0.3, -0.2, 0.1, 0.25, -0.4, 0.5, -0.6;
  for (int k = 0; k < 1000; ++k) {
    lim.Step(target, 1e-3);
    check.Check(lim, 1e-3);
  }
  EXPECT_LT((lim.v() - target).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(lim.a().cwiseAbs().maxCoeff(), 1e-4);
}

TEST(JerkLimiter, SynchronisedChangeKeepsDirection) {
  const JointLimits limits = JointLimits::FromMargins(LimitMargins{});
  JerkLimiter lim(limits, 1e-3, true);
  ASSERT_TRUE(lim.Reset(Ready()));
  Vector7d target;
  target << 0.4, -0.2, 0.1, 0.3, -0.4, 0.5, -0.6;
  double worst = 1.0;
  for (int k = 0; k < 300; ++k) {
    lim.Step(target, 1e-3);
    if (lim.v().norm() > 1e-3) {
      // Parallel to the target while it ramps (to the rounding of f).
      worst = std::min(worst, lim.v().dot(target) / (lim.v().norm() * target.norm()));
    }
  }
  EXPECT_GT(worst, 1.0 - 1e-5);
  // Unsynchronised, the fast joints arrive first: the direction changes.
  JerkLimiter free(limits, 1e-3, false);
  free.Reset(Ready());
  double worst_free = 1.0;
  for (int k = 0; k < 300; ++k) {
    free.Step(target, 1e-3);
    if (free.v().norm() > 1e-3) {
      worst_free = std::min(worst_free, free.v().dot(target) / (free.v().norm() * target.norm()));
    }
  }
  EXPECT_LT(worst_free, 0.999);
}

TEST(JerkLimiter, LateTickIntegratesLikeTheTicksItReplaces) {
  const JointLimits limits = JointLimits::FromMargins(LimitMargins{});
  JerkLimiter fine(limits), late(limits);
  fine.Reset(Ready());
  late.Reset(Ready());
  Vector7d target = Vector7d::Constant(0.5);
  for (int k = 0; k < 40; ++k) fine.Step(target, 1e-3);
  late.Step(target, 0.040);
  EXPECT_LT((fine.q() - late.q()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((fine.v() - late.v()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((fine.a() - late.a()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(JerkLimiter, BrakesBeforeThePositionLimit) {
  const JointLimits limits = JointLimits::FromMargins(LimitMargins{});
  JerkLimiter lim(limits);
  Vector7d q = Ready();
  q(3) = limits.q_hi(3) - 0.6;  // joint 4, 0.6 rad below its upper limit
  ASSERT_TRUE(lim.Reset(q));
  Vector7d target = Vector7d::Zero();
  target(3) = 10.0;  // far beyond the velocity limit, towards the position limit
  EnvelopeChecker check(limits);
  for (int k = 0; k < 4000; ++k) {
    lim.Step(target, 1e-3);
    check.Check(lim, 1e-3);
  }
  EXPECT_NEAR(lim.q()(3), limits.q_hi(3), 1e-3);
  EXPECT_LT(std::abs(lim.v()(3)), 1e-3);  // creeping to the limit at most
  EXPECT_GT(lim.interventions(), 0);
}

TEST(JerkLimiter, StopRampsToRestWithinLimits) {
  const JointLimits limits = JointLimits::FromMargins(LimitMargins{});
  JerkLimiter lim(limits);
  lim.Reset(Ready());
  Vector7d target;
  target << 1.0, -1.0, 1.0, -1.0, 1.2, -1.2, 1.2;
  for (int k = 0; k < 300; ++k) lim.Step(target, 1e-3);
  const double t_rest = lim.TimeToRest();
  EXPECT_GT(t_rest, 0.0);
  EnvelopeChecker check(limits);
  check.Check(lim, 0);
  double t = 0;
  while (!lim.at_rest() && t < 5.0) {
    lim.StepStop(1e-3);
    check.Check(lim, 1e-3);
    t += 1e-3;
  }
  EXPECT_TRUE(lim.at_rest());
  EXPECT_LE(t, t_rest + 1.5e-3);
}

TEST(JerkLimiter, NonFiniteTargetReadAsZero) {
  const JointLimits limits = JointLimits::FromMargins(LimitMargins{});
  JerkLimiter lim(limits);
  lim.Reset(Ready());
  Vector7d target = Vector7d::Constant(std::nan(""));
  lim.Step(target, 1e-3);
  EXPECT_TRUE(lim.at_rest());
  EXPECT_EQ(lim.q(), Ready());
  lim.Step(Vector7d::Constant(0.1), std::nan(""));
  lim.Step(Vector7d::Constant(0.1), -1.0);
  EXPECT_EQ(lim.q(), Ready());
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
