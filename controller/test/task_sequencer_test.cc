#include "controller/task_sequencer.h"

#include <gtest/gtest.h>

namespace femservo::control {
namespace {

TaskSpec TwoSteps() {
  TaskSpec s;
  s.feature_ids = {3};
  s.targets = {Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0.05, 0, 0.5)};
  s.tolerance = 0.002;
  s.hold = 0.5;
  return s;
}

TEST(TaskSequencer, StepIsReachedAfterHoldingInsideTheBand) {
  TaskSequencer t;
  t.Start(TwoSteps(), 10.0);
  EXPECT_EQ(t.Update(10.1, 0.010), TaskState::kRunning);
  EXPECT_EQ(t.Update(10.2, 0.001), TaskState::kRunning);
  EXPECT_EQ(t.Update(10.5, 0.003), TaskState::kRunning);  // left the band: the hold restarts
  EXPECT_EQ(t.Update(10.6, 0.001), TaskState::kRunning);
  EXPECT_EQ(t.Update(11.05, 0.001), TaskState::kRunning);
  EXPECT_EQ(t.Update(11.1, 0.0015), TaskState::kConverged);
  EXPECT_EQ(t.step(), 1);
  EXPECT_EQ(t.target()(0), 0.05);
  EXPECT_EQ(t.Update(11.2, 0.04), TaskState::kRunning);
  EXPECT_EQ(t.Update(12.0, 0.001), TaskState::kRunning);
  EXPECT_EQ(t.Update(12.5, 0.001), TaskState::kDone);
  EXPECT_TRUE(t.active());  // keeps holding the last target
}

TEST(TaskSequencer, TimeoutStopsWithAReason) {
  TaskSpec s = TwoSteps();
  s.timeout = 3.0;
  TaskSequencer t;
  t.Start(s, 0.0);
  EXPECT_EQ(t.Update(2.9, 0.1), TaskState::kRunning);
  EXPECT_EQ(t.Update(3.1, 0.1), TaskState::kStopped);
  EXPECT_FALSE(t.active());
  EXPECT_NE(t.reason().find("step 0 not reached"), std::string::npos);
}

TEST(TaskSequencer, InvalidSpecsAreRefused) {
  TaskSequencer t;
  TaskSpec s = TwoSteps();
  s.targets[1] = Eigen::VectorXd::Zero(6);
  EXPECT_THROW(t.Start(s, 0), std::invalid_argument);
  s = TwoSteps();
  s.tolerance = 0;
  EXPECT_THROW(t.Start(s, 0), std::invalid_argument);
  s = TwoSteps();
  s.targets[0](2) = std::nan("");
  EXPECT_THROW(t.Start(s, 0), std::invalid_argument);
  EXPECT_EQ(t.state(), TaskState::kIdle);
}

}  // namespace
}  // namespace femservo::control
