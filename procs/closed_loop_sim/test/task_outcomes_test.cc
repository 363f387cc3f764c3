// Tasks end well or say why (issue 25's six classes), on the closed-loop
// simulator through the full perception path unless said: each task
// converges, or ends with the right TaskFailure within a stated time, and
// no run leaves the workspace.
#include <cstdio>

#include <gtest/gtest.h>

#include "procs/closed_loop_sim/closed_loop.h"

namespace femservo {
namespace {

using control::TaskFailure;

Scenario Load(const std::string& name) {
  return LoadScenario(std::string(FEMSERVO_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
}

SimSummary RunQuiet(const Scenario& s) {
  ClosedLoop loop(s);
  loop.LogEvents(false);
  const SimSummary r = loop.Run(nullptr);
  std::printf("FIGURE %s (%d stop cycles)\n", r.Line().c_str(), r.stops);
  EXPECT_FALSE(r.left_workspace) << r.Line();
  return r;
}

Scenario Column(const Eigen::Vector3d& offset, double duration = 10.0) {
  Scenario s = Load("exp2_column");
  s.duration = duration;
  s.offsets = {offset};
  return s;
}

// 1. A marker lost near the target no longer stops the task for good.
TEST(TaskOutcomes, AMarkerLostOnTheWayIsStoodInForAndTheTaskConverges) {
  const SimSummary r = RunQuiet(Column({0.0, -0.032329, 0.09463}));  // 100 mm away from the camera
  EXPECT_TRUE(r.converged) << r.Line();
  // The same move with the marker hidden for 0.5 s in the middle of it.
  Scenario hidden = Column({0.15, 0.0, 0.0});
  hidden.dropout = {2.0, 0.5};
  const SimSummary h = RunQuiet(hidden);
  EXPECT_TRUE(h.converged) << h.Line();
  EXPECT_EQ(h.stops, 0) << "a stop while the model stood in for the marker";
}

// 2. A workspace wall: never pushed into, and unreachable within 2 s.
TEST(TaskOutcomes, ATargetBeyondTheWorkspaceIsUnreachableSoonAfterTheWall) {
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d(-0.15, 0, 0), Eigen::Vector3d(-0.12, 0, 0)}) {
    const SimSummary r = RunQuiet(Column(offset));
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.failure, TaskFailure::kUnreachableWorkspace) << r.Line();
    ASSERT_GE(r.first_held, 0.0) << r.Line();
    EXPECT_LT(r.ended - r.first_held, 2.0) << r.Line();
  }
  // Farther than the gripper may travel: refused before it moves.
  const SimSummary far = RunQuiet(Column({0, 0, -0.3}));
  EXPECT_EQ(far.failure, TaskFailure::kInfeasible) << far.Line();
}

// 3. A large stretch: converges or ends as degraded, not oscillating on.
TEST(TaskOutcomes, ALargeStretchConvergesOrEndsAsDegraded) {
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0, -0.15, 0), Eigen::Vector3d(0.28, 0, 0)}) {
    Scenario s = Column(offset);
    s.features_from = "ideal";
    const SimSummary r = RunQuiet(s);
    EXPECT_TRUE(r.converged || r.failure == TaskFailure::kTrackingDegraded || r.failure == TaskFailure::kInfeasible)
        << r.Line();
    EXPECT_TRUE(r.converged || r.ended >= 0.0) << "still running at the end: " << r.Line();
  }
}

// 4. A feature that is never seen refuses the task, naming it.
TEST(TaskOutcomes, AFeatureNeverSeenRefusesTheTask) {
  Scenario s = Load("exp1");
  s.duration = 3.0;
  s.feature_ids = {3};
  s.offsets = {Eigen::Vector3d(0, -0.02, 0)};
  const SimSummary r = RunQuiet(s);
  EXPECT_EQ(r.failure, TaskFailure::kNotSeen) << r.Line();
  EXPECT_NE(r.stop_reason.find("feature 3"), std::string::npos) << r.Line();
}

// 5. Alignment across the stiffness range: aligned and converged, or refused
// because the model is not aligned; never run on an invalid model.
TEST(TaskOutcomes, AcrossTheStiffnessRangeTheTaskConvergesOrIsRefused) {
  for (const char* name : {"exp2", "exp2_column"}) {
    for (double E : {25e3, 50e3, 75e3, 100e3}) {
      Scenario s = Load(name);
      s.model_young_modulus = s.world_young_modulus = E;
      const SimSummary r = RunQuiet(s);
      EXPECT_TRUE(r.converged || r.failure == TaskFailure::kModelNotReady)
          << name << " at " << E << " Pa: " << r.Line();
      EXPECT_TRUE(r.converged) << name << " at " << E << " Pa: " << r.Line();
    }
  }
}

// 6. A one-frame dropout mid-move: no stop; two features pulled apart on a
// free block: infeasible, not left 3 mm off forever.
TEST(TaskOutcomes, AOneFrameDropoutDoesNotStopAndAStretchOfAFreeBlockIsInfeasible) {
  Scenario s = Column({0.15, 0.0, 0.0}, 7.0);
  s.dropout = {2.0, 0.034};
  const SimSummary r = RunQuiet(s);
  EXPECT_TRUE(r.converged) << r.Line();
  EXPECT_EQ(r.stops, 0);
  Scenario apart = Load("exp3");
  apart.offsets = {(Eigen::VectorXd(6) << -0.01, 0, 0, 0.01, 0, 0).finished()};
  const SimSummary a = RunQuiet(apart);
  EXPECT_TRUE(a.converged || a.failure == TaskFailure::kInfeasible) << a.Line();
  EXPECT_TRUE(a.converged || a.ended >= 0.0) << a.Line();
}

}  // namespace
}  // namespace femservo
