// femservo arm / disarm / stop: operator commands to robot_bridge (BRIDGE_CMD),
// confirmed from ROBOT_STATE.
#include <cstdio>
#include <mutex>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/femservo_tool/commands.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/lcm_node.h"

namespace femservo::tool {
namespace {

const char* ModeName(int8_t m) {
  switch (m) {
    case robot_state_t::MODE_IDLE: return "idle";
    case robot_state_t::MODE_ARMED: return "armed";
    case robot_state_t::MODE_RUNNING: return "running";
    case robot_state_t::MODE_STOPPING: return "stopping";
    case robot_state_t::MODE_FAULT: return "fault";
    default: return "?";
  }
}

int Run(const std::string& url, int8_t command, const std::string& controller, const std::string& reason,
        double wait) {
  // What the receive thread writes, declared before the node so that the
  // node (and its thread) goes first on return.
  std::mutex mutex;
  robot_state_t last{};
  bool seen = false;
  ProcessHealth health;
  LcmNode node(url, health);
  node.Subscribe<robot_state_t>(channels::kRobotState, [&](const robot_state_t& s, const RxInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    last = s;
    seen = true;
  });
  node.Start();
  bridge_cmd_t cmd{};
  cmd.header.utime = WallUtime();
  cmd.header.frame = "";
  cmd.command = command;
  cmd.controller = controller;
  cmd.reason = reason;
  node.Publish(channels::kBridgeCmd, cmd);
  const double end = MonotonicSeconds() + wait;
  StopToken sleeper;
  while (MonotonicSeconds() < end) {
    sleeper.SleepFor(0.05);
    std::lock_guard<std::mutex> lock(mutex);
    if (!seen) continue;
    const bool done = (command == bridge_cmd_t::ARM && last.mode != robot_state_t::MODE_IDLE &&
                       last.mode != robot_state_t::MODE_FAULT) ||
                      (command == bridge_cmd_t::DISARM && last.mode == robot_state_t::MODE_IDLE) ||
                      (command == bridge_cmd_t::STOP && last.mode != robot_state_t::MODE_RUNNING);
    if (done) {
      std::printf("robot_bridge: %s (session %lld)\n", ModeName(last.mode), static_cast<long long>(last.session));
      return 0;
    }
  }
  std::lock_guard<std::mutex> lock(mutex);
  if (!seen) {
    std::fprintf(stderr, "femservo: no ROBOT_STATE on %s: is robot_bridge running?\n", url.c_str());
  } else {
    std::fprintf(stderr, "femservo: robot_bridge is %s%s%s\n", ModeName(last.mode), last.fault.empty() ? "" : ": ",
                 last.fault.c_str());
  }
  return 1;
}

void Add(CLI::App& app, int* rc, const char* name, const char* help, int8_t command) {
  auto* cmd = app.add_subcommand(name, help);
  auto url = std::make_shared<std::string>();
  auto controller = std::make_shared<std::string>("controller");
  auto reason = std::make_shared<std::string>();
  auto wait = std::make_shared<double>(3.0);
  cmd->add_option("--lcm-url", *url, "LCM URL");
  if (command == bridge_cmd_t::ARM) {
    cmd->add_option("--controller", *controller, "name of the controller allowed to command (default controller)");
  }
  cmd->add_option("--reason", *reason, "note for the log");
  cmd->add_option("--wait", *wait, "seconds to wait for robot_bridge to confirm (default 3)");
  cmd->callback([=] { *rc = Run(Url(*url), command, *controller, *reason, *wait); });
}

}  // namespace

void AddArmCommands(CLI::App& app, int* rc) {
  Add(app, rc, "arm", "arm robot_bridge: start a session (clears a latched fault)", bridge_cmd_t::ARM);
  Add(app, rc, "disarm", "bring the robot to rest and disarm robot_bridge", bridge_cmd_t::DISARM);
  Add(app, rc, "stop", "bring the robot to rest, stay armed", bridge_cmd_t::STOP);
}

}  // namespace femservo::tool
