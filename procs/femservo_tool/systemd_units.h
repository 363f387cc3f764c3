#pragma once
/// @file
/// systemd units for a deployment: one service per process, one target per host.

#include <string>

#include "procs/femservo_tool/deployment.h"

namespace femservo::tool {

/// Writes DIR/<host>/femservo-<process>.service and DIR/<host>/femservo-<deployment>.target
/// for every host. `bin_dir` is where the binaries are installed on the hosts.
/// Returns the number of files written; throws std::runtime_error when a file cannot be written.
int WriteSystemdUnits(const Deployment& d, const std::string& dir, const std::string& bin_dir);

}  // namespace femservo::tool
