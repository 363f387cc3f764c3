// Test helper: a BridgeCore closed on a SimPanda with a simulated clock.
#pragma once

#include <cmath>
#include <cstdint>

#include "robot_bridge/bridge_core.h"
#include "robot_bridge/sim_backend.h"

namespace femservo {
namespace bridge {
namespace test {

inline Vector7d Ready() {
  return (Vector7d() << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4).finished();
}

/// A config with the controller heartbeat check off (tests feed it when needed).
inline BridgeConfig TestConfig() {
  BridgeConfig config;
  config.heartbeat_timeout = 0.0;
  return config;
}

struct Rig {
  explicit Rig(const BridgeConfig& config = TestConfig(), const SimConfig& sim_config = SimConfig{})
      : core(config), sim(sim_config) {
    core.Start(t, sim.state());
  }

  int64_t WallUtime() const { return kWall0 + static_cast<int64_t>(std::llround(t * 1e6)); }

  /// A command of the current session, next seq, dated now.
  GripperCommand Cmd(const Vector6d& V, int8_t frame = 1) {
    GripperCommand c;
    c.seq = ++seq;
    c.utime = WallUtime();
    c.source_utime = c.utime - 15'000;
    c.session = session;
    c.twist_frame = frame;
    c.V_G = V;
    return c;
  }
  CommandVerdict Send(const GripperCommand& c) { return core.OnCommand(c, t, WallUtime()); }

  bool Arm() {
    ++session;
    seq = 0;
    return core.Arm(session, t);
  }

  /// One tick of dt: advance the clock, tick the core, apply to the sim.
  const BridgeOutput& Tick(double dt) {
    t += dt;
    const BridgeOutput& out = core.Tick(t, sim.state());
    sim.Step(dt, out.dq_cmd);
    return out;
  }

  static constexpr int64_t kWall0 = 1'700'000'000'000'000;
  BridgeCore core;
  SimPanda sim;
  double t = 100.0;
  int64_t session = 0;
  int64_t seq = 0;
};

}  // namespace test
}  // namespace bridge
}  // namespace femservo
