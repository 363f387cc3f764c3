#include "procs/robot_bridge/bridge_process_config.h"

#include "procs/runtime/config_eigen.h"

namespace femservo {
void BridgeProcessConfig::Read(ConfigNode& n) {
  n.Get("backend", &backend);
  n.Get("controller", &controller);
  n.Get("state_rate", &state_rate);
  n.Get("auto_arm", &auto_arm);
  n.Get("realtime", &realtime);
  n.Get("shutdown_timeout", &shutdown_timeout);
  n.Get("key_file", &key_file);
  n.Get("arm_max_age", &arm_max_age);
  ConfigNode x_bc = n.Child("X_BC");
  ReadPose(x_bc, &core.X_BC);
  ConfigNode x_eg = n.Child("X_EG");
  ReadPose(x_eg, &core.X_EG);
  ConfigNode m = n.Child("margins");
  m.Get("velocity", &core.margins.velocity);
  m.Get("acceleration", &core.margins.acceleration);
  m.Get("jerk", &core.margins.jerk);
  m.Get("cartesian", &core.margins.cartesian);
  m.Get("position_margin", &core.margins.position_margin);
  ConfigNode w = n.Child("workspace");
  ReadVector3(w, "min", &core.workspace.p_lo);
  ReadVector3(w, "max", &core.workspace.p_hi);
  w.Get("gain", &core.workspace.gain);
  ConfigNode d = n.Child("dik");
  d.Get("manipulability_threshold", &core.dik.manipulability_threshold);
  d.Get("damping_max", &core.dik.damping_max);
  d.Get("null_zone", &core.dik.null_zone);
  d.Get("null_speed", &core.dik.null_speed);
  ConfigNode g = n.Child("commands");
  g.Get("timeout", &core.gate.default_timeout);
  g.Get("max_future", &core.gate.max_future);
  g.Get("max_latency", &core.gate.max_latency);
  n.Get("heartbeat_timeout", &core.heartbeat_timeout);
  n.Get("stall_period", &core.stall_period);
  n.Get("tracking_tolerance", &core.tracking_tolerance);
  ConfigNode s = n.Child("sim");
  std::vector<double> q0;
  s.Get("q0", &q0);
  if (!q0.empty()) {
    CheckConfig(q0.size() == 7, "sim.q0", "needs 7 joint angles (rad)");
    for (int i = 0; i < 7; ++i) sim.q0(i) = q0[static_cast<size_t>(i)];
  }
  s.Get("latency_cycles", &sim.latency_cycles);
  s.Get("packet_loss", &sim.packet_loss);
  int seed = static_cast<int>(sim.seed);
  s.Get("seed", &seed);
  sim.seed = static_cast<uint64_t>(seed);
  ConfigNode f = n.Child("franka");
  f.Get("address", &franka.address);
  f.Get("limit_rate", &franka.limit_rate);
  f.Get("cutoff_frequency", &franka.cutoff_frequency);
}

void BridgeProcessConfig::Validate() const {
  CheckOneOf("backend", backend, {"sim", "franka"});
  CheckConfig(!controller.empty(), "controller", "must name the controller process");
  CheckRange("state_rate", state_rate, 1.0, 1000.0);
  CheckRange("shutdown_timeout", shutdown_timeout, 0.1, 30.0);
  CheckRange("arm_max_age", arm_max_age, 0.1, 60.0);
  CheckConfig(!auto_arm || backend == "sim", "auto_arm",
              "a real robot is armed only by an operator (femservo arm): set auto_arm: false with backend '" +
                  backend + "'");
  // The cores validate their own structs; turn their messages into config errors.
  try {
    core.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("(bridge core)", e.what());
  }
  try {
    if (backend == "sim") sim.Validate();
#ifdef FEMSERVO_HAVE_LIBFRANKA
    if (backend == "franka") franka.Validate();
#else
    CheckConfig(backend != "franka", "backend", "'franka' needs libfranka 0.9, which this build did not find");
#endif
  } catch (const std::invalid_argument& e) {
    throw ConfigError(backend, e.what());
  }
}

void BridgeProcessConfig::CheckCommandAuthority(bool unauthenticated) const {
  CheckConfig(!unauthenticated || backend == "sim", "backend",
              "'" + backend + "' with --unauthenticated: a real robot takes only authenticated commands "
              "(remove unauthenticated: true from the deployment)");
}

}  // namespace femservo
