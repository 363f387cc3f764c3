#include "robot_bridge/mode_machine.h"

#include <string>

#include <gtest/gtest.h>

namespace femservo {
namespace bridge {
namespace {

TEST(ModeMachine, NominalCycle) {
  ModeMachine m;
  EXPECT_EQ(m.mode(), Mode::kIdle);
  EXPECT_FALSE(m.StartRunning());
  EXPECT_FALSE(m.Arm(0));
  ASSERT_TRUE(m.Arm(5));
  EXPECT_EQ(m.mode(), Mode::kArmed);
  EXPECT_EQ(m.session(), 5);
  ASSERT_TRUE(m.StartRunning());
  EXPECT_FALSE(m.Arm(6));  // not while running
  m.Stop(StopReason::kStopCommand);
  EXPECT_EQ(m.mode(), Mode::kStopping);
  m.Update(false);
  EXPECT_EQ(m.mode(), Mode::kStopping);
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kArmed);
  EXPECT_EQ(m.reason(), StopReason::kStopCommand);
  m.Disarm();
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kIdle);
  EXPECT_EQ(m.session(), 0);
}

TEST(ModeMachine, FaultLatchesUntilRearm) {
  ModeMachine m;
  m.Arm(1);
  m.StartRunning();
  m.Fault(StopReason::kHeartbeatLost);
  m.Fault(StopReason::kWorkspace);  // the first reason is kept
  EXPECT_EQ(m.mode(), Mode::kStopping);
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kFault);
  EXPECT_EQ(m.reason(), StopReason::kHeartbeatLost);
  EXPECT_EQ(std::string(StopReasonText(m.reason())), "controller heartbeat lost");
  EXPECT_FALSE(m.StartRunning());
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kFault);
  ASSERT_TRUE(m.Arm(2));
  EXPECT_EQ(m.mode(), Mode::kArmed);
  EXPECT_EQ(m.reason(), StopReason::kNone);
}

TEST(ModeMachine, DisarmWhileFaultStoppingKeepsTheReason) {
  ModeMachine m;
  m.Arm(1);
  m.StartRunning();
  m.Fault(StopReason::kHeartbeatLost);
  m.Disarm();
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kIdle);
  EXPECT_EQ(m.reason(), StopReason::kHeartbeatLost);
}

TEST(ModeMachine, NonFaultReasonsDoNotFault) {
  ModeMachine m;
  m.Fault(StopReason::kStopCommand);
  EXPECT_EQ(m.mode(), Mode::kIdle);
  EXPECT_FALSE(IsFault(StopReason::kDisarm));
  EXPECT_TRUE(IsFault(StopReason::kBackendError));
}

TEST(ModeMachine, AnExpiredCommandHoldsArmedAndAMotionCommandResumes) {
  ModeMachine m;
  m.Arm(7);
  m.StartRunning();
  m.Stop(StopReason::kCommandExpired);
  EXPECT_FALSE(IsFault(m.reason()));
  EXPECT_TRUE(m.holding());
  EXPECT_EQ(m.mode(), Mode::kStopping);
  // Resumed while still braking: the limiter takes it on from its state.
  ASSERT_TRUE(m.StartRunning());
  EXPECT_EQ(m.mode(), Mode::kRunning);
  EXPECT_EQ(m.reason(), StopReason::kNone);
  EXPECT_FALSE(m.holding());
  // Or at rest, armed, with the same session.
  m.Stop(StopReason::kCommandExpired);
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kArmed);
  EXPECT_TRUE(m.holding());
  EXPECT_EQ(m.session(), 7);
  ASSERT_TRUE(m.StartRunning());
  EXPECT_FALSE(m.holding());
}

TEST(ModeMachine, AStopDuringAHoldIsKeptUntilRest) {
  ModeMachine m;
  m.Arm(3);
  m.StartRunning();
  m.Stop(StopReason::kCommandExpired);
  m.Stop(StopReason::kOperatorStop);  // the operator, while the robot brakes
  EXPECT_FALSE(m.holding());
  EXPECT_EQ(m.reason(), StopReason::kOperatorStop);
  EXPECT_FALSE(m.StartRunning()) << "a command must not resume it while braking";
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kArmed);
  EXPECT_EQ(m.reason(), StopReason::kOperatorStop);
}

TEST(ModeMachine, OnlyAHoldResumesWhileStopping) {
  ModeMachine m;
  m.Arm(1);
  m.StartRunning();
  m.Stop(StopReason::kOperatorStop);
  EXPECT_FALSE(m.StartRunning()) << "an operator's stop must reach rest first";
  m.Update(true);
  m.StartRunning();
  m.Fault(StopReason::kControllerRestarted);
  EXPECT_FALSE(m.StartRunning());
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kFault);
}

TEST(ModeMachine, FaultInIdleLatches) {
  ModeMachine m;
  m.Fault(StopReason::kMeasurementInvalid);
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kFault);
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
