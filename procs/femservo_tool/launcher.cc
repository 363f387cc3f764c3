#include "procs/femservo_tool/launcher.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include "femservo/bridge_cmd_t.hpp"
#include "procs/femservo_tool/child_process.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"

namespace femservo::tool {
namespace {
volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }
}  // namespace

std::string FindProcessBinary(const std::string& binary) {
  if (binary.find('/') != std::string::npos) return access(binary.c_str(), X_OK) == 0 ? binary : "";
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path dir = self.parent_path();
    std::string short_name = binary;
    if (short_name.rfind("femservo_", 0) == 0) short_name = short_name.substr(9);
    for (const std::filesystem::path& p : {dir / binary, dir.parent_path() / short_name / binary}) {
      if (access(p.c_str(), X_OK) == 0) return p.string();
    }
  }
  return FindOnPath(binary);
}

Launcher::Launcher(const Deployment& deployment, const std::string& host, bool show_table, const SimTime& sim)
    : deployment_(deployment), host_(host), show_table_(show_table), sim_(sim), node_(deployment.lcm_url, health_) {
  // The clock goes first: every other process waits for its first SIM_CLOCK,
  // and it must outlive them so the bridge can bring the robot to rest.
  if (sim_.enabled()) deployment_.processes.insert(deployment_.processes.begin(), SimClockSpec(host));
  for (const ProcessSpec* spec : deployment_.ForHost(host)) {
    Child child;
    child.spec = spec;
    children_.push_back(child);
  }
  if (children_.empty()) throw std::runtime_error("deployment " + deployment.name + " has no process on host '" + host + "'");
  for (const Child& c : children_) {
    if (FindProcessBinary(c.spec->binary).empty()) {
      throw std::runtime_error("process " + c.spec->name + ": binary " + c.spec->binary +
                               " not found (built? see README: make demo builds everything)");
    }
  }
  node_.Subscribe<heartbeat_t>(channels::kHeartbeat, [this](const heartbeat_t& hb, const RxInfo& rx) {
    std::lock_guard<std::mutex> lock(mutex_);
    heartbeats_[hb.name] = {hb, rx.recv_mono};
  });
  node_.Subscribe<robot_state_t>(channels::kRobotState, [this](const robot_state_t& rs, const RxInfo& rx) {
    std::lock_guard<std::mutex> lock(mutex_);
    robot_ = rs;
    robot_seen_ = rx.recv_mono;
  });
  node_.Start();
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

Launcher::~Launcher() {
  for (Child& c : children_) {
    if (c.pid > 0) kill(c.pid, SIGKILL);
  }
  node_.Stop();
}

int Launcher::Spawn(const ProcessSpec& spec) {
  if (sim_.enabled() && &spec == &deployment_.processes.front()) {
    std::vector<std::string> argv = {FindProcessBinary(spec.binary)};
    for (const std::string& arg : SimClockArgs(spec, deployment_.lcm_url, sim_)) argv.push_back(arg);
    return tool::Spawn(argv, {}, /*own_group=*/true);
  }
  std::vector<std::string> argv = {FindProcessBinary(spec.binary), "--name", spec.name, "--lcm-url",
                                   deployment_.lcm_url};
  if (sim_.enabled()) argv.push_back("--sim-clock");
  if (!spec.config.empty()) argv.insert(argv.end(), {"--config", spec.config});
  // Every process takes --key-file; the controller and robot_bridge use it.
  if (!deployment_.key_file.empty()) argv.insert(argv.end(), {"--key-file", deployment_.key_file});
  argv.insert(argv.end(), spec.args.begin(), spec.args.end());
  return tool::Spawn(argv, {}, /*own_group=*/true);
}

bool Launcher::WaitRunning(const std::string& name, double timeout) {
  const double start = MonotonicSeconds();
  while (MonotonicSeconds() - start < timeout && !g_stop) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = heartbeats_.find(name);
      if (it != heartbeats_.end() && it->second.second >= start &&
          (it->second.first.state == heartbeat_t::STATE_RUNNING || it->second.first.state == heartbeat_t::STATE_DEGRADED)) {
        return true;
      }
    }
    usleep(20000);
  }
  return false;
}

void Launcher::StartAll() {
  for (Child& c : children_) {
    std::printf("launch: starting %s (%s)\n", c.spec->name.c_str(), c.spec->binary.c_str());
    std::fflush(stdout);
    c.pid = Spawn(*c.spec);
    if (!WaitRunning(c.spec->name, c.spec->start_timeout)) {
      int status = 0;
      const bool exited = waitpid(c.pid, &status, WNOHANG) == c.pid;
      if (exited) c.pid = -1;
      StopAll();
      throw std::runtime_error("process " + c.spec->name +
                               (exited ? " exited during start-up" : " sent no RUNNING heartbeat within " +
                                                                         std::to_string(c.spec->start_timeout) + " s"));
    }
  }
  std::printf("launch: %zu process(es) running on host '%s'\n", children_.size(), host_.c_str());
  std::fflush(stdout);
}

