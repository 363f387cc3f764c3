/// femservo_robot_bridge: the 1 kHz bridge between GRIPPER_CMD and the Panda
/// (simulated by default; libfranka when built with it).
#include <memory>

#include "procs/robot_bridge/bridge_node.h"
#include "procs/robot_bridge/sim_clock_backend.h"

namespace femservo {
namespace {

std::unique_ptr<bridge::RobotBackend> MakeBackend(const BridgeProcessConfig& config, ProcessContext& ctx) {
  if (ctx.sim_clock != nullptr) {
    if (config.backend != "sim") {
      throw ConfigError("backend", "'" + config.backend + "' with --sim-clock: a real robot runs in real time and "
                                   "cannot follow simulated time (use backend: sim, or no --sim-clock)");
    }
    return std::make_unique<SimClockBackend>(config.sim, *ctx.sim_clock, ctx.stop);
  }
  if (config.backend == "franka") {
#ifdef FEMSERVO_HAVE_LIBFRANKA
    return std::make_unique<bridge::FrankaBackend>(config.franka);
#endif
  }
  return std::make_unique<bridge::SimBackend>(config.sim);
}

int DoMain(ProcessContext& ctx) {
  const BridgeProcessConfig config = LoadConfig<BridgeProcessConfig>(ctx.args.config_path);
  config.CheckCommandAuthority(ctx.args.unauthenticated);
  // ConfigError (exit 2) naming the file when the key cannot be used.
  const CommandAuthority authority = LoadCommandAuthority(ctx.args.key_file, config.key_file, ctx.args.unauthenticated);
  std::unique_ptr<bridge::RobotBackend> backend = MakeBackend(config, ctx);
  BridgeNode node(config, ctx, *backend, authority);
  node.Start();
  const LcmNode::ReceiveScope receiving = ctx.node.StartReceiving();
  ctx.heartbeat.Start();
  spdlog::info("robot_bridge: backend {}{}, ROBOT_STATE at {} Hz{}; {}", config.backend,
               ctx.sim_clock != nullptr ? " on SIM_CLOCK" : "", config.state_rate,
               config.auto_arm ? ", auto-arm" : "", authority.Describe());
  return node.Run();
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  return femservo::RunProcess(argc, argv, "robot_bridge", nullptr, femservo::DoMain);
}
