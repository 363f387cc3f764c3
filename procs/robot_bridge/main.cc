/// femservo_robot_bridge: the 1 kHz bridge between GRIPPER_CMD and the Panda
/// (simulated by default; libfranka when built with it).
#include <memory>

#include "procs/robot_bridge/bridge_node.h"

namespace femservo {
namespace {

std::unique_ptr<bridge::RobotBackend> MakeBackend(const BridgeProcessConfig& config) {
  if (config.backend == "franka") {
#ifdef FEMSERVO_HAVE_LIBFRANKA
    return std::make_unique<bridge::FrankaBackend>(config.franka);
#endif
  }
  return std::make_unique<bridge::SimBackend>(config.sim);
}

int DoMain(ProcessContext& ctx) {
  const BridgeProcessConfig config = LoadConfig<BridgeProcessConfig>(ctx.args.config_path);
  std::unique_ptr<bridge::RobotBackend> backend = MakeBackend(config);
  BridgeNode node(config, ctx, *backend);
  node.Start();
  const LcmNode::ReceiveScope receiving = ctx.node.StartReceiving();
  ctx.heartbeat.Start();
  spdlog::info("robot_bridge: backend {}, ROBOT_STATE at {} Hz{}", config.backend, config.state_rate,
               config.auto_arm ? ", auto-arm" : "");
  return node.Run();
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  return femservo::RunProcess(argc, argv, "robot_bridge", nullptr, femservo::DoMain);
}
