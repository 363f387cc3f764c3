// femservo simclock: the SIM_CLOCK source. Simulated time advances by one
// tick per message at a wall rate of tick / time_factor, so processes run with
// --sim-clock (femservo launch --time-factor) run at that fraction of real time.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "femservo/heartbeat_t.hpp"
#include "femservo/sim_clock_t.hpp"
#include "procs/femservo_tool/commands.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/heartbeat_publisher.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/realtime.h"

namespace femservo::tool {
namespace {

volatile std::sig_atomic_t g_signals = 0;
void OnSignal(int) { g_signals = g_signals + 1; }

struct SimClockArgs {
  std::string url;
  std::string name = "sim_clock";
  double time_factor = 1.0;
  double tick = 1e-3;
  double duration = 0.0;
};

int Run(const SimClockArgs& a) {
  if (!(a.time_factor > 0.0 && a.time_factor <= 1.0)) {
    std::fprintf(stderr, "femservo simclock: --time-factor %g outside (0, 1]\n", a.time_factor);
    return 2;
  }
  if (!(a.tick >= 1e-4 && a.tick <= 0.01)) {
    std::fprintf(stderr, "femservo simclock: --tick %g s outside [1e-4, 0.01]\n", a.tick);
    return 2;
  }
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  ProcessHealth health;
  LcmNode node(Url(a.url), health);
  WallClock wall;
  HeartbeatPublisher heartbeat(node, wall, a.name);
  StopToken stop;
  // The wall period of a tick; a late wake-up publishes one tick, not a burst,
  // so simulated time then runs a little slower than asked (the detail says how much).
  FixedRateLoop loop(wall, a.tick / a.time_factor, stop);
  const HeartbeatPublisher::Reporting reporting = heartbeat.Report(loop.stats());
  const std::string refused = TryRealtime(80, false);
  health.state.store(heartbeat_t::STATE_RUNNING);
  health.SetDetail("starting");
  heartbeat.Start();

  const int64_t tick_us = std::llround(a.tick * 1e6);
  sim_clock_t m{};
  m.header.utime = WallUtime() / tick_us * tick_us;  // simulated time starts at the wall time
  m.header.frame = "";
  m.time_factor = a.time_factor;
  std::printf("SIM_CLOCK: %g s ticks every %g ms of wall time (time factor %g)%s%s\n", a.tick,
              1e3 * a.tick / a.time_factor, a.time_factor, refused.empty() ? "" : "; not real-time: ",
              refused.c_str());
  std::fflush(stdout);

  const double start = MonotonicSeconds();
  double window_wall = start;
  int64_t window_sim = m.header.utime;
  loop.Run([&](int64_t, double) {
    if (g_signals > 0 || (a.duration > 0.0 && MonotonicSeconds() - start >= a.duration)) {
      stop.RequestStop();
      return;
    }
    m.header.utime += tick_us;
    ++m.header.seq;
    if (node.Publish(channels::kSimClock, m)) health.published.fetch_add(1);
    const double now = MonotonicSeconds();
    if (now - window_wall >= 2.0) {
      const double achieved = 1e-6 * static_cast<double>(m.header.utime - window_sim) / (now - window_wall);
      char detail[160];
      std::snprintf(detail, sizeof(detail), "time factor %.2f asked, %.3f measured over %.1f s; tick %g ms",
                    a.time_factor, achieved, now - window_wall, 1e3 * a.tick);
      health.SetDetail(detail);
      window_wall = now;
      window_sim = m.header.utime;
    }
  });
  heartbeat.Stop();
  std::printf("SIM_CLOCK stopped after %.1f s of simulated time\n",
              1e-6 * static_cast<double>(m.header.seq * tick_us));
  return 0;
}

}  // namespace

void AddSimClockCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("simclock", "publish SIM_CLOCK: simulated time at a fraction of real time "
                                             "(for processes run with --sim-clock)");
  auto a = std::make_shared<SimClockArgs>();
  cmd->add_option("--lcm-url", a->url, "LCM URL");
  cmd->add_option("--name", a->name, "name in HEARTBEAT (default sim_clock)");
  cmd->add_option("--time-factor", a->time_factor, "simulated seconds per wall second, in (0, 1] (default 1)");
  cmd->add_option("--tick", a->tick, "s of simulated time per message (default 0.001: one per bridge cycle)");
  cmd->add_option("--duration", a->duration, "stop after this many wall seconds (default: at Ctrl-C)");
  cmd->callback([=] { *rc = Run(*a); });
}

}  // namespace femservo::tool
