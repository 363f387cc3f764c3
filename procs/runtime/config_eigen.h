#pragma once
/// @file
/// Reading vectors and poses from YAML configs.

#include <Eigen/Geometry>

#include "procs/runtime/config.h"

namespace femservo {

/// Reads `key: [x, y, z]` into *v when present; a list of another length is a ConfigError.
void ReadVector3(ConfigNode& n, const std::string& key, Eigen::Vector3d* v);

/// Reads {translation: [x, y, z], rpy: [roll, pitch, yaw]} (m, rad;
/// R = Rz(yaw) Ry(pitch) Rx(roll)) into *pose; absent keys keep their value.
void ReadPose(ConfigNode& n, Eigen::Isometry3d* pose);

/// A 4x4 row-major homogeneous matrix (as on the wire) to a pose, and back.
Eigen::Isometry3d PoseFromRowMajor(const double m[16]);
void PoseToRowMajor(const Eigen::Isometry3d& X, double m[16]);

}  // namespace femservo