int Launcher::Supervise(double duration) {
  const double end = duration > 0 ? MonotonicSeconds() + duration : 0.0;
  double next_table = 0.0;
  while (!g_stop && (duration <= 0 || MonotonicSeconds() < end)) {
    const double now = MonotonicSeconds();
    for (Child& c : children_) {
      if (c.pid > 0) {
        int status = 0;
        if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
          c.last_exit = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                          : "signal " + std::to_string(WTERMSIG(status));
          c.pid = -1;
          if (!c.spec->restart || c.restarts >= deployment_.restart.max_restarts) {
            c.failed = true;
            std::printf("launch: %s stopped (%s); not restarted\n", c.spec->name.c_str(), c.last_exit.c_str());
          } else {
            double backoff = deployment_.restart.backoff_initial;
            for (int i = 0; i < c.restarts; ++i) backoff *= 2.0;
            backoff = std::min(backoff, deployment_.restart.backoff_max);
            c.next_restart = now + backoff;
            std::printf("launch: %s crashed (%s); restart %d in %.1f s\n", c.spec->name.c_str(), c.last_exit.c_str(),
                        c.restarts + 1, backoff);
          }
          std::fflush(stdout);
        }
      } else if (!c.failed && now >= c.next_restart) {
        ++c.restarts;
        c.pid = Spawn(*c.spec);
      }
    }
    if (show_table_ && now >= next_table) {
      PrintTable();
      next_table = now + 1.0;
    }
    usleep(50000);
  }
  int failed = 0;
  for (const Child& c : children_) failed += c.failed ? 1 : 0;
  return failed;
}

void Launcher::PrintTable() {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = MonotonicSeconds();
  std::printf("%-16s %7s %-9s %8s %8s %9s %9s %8s\n", "PROCESS", "PID", "STATE", "RATE_Hz", "OVERRUN", "REJECTED",
              "RESTARTS", "AGE_s");
  for (const Child& c : children_) {
    auto it = heartbeats_.find(c.spec->name);
    const bool have = it != heartbeats_.end();
    const char* state = c.failed ? "FAILED" : c.pid < 0 ? "restart" : !have ? "starting"
                        : now - it->second.second > 2.0 ? "STALE"
                        : it->second.first.state == heartbeat_t::STATE_DEGRADED ? "degraded"
                        : it->second.first.state == heartbeat_t::STATE_FAULT ? "FAULT" : "running";
    std::printf("%-16s %7d %-9s %8.1f %8lld %9lld %9d %8.1f\n", c.spec->name.c_str(), c.pid, state,
                have ? it->second.first.loop_rate : 0.0, have ? static_cast<long long>(it->second.first.overruns) : 0LL,
                have ? static_cast<long long>(it->second.first.rejected) : 0LL, c.restarts,
                have ? now - it->second.second : -1.0);
  }
  std::fflush(stdout);
}

void Launcher::RobotToRest() {
  bool bridge_here = false;
  for (const ProcessSpec& p : deployment_.processes) bridge_here = bridge_here || p.binary.find("robot_bridge") != std::string::npos;
  if (!bridge_here) return;
  bridge_cmd_t cmd{};
  cmd.header.utime = WallUtime();
  cmd.command = bridge_cmd_t::DISARM;
  cmd.reason = "launcher stopping";
  node_.Publish(channels::kBridgeCmd, cmd);
  const double end = MonotonicSeconds() + 3.0;
  while (MonotonicSeconds() < end) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (robot_seen_ < 0.0) break;  // no robot state on this network: nothing to wait for
      double speed = 0.0;
      for (double dq : robot_.dq) speed = std::max(speed, std::abs(dq));
      if (robot_.mode == robot_state_t::MODE_IDLE && speed < 1e-3) {
        std::printf("launch: robot at rest\n");
        return;
      }
    }
    usleep(20000);
  }
  std::printf("launch: robot not confirmed at rest within 3 s; stopping anyway\n");
}

void Launcher::StopAll() {
  RobotToRest();
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
    if (it->pid <= 0) continue;
    kill(it->pid, SIGTERM);
    const double end = MonotonicSeconds() + 3.0;
    int status = 0;
    while (waitpid(it->pid, &status, WNOHANG) != it->pid) {
      if (MonotonicSeconds() > end) {
        std::printf("launch: %s did not stop in 3 s: killed\n", it->spec->name.c_str());
        kill(it->pid, SIGKILL);
        waitpid(it->pid, &status, 0);
        break;
      }
      usleep(10000);
    }
    it->pid = -1;
  }
  std::printf("launch: all stopped\n");
  std::fflush(stdout);
}

}  // namespace femservo::tool
