// femservo view: starts femservo_viewer (found like every process of a
// deployment), live on the LCM URL or playing a recorded session.
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "procs/femservo_tool/commands.h"
#include "procs/femservo_tool/launcher.h"

namespace femservo::tool {
namespace {

struct ViewOptions {
  int port = 8765;
  std::string log;
  std::string config;
  std::string lcm_url;
};

int Run(const ViewOptions& o) {
  const std::string binary = FindProcessBinary("femservo_viewer");
  if (binary.empty()) {
    std::fprintf(stderr, "femservo view: femservo_viewer not found beside femservo, in the build tree, or on PATH\n");
    return 2;
  }
  std::vector<std::string> args = {binary, "--port", std::to_string(o.port), "--lcm-url", Url(o.lcm_url)};
  if (!o.log.empty()) args.insert(args.end(), {"--log", o.log});
  if (!o.config.empty()) args.insert(args.end(), {"--config", o.config});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fprintf(stderr, "femservo view: open http://localhost:%d/ (or http://<this host>:%d/ from another machine)\n",
               o.port, o.port);
  ::execv(binary.c_str(), argv.data());
  std::perror("femservo view: cannot start femservo_viewer");
  return 1;
}

}  // namespace

void AddViewCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("view", "the live system (or a recorded session) in a browser, http://host:PORT/");
  auto o = std::make_shared<ViewOptions>();
  cmd->add_option("--port", o->port, "TCP port of the page and the Foxglove WebSocket protocol (default 8765)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--log", o->log, "play this recorded session (.lcmlog), with a timeline")->check(CLI::ExistingFile);
  cmd->add_option("--config", o->config, "femservo_viewer's config (YAML)");
  cmd->add_option("--lcm-url", o->lcm_url, "LCM URL (default $LCM_DEFAULT_URL, else the default)");
  cmd->callback([=] { *rc = Run(*o); });
}

}  // namespace femservo::tool
