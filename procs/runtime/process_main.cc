#include "procs/runtime/process_main.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <thread>
#include <vector>

#include <unistd.h>

#include "femservo/heartbeat_t.hpp"
#include "femservo/sim_clock_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/config.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/logging.h"
#include "procs/runtime/version.h"

namespace femservo {
namespace {

volatile std::sig_atomic_t g_signals = 0;

// Async-signal-safe: count, and exit at once on the second signal (the
// operator insists). A handler (not blocked signals and sigwait) works
// whichever thread the kernel picks, including threads that libraries such
// as OpenBLAS start before main() with the signals unblocked.
void OnSignal(int) {
  g_signals = g_signals + 1;
  if (g_signals >= 2) _exit(130);
}

/// Turns SIGINT/SIGTERM into a stop request, polled every 10 ms.
class SignalWatcher {
 public:
  explicit SignalWatcher(StopToken& stop) : stop_(stop) {
    struct sigaction sa {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    thread_ = std::thread([this] {
      while (done_.SleepFor(0.01)) {
        if (g_signals > 0) stop_.RequestStop();
      }
    });
  }
  ~SignalWatcher() {
    done_.RequestStop();
    thread_.join();
  }

 private:
  StopToken& stop_;
  StopToken done_;
  std::thread thread_;
};

void SubscribeSimClock(LcmNode& node, SimClock& sim) {
  node.Subscribe<sim_clock_t>(
      channels::kSimClock,
      [&sim](const sim_clock_t& m, const RxInfo&) {
        sim.set_time_factor(m.time_factor);
        sim.Set(m.header.utime);
      },
      [](const sim_clock_t& m) -> ValidationResult {
        if (!(m.time_factor >= 0.0 && m.time_factor <= 1e6)) {
          return "time_factor " + std::to_string(m.time_factor) + " outside [0, 1e6]";
        }
        return std::nullopt;
      });
}

/// The order of process_parts.h: subscribe, receive, heartbeat and report,
/// run. The locals (reporting, then receiving) go before the parameter
/// `parts`, on every path out, exceptions included: no handler runs on
/// parts that are gone.
int RunParts(std::unique_ptr<ProcessParts> parts, ProcessContext& ctx) {
  parts->Subscribe();
  std::vector<std::unique_ptr<LcmNode::ReceiveScope>> receiving;
  receiving.push_back(std::make_unique<LcmNode::ReceiveScope>(ctx.node));
  for (LcmNode* extra : parts->ExtraNodes()) receiving.push_back(std::make_unique<LcmNode::ReceiveScope>(*extra));
  ctx.heartbeat.Start();
  std::optional<HeartbeatPublisher::Reporting> reporting;
  if (LoopStats* stats = parts->Stats()) reporting.emplace(ctx.heartbeat, *stats);
  return parts->Run();
}

}  // namespace

int RunProcess(int argc, char** argv, const std::string& kind, const std::function<void(CLI::App&)>& add_options,
               const ConfigHooks& config) {
  ProcessArgs args;
  args.name = kind;
  std::string cli_url;
  CLI::App app{"femservo " + kind};
  app.add_option("--config", args.config_path, "YAML config file (default: built-in defaults)");
  app.add_option("--lcm-url", cli_url, "LCM URL (default: $LCM_DEFAULT_URL, else " + std::string(kDefaultLcmUrl) + ")");
  std::string cli_image_url;
  app.add_option("--image-lcm-url", cli_image_url,
                 "LCM URL of CAMERA_RGBD (default: the next port of the LCM URL with ttl=0, so images stay on this "
                 "host)");
  app.add_option("--name", args.name, "process name in HEARTBEAT");
  app.add_flag("--sim-clock", args.use_sim_clock, "take time from the SIM_CLOCK channel");
  app.add_option("--log-level", args.log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.add_option("--key-file", args.key_file,
                 "command key (controller, robot_bridge; overrides key_file in the config; default: the host key, "
                 "docs/SECURITY.md)");
  app.add_flag("--unauthenticated", args.unauthenticated,
               "neither sign nor check commands (simulation only; logged as a warning)");
  bool print = false;
  app.add_flag("--print-config", print, "print the effective config (defaults, then --config) as YAML and exit");
  app.set_version_flag("--version", VersionString());
  if (add_options) add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (print) {
    try {
      std::fputs(config.print(args.config_path).c_str(), stdout);
      return 0;
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "femservo_%s: %s\n", kind.c_str(), e.what());
      return 2;
    }
  }
  args.lcm_url = ResolveLcmUrl(cli_url);
  args.image_lcm_url = cli_image_url.empty() ? ImageLcmUrl(args.lcm_url) : ProcessLcmUrl(cli_image_url);

  StopToken stop;
  SignalWatcher signals(stop);
  log::Init(args.name, args.log_level);
  ProcessHealth health;
  health.state.store(heartbeat_t::STATE_STARTING);
  try {
    const PartsMaker make_parts = config.load(args.config_path);  // a bad config: exit 2 before any network
    WallClock wall;
    SimClock sim;
    Clock& clock = args.use_sim_clock ? static_cast<Clock&>(sim) : static_cast<Clock&>(wall);
    LcmNode node(ProcessLcmUrl(args.lcm_url), health);
    if (args.use_sim_clock) SubscribeSimClock(node, sim);
    HeartbeatPublisher heartbeat(node, clock, args.name);
    ProcessContext ctx{args, stop, health, clock, node, heartbeat, args.use_sim_clock ? &sim : nullptr};
    spdlog::info("starting (pid {}, LCM {}{})", getpid(), args.lcm_url, args.use_sim_clock ? ", sim clock" : "");
    const int rc = RunParts(make_parts(ctx), ctx);
    health.state.store(heartbeat_t::STATE_STOPPING);
    heartbeat.Stop();
    node.Stop();
    spdlog::info("stopped");
    return rc;
  } catch (const ConfigError& e) {
    // Once: the log goes to stderr (the launcher's per-process log file).
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("fatal: {}", e.what());
    return 1;
  }
}

}  // namespace femservo
