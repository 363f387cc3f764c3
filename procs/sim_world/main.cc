/// femservo_sim_world: the simulated true object (simulation only).
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/sim_world/sim_world_node.h"

namespace femservo {
namespace {

int DoMain(ProcessContext& ctx) {
  const SimWorldConfig config = LoadConfig<SimWorldConfig>(ctx.args.config_path);
  SimWorldNode world(config, ctx);
  world.Subscribe();
  const LcmNode::ReceiveScope receiving = ctx.node.StartReceiving();
  ctx.heartbeat.Start();
  FixedRateLoop loop(ctx.clock, config.physics_step, ctx.stop);
  const HeartbeatPublisher::Reporting reporting = ctx.heartbeat.Report(loop.stats());  // cleared before the loop goes
  loop.Run([&](int64_t now_utime, double dt) {
    world.Tick(1e-6 * static_cast<double>(now_utime), dt, loop.stats().overruns.load());
  });
  return 0;
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  return femservo::RunProcess(argc, argv, "sim_world", nullptr, femservo::DoMain);
}
