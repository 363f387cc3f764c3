/// femservo_controller: the deformation servo (eq. 26) at a fixed rate.
#include "femservo/heartbeat_t.hpp"
#include "procs/controller/controller_node.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/realtime.h"

namespace femservo {
namespace {

int DoMain(ProcessContext& ctx) {
  const ControllerConfig config = LoadConfig<ControllerConfig>(ctx.args.config_path);
  // ConfigError (exit 2) naming the file when the key cannot be used.
  const CommandAuthority authority = LoadCommandAuthority(ctx.args.key_file, config.key_file, ctx.args.unauthenticated);
  if (!authority.key) ctx.health.SetDetail("UNAUTHENTICATED");
  ControllerNode controller(config, ctx, authority);
  controller.Subscribe();  // before the loop: the first subscribe can block
  const LcmNode::ReceiveScope receiving = ctx.node.StartReceiving();  // stopped before the handlers' state dies
  ctx.heartbeat.Start();
  FixedRateLoop loop(ctx.clock, 1.0 / config.rate, ctx.stop);
  const HeartbeatPublisher::Reporting reporting = ctx.heartbeat.Report(loop.stats());  // cleared before the loop goes
  controller.set_loop_stats(&loop.stats());
  if (config.realtime) {
    const std::string refused = TryRealtime(80, false);
    if (!refused.empty()) spdlog::info("running without real-time scheduling: {}", refused);
  }
  ctx.health.state.store(heartbeat_t::STATE_RUNNING);
  spdlog::info("controller running at {} Hz, law {}; {}", config.rate, config.law, authority.Describe());
  loop.Run([&](int64_t now_utime, double dt) { controller.Tick(1e-6 * static_cast<double>(now_utime), dt); });
  return 0;
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  return femservo::RunProcess(argc, argv, "controller", nullptr, femservo::DoMain);
}
