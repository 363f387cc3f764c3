#pragma once
/// @file
/// `femservo replay LOG --rerun fem_server,controller`: fresh processes on a
/// private LCM URL, fed by lcm-logplayer with the session's recorded inputs
/// (their own recorded outputs and every HEARTBEAT left out), their outputs
/// captured and compared with the recorded ones (replay_compare.h).

#include <string>
#include <vector>

#include "procs/femservo_tool/replay_compare.h"

namespace femservo::tool {

struct RerunOptions {
  std::string log;
  std::vector<std::string> processes;  ///< names in the deployment: fem_server and/or controller
  std::string deployment;              ///< where their binaries, configs and args come from
  std::string url;                     ///< "" = a private ttl=0 URL of this run
  double speed = 1.0;                  ///< lcm-logplayer speed
  std::string fresh_log;               ///< "" or where to write the fresh outputs
  ReplayTolerance tolerance;
};

/// Runs the re-run and prints the comparison. 0: reproduced, 1: not, 2: could not run.
int RunRerun(const RerunOptions& options);

}  // namespace femservo::tool
