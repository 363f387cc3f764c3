#pragma once
/// @file
/// What tests read from the shipped config/sim_world.yaml.

#include <algorithm>
#include <string>

#include "procs/runtime/config.h"

namespace femservo::testing {

/// sim_world's truth rate in simulated time, Hz: truth_rate of the shipped
/// config, at most one per physics step.
inline double ShippedTruthRate() {
  ConfigNode n = ConfigNode::LoadFile(std::string(FEMSERVO_SOURCE_DIR) + "/config/sim_world.yaml");
  double rate = 30.0, step = 1.0 / 250.0;
  n.Get("truth_rate", &rate);
  n.Get("physics_step", &step);
  return std::min(rate, 1.0 / step);
}

}  // namespace femservo::testing
