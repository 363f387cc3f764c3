#pragma once
/// @file
/// robot_bridge.yaml: backend, frames, limits margins, watchdog, publishing.

#include <string>

#include "procs/runtime/config.h"
#include "robot_bridge/bridge_core.h"
#include "robot_bridge/franka_backend.h"
#include "robot_bridge/sim_backend.h"

namespace femservo {

struct BridgeProcessConfig {
  std::string backend = "sim";      ///< sim | franka (only when built with libfranka)
  std::string controller = "controller";  ///< HEARTBEAT name watched until an ARM names another
  double state_rate = 1000.0;       ///< Hz, ROBOT_STATE publication (from its own thread)
  bool auto_arm = false;            ///< arm at start (simulation and demos only)
  bool realtime = true;             ///< SCHED_FIFO + mlockall when permitted
  double shutdown_timeout = 3.0;    ///< s allowed to reach rest on SIGTERM
  /// Command key (command_authority.h): GRIPPER_CMDs and ARMs without a valid
  /// mac are rejected. "" = --key-file, $FEMSERVO_KEY_FILE or the host key;
  /// never unauthenticated unless the process is run with --unauthenticated.
  std::string key_file;
  double arm_max_age = 5.0;         ///< s an ARM's stamp may differ from this host's clock
  bridge::BridgeConfig core;        ///< X_BC, X_EG, margins, workspace, DIK, watchdog
  bridge::SimConfig sim;
  bridge::FrankaConfig franka;

  void Read(ConfigNode& n);
  void Validate() const;
  /// Throws ConfigError when `unauthenticated` (--unauthenticated) is asked
  /// of a real backend: a real robot takes only authenticated commands.
  void CheckCommandAuthority(bool unauthenticated) const;
};

}  // namespace femservo
