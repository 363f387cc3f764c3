#include "controller/servo_controller.h"

#include <atomic>
#include <cstdlib>
#include <new>
#include <string_view>

#include <gtest/gtest.h>

// Counts heap allocations to show that a steady-state cycle allocates nothing.
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace femservo::control {
namespace {

FeatureMeasurement Features(double t, const Eigen::Vector3d& p, int64_t seq = 0) {
  FeatureMeasurement f;
  f.received = t;
  f.seq = seq;
  f.ids = {7, 9};
  f.p_C.resize(6);
  f.p_C << 1.0, 1.0, 1.0, p;  // id 7 elsewhere, id 9 at p
  f.valid = {1, 1};
  return f;
}

ModelSnapshot Model(double t) {
  ModelSnapshot m;
  m.received = t;
  m.valid = true;
  m.tracked = true;
  m.ids = {9};
  m.J_D = Eigen::MatrixXd::Zero(3, 6);
  m.J_D.leftCols(3).setIdentity();
  m.J_S = 2.0 * m.J_D;
  m.has_J_S = true;
  m.gamma = Eigen::Vector3d(0.0, 0.01, 0.0);
  m.x_f = Eigen::Vector3d::Zero();
  return m;
}

TaskSpec Task() {
  TaskSpec s;
  s.feature_ids = {9};
  s.targets = {Eigen::Vector3d(0.0, 0.0, 0.5)};
  return s;
}

TEST(ServoController, MovesTowardTheTargetWithTheFeedForward) {
  ServoController c(ServoParams{});
  const FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.02, 0.0, 0.5));
  const ModelSnapshot m = Model(0.0);
  EXPECT_TRUE(c.StartTask(Task(), f, m, 0.0).feasible);
  const ServoCommand& cmd = c.Cycle(0.01, 1.0 / 60, f, m);
  ASSERT_TRUE(cmd.motion) << cmd.reason;
  EXPECT_NEAR(cmd.V_G_C(0), -1.5 * 0.02, 1e-9);  // -lambda e
  EXPECT_NEAR(cmd.V_G_C(1), -0.01, 1e-9);        // -gamma
}

TEST(ServoController, QuasiStaticUsesJSAndNoGamma) {
  ServoParams p;
  p.law.law = Law::kQuasiStatic;
  ServoController c(p);
  const FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.02, 0.0, 0.5));
  const ModelSnapshot m = Model(0.0);
  c.StartTask(Task(), f, m, 0.0);
  const ServoCommand& cmd = c.Cycle(0.01, 1.0 / 60, f, m);
  ASSERT_TRUE(cmd.motion);
  EXPECT_NEAR(cmd.V_G_C(0), -1.5 * 0.02 / 2.0, 1e-9);
  EXPECT_NEAR(cmd.V_G_C(1), 0.0, 1e-12);
}

TEST(ServoController, StaleOrInvalidInputsGiveAnExplicitStop) {
  ServoController c(ServoParams{});
  const FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.02, 0.0, 0.5));
  ModelSnapshot m = Model(0.0);
  EXPECT_STREQ(c.Cycle(0.0, 0.016, f, m).reason, "no active task");
  c.StartTask(Task(), f, m, 0.0);
  EXPECT_TRUE(c.Cycle(0.1, 0.016, f, m).motion);
  EXPECT_STREQ(c.Cycle(0.2, 0.016, f, m).reason, "feature points stale");
  FeatureMeasurement fresh = Features(0.2, Eigen::Vector3d(0.02, 0.0, 0.5));
  EXPECT_STREQ(c.Cycle(0.2, 0.016, fresh, m).reason, "deformation model stale");
  m.received = 0.2;
  m.valid = false;
  EXPECT_STREQ(c.Cycle(0.2, 0.016, fresh, m).reason, "deformation model invalid");
  m.valid = true;
  FeatureMeasurement other = fresh;  // the task's feature missing from the message
  other.ids[1] = 77;
  const ServoCommand& lost = c.Cycle(0.2, 0.016, other, m);
  EXPECT_TRUE(lost.motion) << "seen before: the model stands in for it";
  EXPECT_NE(std::string(lost.reason).find("predicted by the model: feature 9"), std::string::npos) << lost.reason;
  FeatureMeasurement none;
  EXPECT_STREQ(c.Cycle(0.2, 0.016, none, m).reason, "no feature points received");
}

