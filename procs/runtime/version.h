#pragma once
/// @file
/// What build a binary is: every femservo binary prints it for --version.

#include <string>

namespace femservo {

/// "femservo 0.1.0 (git 3c670a7; libfranka not found, librealsense2 not
/// found)": the project version, the commit it was configured from and the
/// hardware libraries found at configure time (without them the franka and
/// realsense backends refuse to start).
std::string VersionString();

}  // namespace femservo
