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
    // A build question, not a config one: the same file is valid on every
    // host, and this binary says why it cannot drive the robot.
#ifdef FEMSERVO_HAVE_LIBFRANKA
    return std::make_unique<bridge::FrankaBackend>(config.franka);
#else
    throw ConfigError(
        "backend",
        "'franka' needs libfranka 0.9, which this build of femservo_robot_bridge did not "
        "find (install libfranka 0.9 and rebuild; `femservo_robot_bridge --version` says what it was built with)");
#endif
  }
  return std::make_unique<bridge::SimBackend>(config.sim);
}

class BridgeProcess : public ProcessParts {
 public:
  BridgeProcess(const BridgeProcessConfig& config, ProcessContext& ctx)
      : config_((config.CheckCommandAuthority(ctx.args.unauthenticated), config)),
        ctx_(ctx),
        // ConfigError (exit 2) naming the file when the key cannot be used.
        authority_(LoadCommandAuthority(ctx.args.key_file, config.key_file, ctx.args.unauthenticated)),
        backend_(MakeBackend(config, ctx)),
        node_(config_, ctx, *backend_, authority_) {}
  void Subscribe() override { node_.Start(); }
  LoopStats* Stats() override { return &node_.tick_stats(); }
  int Run() override {
    spdlog::info("robot_bridge: backend {}{}, ROBOT_STATE at {} Hz{}; {}", config_.backend,
                 ctx_.sim_clock != nullptr ? " on SIM_CLOCK" : "", config_.state_rate,
                 config_.auto_arm ? ", auto-arm" : "", authority_.Describe());
    return node_.Run();
  }

 private:
  const BridgeProcessConfig config_;
  ProcessContext& ctx_;
  const CommandAuthority authority_;
  std::unique_ptr<bridge::RobotBackend> backend_;
  BridgeNode node_;  // last: it goes first, before the backend it drives
};

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  return femservo::RunProcess<femservo::BridgeProcessConfig>(
      argc, argv, "robot_bridge", nullptr,
      [](const femservo::BridgeProcessConfig& config, femservo::ProcessContext& ctx) {
        return std::make_unique<femservo::BridgeProcess>(config, ctx);
      });
}
