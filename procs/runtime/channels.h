#pragma once
/// @file
/// The channels of femservo (docs/ARCHITECTURE.md) and the type each carries.

#include <string>
#include <vector>

namespace femservo::channels {

inline constexpr const char* kCameraRgbd = "CAMERA_RGBD";
inline constexpr const char* kObjectCloud = "OBJECT_CLOUD";
inline constexpr const char* kFeaturePoints = "FEATURE_POINTS";
inline constexpr const char* kTask = "TASK";
inline constexpr const char* kDeformationModel = "DEFORMATION_MODEL";
inline constexpr const char* kFemState = "FEM_STATE";
inline constexpr const char* kGripperCmd = "GRIPPER_CMD";
inline constexpr const char* kRobotState = "ROBOT_STATE";
inline constexpr const char* kControlStatus = "CONTROL_STATUS";
inline constexpr const char* kSimObjectTruth = "SIM_OBJECT_TRUTH";
inline constexpr const char* kHeartbeat = "HEARTBEAT";
inline constexpr const char* kSimClock = "SIM_CLOCK";
inline constexpr const char* kBridgeCmd = "BRIDGE_CMD";
inline constexpr const char* kSimPush = "SIM_PUSH";

/// The channels that can move the robot or the simulated object, as a regex
/// alternation: `femservo replay` leaves them out unless asked.
inline constexpr const char* kCommandChannels = "GRIPPER_CMD|BRIDGE_CMD|TASK|SIM_PUSH";

struct ChannelSpec {
  const char* name;
  const char* type;   ///< LCM type name in package femservo
  bool image;         ///< carried on the image URL (own port, 4 MB buffer)
};

/// Every channel of the architecture.
const std::vector<ChannelSpec>& AllChannels();
/// The spec of `name`, or nullptr.
const ChannelSpec* FindChannel(const std::string& name);

}  // namespace femservo::channels
