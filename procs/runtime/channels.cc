#include "procs/runtime/channels.h"

namespace femservo::channels {

const std::vector<ChannelSpec>& AllChannels() {
  static const std::vector<ChannelSpec> kAll = {
      {kCameraRgbd, "rgbd_frame_t", true},
      {kObjectCloud, "point_cloud_t", false},
      {kFeaturePoints, "feature_points_t", false},
      {kTask, "task_t", false},
      {kDeformationModel, "deformation_model_t", false},
      {kFemState, "fem_state_t", false},
      {kGripperCmd, "gripper_cmd_t", false},
      {kRobotState, "robot_state_t", false},
      {kControlStatus, "control_status_t", false},
      {kSimObjectTruth, "sim_object_truth_t", false},
      {kHeartbeat, "heartbeat_t", false},
      {kSimClock, "sim_clock_t", false},
      {kBridgeCmd, "bridge_cmd_t", false},
      {kSimPush, "sim_push_t", false},
  };
  return kAll;
}

const ChannelSpec* FindChannel(const std::string& name) {
  for (const ChannelSpec& c : AllChannels()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

}  // namespace femservo::channels
