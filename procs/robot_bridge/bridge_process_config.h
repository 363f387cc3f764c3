#pragma once
/// @file
/// robot_bridge.yaml: backend, frames, limits margins, watchdog, publishing.
/// Every key is optional; `femservo_robot_bridge --print-config` prints them
/// all with their defaults, docs and bounds. The core's keys (X_BC, margins,
/// workspace, commands, ...) are bridge::BridgeConfig's fields, at the top.

#include <string>

#include "common/name_value.h"
#include "procs/runtime/config_archive.h"
#include "robot_bridge/bridge_core.h"
#include "robot_bridge/franka_backend.h"
#include "robot_bridge/sim_backend.h"

namespace femservo {

struct BridgeProcessConfig {
  std::string backend = "sim";
  std::string controller = "controller";
  double state_rate = 1000.0;
  bool auto_arm = false;
  bool realtime = true;
  double shutdown_timeout = 3.0;
  /// Command key (command_authority.h): GRIPPER_CMDs and ARMs without a valid
  /// mac are rejected; never unauthenticated unless run with --unauthenticated.
  std::string key_file;
  double arm_max_age = 5.0;
  bridge::BridgeConfig core;
  bridge::SimConfig sim;
  bridge::FrankaConfig franka;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(backend)
                 .Doc("the simulated Panda, or the real one through libfranka 0.9")
                 .OneOf({"sim", "franka"}));
    a->Visit(FEMSERVO_NVP(controller).Doc("HEARTBEAT name watched until an ARM names another").NonEmpty());
    a->Visit(FEMSERVO_NVP(state_rate).Doc("Hz, ROBOT_STATE (from its own thread)").Range(1.0, 1000.0));
    a->Visit(FEMSERVO_NVP(auto_arm).Doc("arm at start (simulation and demos only)"));
    a->Check(
        !auto_arm || backend == "sim", "auto_arm",
        "a real robot is armed only by an operator (femservo arm): set auto_arm: false with backend '" + backend + "'");
    a->Visit(FEMSERVO_NVP(realtime).Doc("SCHED_FIFO + mlockall when permitted"));
    a->Visit(FEMSERVO_NVP(shutdown_timeout).Doc("s allowed to reach rest on SIGTERM").Range(0.1, 30.0));
    a->Visit(FEMSERVO_NVP(key_file).Doc("command key; \"\": --key-file, $FEMSERVO_KEY_FILE, else the host key"));
    a->Visit(FEMSERVO_NVP(arm_max_age).Doc("s an ARM's stamp may differ from this host's clock").Range(0.1, 60.0));
    core.Serialize(a);
    a->Visit(FEMSERVO_NVP(sim).Doc("the simulated Panda (backend sim)"));
    a->Visit(FEMSERVO_NVP(franka).Doc("the real Panda (backend franka)"));
    a->Check(backend != "franka" || !franka.address.empty(), "franka.address",
             "backend 'franka' needs the robot's FCI IP or hostname");
  }
  /// Throws ConfigError when `unauthenticated` (--unauthenticated) is asked
  /// of a real backend: a real robot takes only authenticated commands.
  void CheckCommandAuthority(bool unauthenticated) const;
};

}  // namespace femservo
