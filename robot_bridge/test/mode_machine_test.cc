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
  m.Fault(StopReason::kCommandTimeout);
  m.Fault(StopReason::kWorkspace);  // the first reason is kept
  EXPECT_EQ(m.mode(), Mode::kStopping);
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kFault);
  EXPECT_EQ(m.reason(), StopReason::kCommandTimeout);
  EXPECT_EQ(std::string(StopReasonText(m.reason())), "command timeout");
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

TEST(ModeMachine, FaultInIdleLatches) {
  ModeMachine m;
  m.Fault(StopReason::kMeasurementInvalid);
  m.Update(true);
  EXPECT_EQ(m.mode(), Mode::kFault);
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
