#pragma once
/// @file
/// What the servo controller receives, as plain structs (the LCM edge in
/// procs/controller translates messages into these). Times are seconds on the
/// controller's clock at receipt; positions in the camera frame C, m.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace femservo::control {

/// Feature points measured in one camera frame (FEATURE_POINTS).
struct FeatureMeasurement {
  double received = -1.0;       ///< s, receipt time (< 0: nothing received yet)
  int64_t seq = -1;
  int64_t utime = 0;            ///< us, exposure time of the source frame
  std::vector<int> ids;
  Eigen::VectorXd p_C;          ///< 3n
  std::vector<char> valid;      ///< n
};

/// One FEM step's model (DEFORMATION_MODEL).
struct ModelSnapshot {
  double received = -1.0;       ///< s, receipt time (< 0: nothing received yet)
  int64_t seq = -1;
  int64_t utime = 0;            ///< us, the time of the state the model describes (0: unknown)
  bool valid = false;           ///< the server's own verdict
  bool tracked = false;         ///< fitted to a recent cloud
  std::vector<int> ids;         ///< feature ids of the rows
  Eigen::MatrixXd J_D;          ///< 3F x 6
  Eigen::MatrixXd J_S;          ///< 3F x 6
  bool has_J_S = false;         ///< J_S computed (fem_server compute_J_S); else J_S is not to be used
  Eigen::VectorXd gamma;        ///< 3F, m/s
  Eigen::VectorXd x_f;          ///< 3F, m
  double tracking_residual = 0.0;  ///< m, RMS cloud <-> visible model surface after the step
};

/// Where the gripper is (ROBOT_STATE).
struct RobotPose {
  double received = -1.0;                              ///< s, receipt time (< 0: nothing received yet)
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();      ///< m, gripper in the robot's base frame B
  Eigen::Matrix3d R_BC = Eigen::Matrix3d::Identity();  ///< the camera frame's axes in B
};

}  // namespace femservo::control
