#pragma once
/// @file
/// systemd units for a deployment: one service per process, one target per
/// host. Each service is Type=notify (ready at the process's first RUNNING
/// heartbeat, watched with each heartbeat), runs as `user`, starts after the
/// process before it in the deployment, and robot_bridge and the controller
/// get the real-time limits they need.

#include <string>

#include "procs/femservo_tool/deployment.h"

namespace femservo::tool {

struct UnitOptions {
  /// Where the binaries are on the hosts; "" = where this femservo finds them
  /// (beside itself after `cmake --install`, or in the build tree).
  std::string bin_dir;
  /// The account the processes run as ("" = no User=, i.e. root).
  std::string user;
};

/// Writes DIR/<host>/femservo-<process>.service and DIR/<host>/femservo-<deployment>.target
/// for every host. Returns the number of files written; throws
/// std::runtime_error when a file cannot be written or a binary is not found.
int WriteSystemdUnits(const Deployment& d, const std::string& dir, const UnitOptions& options);

}  // namespace femservo::tool
