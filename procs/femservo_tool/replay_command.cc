// femservo replay: lcm-logplayer on the main URL (and the image URL when the
// session has an .images.lcmlog beside it).
#include <cstdio>
#include <filesystem>

#include "procs/femservo_tool/child_process.h"
#include "procs/femservo_tool/commands.h"
#include "procs/femservo_tool/replay_rerun.h"
#include "procs/runtime/lcm_url.h"

namespace femservo::tool {
namespace {

std::string ImageLogOf(const std::string& log) {
  const std::string suffix = ".lcmlog";
  if (log.size() <= suffix.size() || log.compare(log.size() - suffix.size(), suffix.size(), suffix) != 0) return "";
  if (log.find(".images.lcmlog") != std::string::npos) return "";
  const std::string images = log.substr(0, log.size() - suffix.size()) + ".images.lcmlog";
  std::error_code ec;
  return std::filesystem::exists(images, ec) && std::filesystem::file_size(images, ec) > 0 ? images : "";
}

int Run(const std::string& log, const std::string& url, double speed, const std::string& channels, bool loop) {
  if (!std::filesystem::exists(log)) {
    std::fprintf(stderr, "femservo replay: %s: no such log\n", log.c_str());
    return 2;
  }
  const std::string images = ImageLogOf(log);
  int result = 0;
  do {
    auto player = [&](const std::string& file, const std::string& lcm_url) {
      std::vector<std::string> argv = {"lcm-logplayer", "-s", std::to_string(speed), "-l", lcm_url};
      if (!channels.empty()) argv.insert(argv.end(), {"-e", channels});
      argv.push_back(file);
      return Spawn(argv, {"LCM_DEFAULT_URL=" + lcm_url});
    };
    std::vector<int> pids = {player(log, url)};
    if (!images.empty()) pids.push_back(player(images, ImageLcmUrl(url)));
    result = WaitForChildren(pids);
  } while (loop && result == 0 && !InterruptRequested());
  return result;
}

}  // namespace

void AddReplayCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("replay", "play a recorded session back onto LCM (lcm-logplayer)");
  auto log = std::make_shared<std::string>();
  auto url = std::make_shared<std::string>();
  auto speed = std::make_shared<double>(1.0);
  auto channels = std::make_shared<std::string>();
  auto loop = std::make_shared<bool>(false);
  cmd->add_option("LOG", *log, "the .lcmlog file")->required();
  cmd->add_option("--lcm-url", *url, "LCM URL to publish on");
  cmd->add_option("--speed", *speed, "playback speed factor (default 1)")->check(CLI::PositiveNumber);
  cmd->add_option("--channels", *channels, "regular expression of channels to play (default all)");
  cmd->add_flag("--loop", *loop, "play again from the start until Ctrl-C");
  auto rerun = std::make_shared<RerunOptions>();
  cmd->add_option("--rerun", rerun->processes,
                  "start fresh processes (fem_server, controller: names in --deploy), play them the recorded inputs on a "
                  "private URL and compare their outputs with the recorded ones; exit 1 when not reproduced")
      ->delimiter(',');
  cmd->add_option("--deploy", rerun->deployment, "deployment the re-run processes come from")
      ->default_val("deploy/sim-one-host.yaml")
      ->check(CLI::ExistingFile);
  cmd->add_option("--fresh-log", rerun->fresh_log, "with --rerun: write the fresh outputs to this .lcmlog");
  cmd->add_option("--feature-tolerance", rerun->tolerance.feature_m,
                  "with --rerun fem_server: p95 feature position deviation allowed, m (default 0.003)");
  cmd->add_option("--jacobian-tolerance", rerun->tolerance.jacobian_rel,
                  "with --rerun fem_server: p95 relative J_D deviation allowed (default 0.1)");
  cmd->add_option("--path-tolerance", rerun->tolerance.path_m,
                  "with --rerun fem_server,controller: commanded gripper path deviation allowed, m (default 0.006)");
  cmd->callback([=] {
    if (rerun->processes.empty()) {
      *rc = Run(*log, Url(*url), *speed, *channels, *loop);
      return;
    }
    rerun->log = *log;
    rerun->url = *url;
    rerun->speed = *speed;
    *rc = RunRerun(*rerun);
  });
}

}  // namespace femservo::tool
