/// femservo_fem_server: the FEM of the object, kept aligned with the RGB-D
/// cloud; DEFORMATION_MODEL (J_D, gamma, J_S) once per step h.
#include "procs/fem_server/fem_server_node.h"
#include "procs/runtime/fixed_rate_loop.h"

namespace femservo {
namespace {

int DoMain(ProcessContext& ctx) {
  const FemServerConfig config = LoadConfig<FemServerConfig>(ctx.args.config_path);
  FemServerNode server(config, ctx);
  server.Subscribe();  // before the loop: the first subscribe can block
  const LcmNode::ReceiveScope receiving = ctx.node.StartReceiving();
  ctx.heartbeat.Start();
  FixedRateLoop loop(ctx.clock, 1.0 / config.rate, ctx.stop);
  const HeartbeatPublisher::Reporting reporting = ctx.heartbeat.Report(loop.stats());  // cleared before the loop goes
  loop.Run([&](int64_t now_utime, double) { server.Tick(now_utime); });
  return 0;
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) {
  return femservo::RunProcess(argc, argv, "fem_server", nullptr, femservo::DoMain);
}
