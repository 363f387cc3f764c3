// femservo push: a disturbance push on the simulated object (SIM_PUSH, read by
// sim_world only; rejected pushes are counted in its HEARTBEAT).
#include <cstdio>

#include "femservo/sim_push_t.hpp"
#include "procs/femservo_tool/commands.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/lcm_node.h"

namespace femservo::tool {
namespace {

struct PushArgs {
  std::string url;
  std::vector<double> force;
  std::vector<double> at;
  int feature = 1;
  double radius = 0.02;
  double duration = 0.3;
};

int Run(const PushArgs& a) {
  if (a.force.size() != 3 || (!a.at.empty() && a.at.size() != 3)) {
    std::fprintf(stderr, "femservo push: --force and --at take x,y,z\n");
    return 2;
  }
  ProcessHealth health;
  LcmNode node(Url(a.url), health);
  sim_push_t m{};
  m.header.utime = WallUtime();
  m.header.frame = "C";
  m.feature_id = a.at.empty() ? a.feature : 0;
  for (int k = 0; k < 3; ++k) {
    m.force_C[k] = a.force[static_cast<size_t>(k)];
    m.point_C[k] = a.at.empty() ? 0.0 : a.at[static_cast<size_t>(k)];
  }
  m.radius = a.radius;
  m.duration = a.duration;
  if (!node.Publish(channels::kSimPush, m)) return 1;
  std::printf("SIM_PUSH sent: %.3g %.3g %.3g N in C for %.2f s around %s (radius %.3f m)\n", m.force_C[0],
              m.force_C[1], m.force_C[2], m.duration,
              m.feature_id != 0 ? ("feature " + std::to_string(m.feature_id)).c_str() : "the point given", m.radius);
  return 0;
}

}  // namespace

void AddPushCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("push", "push the simulated object (sim_world): a disturbance");
  auto a = std::make_shared<PushArgs>();
  cmd->add_option("--lcm-url", a->url, "LCM URL");
  cmd->add_option("--force", a->force, "N, x,y,z in the camera frame C")->delimiter(',')->required();
  cmd->add_option("--feature", a->feature, "around this feature point (default 1)");
  cmd->add_option("--at", a->at, "or around this point, m, x,y,z in C")->delimiter(',');
  cmd->add_option("--radius", a->radius, "m, nodes within this distance share the force (default 0.02)");
  cmd->add_option("--duration", a->duration, "s (default 0.3; 0 ends a running push)");
  cmd->callback([=] { *rc = Run(*a); });
}

}  // namespace femservo::tool