TEST(ServoController, RefusesAnInfeasibleTask) {
  ServoController c(ServoParams{});
  const FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.9, 0.0, 0.5));  // 90 cm away: 45 cm of gripper travel (J_S = 2 I)
  const Feasibility fe = c.StartTask(Task(), f, Model(0.0), 0.0);
  EXPECT_FALSE(fe.feasible);
  EXPECT_EQ(c.task().state(), TaskState::kStopped);
  EXPECT_EQ(c.task().failure(), TaskFailure::kInfeasible);
  EXPECT_EQ(c.task().reason().rfind("infeasible: ", 0), 0u) << c.task().reason();
}

TEST(ServoController, AModelWithoutJSIsNotCalledInfeasibleAndStopsTheQuasiStaticLaw) {
  // fem_server with compute_J_S: false. The task's 90 cm would be refused
  // with J_S; without it feasibility is not checked (a zero J_S used to
  // refuse every task as unreachable), and the dynamic law runs.
  ModelSnapshot m = Model(0.0);
  m.J_S.setZero();
  m.has_J_S = false;
  const FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.9, 0.0, 0.5));
  ServoController dynamic(ServoParams{});
  const Feasibility fe = dynamic.StartTask(Task(), f, m, 0.0);
  EXPECT_TRUE(fe.feasible);
  EXPECT_NE(fe.message.find("no J_S"), std::string::npos) << fe.message;
  EXPECT_TRUE(dynamic.Cycle(0.01, 1.0 / 60, f, m).motion);
  ServoParams p;
  p.law.law = Law::kQuasiStatic;
  ServoController quasi_static(p);
  quasi_static.StartTask(Task(), f, m, 0.0);
  const ServoCommand& cmd = quasi_static.Cycle(0.01, 1.0 / 60, f, m);
  EXPECT_FALSE(cmd.motion);
  EXPECT_EQ(cmd.V_G_C.norm(), 0.0);
  EXPECT_NE(std::string(cmd.reason).find("needs J_S"), std::string::npos) << cmd.reason;
}

TEST(ServoController, SteadyStateCycleDoesNotAllocate) {
  ServoController c(ServoParams{});
  FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.02, 0.0, 0.5));
  ModelSnapshot m = Model(0.0);
  c.StartTask(Task(), f, m, 0.0);
  c.Cycle(0.0, 0.016, f, m);  // warm-up sizes the workspace
  const long before = g_allocations.load();
  for (int k = 1; k <= 100; ++k) {
    f.received = m.received = 0.01 * k;
    c.Cycle(0.01 * k, 0.016, f, m);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(ServoController, ACycleThatStandsInForALostFeatureDoesNotAllocate) {
  ServoController c(ServoParams{});
  FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.02, 0.0, 0.5));
  ModelSnapshot m = Model(0.0);
  m.x_f = Eigen::Vector3d(0.02, 0.0, 0.5);
  c.StartTask(Task(), f, m, 0.0);
  f.valid[1] = 0;                                 // feature 9 lost: the model stands in for it
  ASSERT_TRUE(c.Cycle(0.0, 0.016, f, m).motion);  // warm-up sizes the note
  const long before = g_allocations.load();
  for (int k = 1; k <= 50; ++k) {
    f.received = m.received = 0.01 * k;
    const ServoCommand& cmd = c.Cycle(0.01 * k, 0.016, f, m);
    ASSERT_TRUE(cmd.motion);
    ASSERT_NE(std::string_view(cmd.reason).find("predicted by the model"), std::string_view::npos);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(ServoController, BroydenLawLearnsFromMotion) {
  ServoParams p;
  p.law.law = Law::kBroyden;
  p.max_feature_drift = 1.0;  // this model's features do not follow the plant
  ServoController c(p);
  FeatureMeasurement f = Features(0.0, Eigen::Vector3d(0.02, 0.0, 0.5));
  ModelSnapshot m = Model(0.0);
  m.J_D *= 0.5;  // the model is wrong by a factor 2; the plant is the identity
  c.StartTask(Task(), f, m, 0.0);
  Eigen::Vector3d x(0.02, 0.0, 0.5);
  const double dt = 1.0 / 60;
  for (int k = 0; k < 600; ++k) {
    f = Features(k * dt, x, k);
    m.received = k * dt;
    const ServoCommand& cmd = c.Cycle(k * dt, dt, f, m);
    ASSERT_TRUE(cmd.motion) << cmd.reason;
    x += dt * cmd.V_G_C.head<3>();
  }
  EXPECT_LT((x - Eigen::Vector3d(0.0, 0.0, 0.5)).norm(), 1e-4);
}

}  // namespace
}  // namespace femservo::control
