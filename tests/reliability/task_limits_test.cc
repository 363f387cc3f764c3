// The whole simulated system under `femservo launch`: a target beyond the
// robot's workspace, sent with `femservo task` as a lab would, ends the task
// as unreachable soon after the gripper reaches the wall; it never pushes
// through it.
#include <cmath>
#include <mutex>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "femservo/robot_state_t.hpp"
#include "procs/runtime/clock.h"
#include "procs/translators/controller_translators.h"
#include "tests/reliability/system_rig.h"

namespace femservo::testing {
namespace {

struct Gripper {
  double recv = 0.0;  // monotonic s
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_BC = Eigen::Matrix3d::Identity();
};

TEST(TaskLimits, ATargetBeyondTheWorkspaceEndsAsUnreachableWithin2sOfTheWall) {
  SystemRig rig;
  std::mutex mutex;
  std::vector<Gripper> track;
  rig.test.node.Subscribe<robot_state_t>("ROBOT_STATE", [&](const robot_state_t& m, const RxInfo&) {
    const control::RobotPose pose = RobotPoseFromMessage(m, MonotonicSeconds());
    std::lock_guard<std::mutex> lock(mutex);
    track.push_back({pose.received, pose.p_BG, pose.R_BC});
  });
  ASSERT_EQ(rig.Launch(), "") << rig.launcher_output();

  // The face of the bridge's box nearest the gripper, and a target 6 cm
  // beyond it (within the feasibility check's 30 cm of travel).
  Gripper start;
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_FALSE(track.empty());
    start = track.back();
  }
  const Eigen::Vector3d lo = rig.bridge_config.core.workspace.min, hi = rig.bridge_config.core.workspace.max;
  int axis = 0;
  double sign = -1.0, distance = 1e9;
  for (int a = 0; a < 3; ++a) {
    for (const double s : {-1.0, 1.0}) {
      const double d = s < 0 ? start.p_BG[a] - lo[a] : hi[a] - start.p_BG[a];
      if (d < distance) distance = d, axis = a, sign = s;
    }
  }
  ASSERT_LT(distance, 0.22) << "no face within reach of a 30 cm task";
  const Eigen::Vector3d move_C = start.R_BC.transpose() * (sign * (distance + 0.06) * Eigen::Vector3d::Unit(axis));
  char target[96];
  std::snprintf(target, sizeof target, "%.4f,%.4f,%.4f", move_C.x(), move_C.y(), move_C.z());
  TestProcess task({BinaryPath("femservo"), "task", "--lcm-url", rig.url(), "--features", "1", "--target", target,
                    "--relative", "--hold", "0.3", "--wait", "40"});
  const int code = task.Wait(60.0);
  const double exited = MonotonicSeconds();
  EXPECT_NE(code, 0) << task.output();
  EXPECT_NE(task.output().find("unreachable: workspace"), std::string::npos) << task.output();

  const double face = sign < 0 ? lo[axis] : hi[axis];
  double reached = -1.0, beyond = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const Gripper& g : track) {
      const double gap = sign * (face - g.p_BG[axis]);  // > 0 inside
      if (reached < 0.0 && gap < 0.005) reached = g.recv;
      beyond = std::max(beyond, -gap);
    }
  }
  std::printf("FIGURE gripper within 5 mm of the %s face of axis %d: femservo task exited %.2f s later\n",
              sign < 0 ? "min" : "max", axis, exited - reached);
  ASSERT_GE(reached, 0.0) << "the gripper never reached the face\n" << task.output();
  EXPECT_LT(exited - reached, 2.0) << task.output();
  EXPECT_LT(beyond, rig.bridge_config.core.workspace.tolerance) << "through the face by " << beyond << " m";
}

}  // namespace
}  // namespace femservo::testing
