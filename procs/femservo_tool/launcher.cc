#include "procs/femservo_tool/launcher.h"

#include <csignal>
#include <cstdarg>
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

Launcher::Launcher(const Deployment& deployment, const std::string& host, bool show_table, const std::string& log_dir,
                   const SimTime& sim)
    : deployment_(deployment), host_(host), show_table_(show_table), sim_(sim), log_dir_(log_dir),
      console_([this](const std::string& line) { Write(line, false); }), node_(deployment.lcm_url, health_) {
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
  // A terminal or pipe that goes away (`launch | tee` with tee killed) must
  // not stop the launcher before it has brought the robot to rest: writes
  // to it fail, and are let fail.
  signal(SIGPIPE, SIG_IGN);
  std::error_code ec;
  std::filesystem::create_directories(log_dir_, ec);
  if (ec) throw std::runtime_error("cannot create the log folder " + log_dir_ + ": " + ec.message());
  log_ = std::fopen((log_dir_ + "/launch.log").c_str(), "ae");  // "e": not inherited by the children
  for (const Child& c : children_) console_.Follow(c.spec->name, LogFile(*c.spec));
  Say("launch: deployment %s, LCM %s; logs in %s/ (launch.log and one per process)\n", deployment_.name.c_str(),
      deployment_.lcm_url.c_str(), log_dir_.c_str());
  if (deployment_.unauthenticated) {
    Say("launch: UNAUTHENTICATED (deployment %s says unauthenticated: true): any process that reaches %s can arm "
        "and move the robot\n",
        deployment_.path.c_str(), deployment_.lcm_url.c_str());
  } else {
    Say("launch: commands signed with %s\n", deployment_.key_file.c_str());
  }
}

void Launcher::Write(const std::string& text, bool to_log) {
  // A dead reader of stdout (EPIPE; SIGPIPE is ignored) only stops the terminal copy.
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
  if (to_log && log_ != nullptr) {
    std::fputs(text.c_str(), log_);
    std::fflush(log_);
  }
}

void Launcher::Say(const char* format, ...) {
  char buf[2048];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  Write(buf, true);
}

std::string Launcher::LogFile(const ProcessSpec& spec) const { return log_dir_ + "/" + spec.name + ".log"; }

Launcher::~Launcher() {
  // Normally StopAll has run. If an error cut it short, the robot still goes
  // to rest first and every child gets its SIGTERM grace.
  bool running = false;
  for (const Child& c : children_) running = running || c.pid > 0;
  if (running) {
    try {
      StopAll();
    } catch (const std::exception&) {
      for (Child& c : children_) {
        if (c.pid > 0) kill(c.pid, SIGKILL);
      }
    }
  }
  node_.Stop();
  if (log_ != nullptr) std::fclose(log_);
}

int Launcher::Spawn(const ProcessSpec& spec) {
  const std::string log = LogFile(spec);
  if (FILE* f = std::fopen(log.c_str(), "a")) {
    std::fprintf(f, "=== femservo launch: starting %s at %.3f (monotonic s) ===\n", spec.name.c_str(), MonotonicSeconds());
    std::fclose(f);
  }
  if (sim_.enabled() && &spec == &deployment_.processes.front()) {
    std::vector<std::string> argv = {FindProcessBinary(spec.binary)};
    for (const std::string& arg : SimClockArgs(spec, deployment_.lcm_url, sim_)) argv.push_back(arg);
    return tool::Spawn(argv, {}, /*own_group=*/true, log);
  }
  std::vector<std::string> argv = {FindProcessBinary(spec.binary), "--name", spec.name, "--lcm-url",
                                   deployment_.lcm_url};
  if (!deployment_.image_lcm_url.empty()) argv.insert(argv.end(), {"--image-lcm-url", deployment_.image_lcm_url});
  if (sim_.enabled()) argv.push_back("--sim-clock");
  if (!spec.config.empty()) argv.insert(argv.end(), {"--config", spec.config});
  // Every process takes these; the controller and robot_bridge use them.
  if (deployment_.unauthenticated) argv.push_back("--unauthenticated");
  else if (!deployment_.key_file.empty()) argv.insert(argv.end(), {"--key-file", deployment_.key_file});
  argv.insert(argv.end(), spec.args.begin(), spec.args.end());
  return tool::Spawn(argv, {}, /*own_group=*/true, log);
}

std::string Launcher::WaitRunning(Child& c, double timeout) {
  const std::string& name = c.spec->name;
  const double start = MonotonicSeconds();
  while (MonotonicSeconds() - start < timeout && !g_stop) {
    console_.Poll(MonotonicSeconds());
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = heartbeats_.find(name);
      if (it != heartbeats_.end() && it->second.second >= start &&
          (it->second.first.state == heartbeat_t::STATE_RUNNING || it->second.first.state == heartbeat_t::STATE_DEGRADED)) {
        return "";
      }
    }
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.pid = -1;
      const std::string how = WIFEXITED(status) ? "exited with code " + std::to_string(WEXITSTATUS(status))
                                                : "was killed by signal " + std::to_string(WTERMSIG(status));
      return how + " during start-up; its last output (" + LogFile(*c.spec) + "):\n" + console_.Tail(name, 12);
    }
    usleep(20000);
  }
  if (g_stop) return "interrupted (Ctrl-C) during start-up";
  return "sent no RUNNING heartbeat within " + std::to_string(c.spec->start_timeout) + " s; its last output (" +
         LogFile(*c.spec) + "):\n" + console_.Tail(name, 12);
}

void Launcher::StartAll() {
  for (Child& c : children_) {
    Say("launch: starting %s (%s)\n", c.spec->name.c_str(), c.spec->binary.c_str());
    c.pid = Spawn(*c.spec);
    const std::string failed = WaitRunning(c, c.spec->start_timeout);
    if (!failed.empty()) {
      Say("launch: process %s %s%s", c.spec->name.c_str(), failed.c_str(), failed.back() == '\n' ? "" : "\n");
      StopAll();
      throw std::runtime_error("process " + c.spec->name + " did not start (its output is above and in " +
                               LogFile(*c.spec) + ")");
    }
  }
  Say("launch: %zu process(es) running on host '%s'\n", children_.size(), host_.c_str());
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
            Say("launch: %s stopped (%s); not restarted\n", c.spec->name.c_str(), c.last_exit.c_str());
          } else {
            double backoff = deployment_.restart.backoff_initial;
            for (int i = 0; i < c.restarts; ++i) backoff *= 2.0;
            backoff = std::min(backoff, deployment_.restart.backoff_max);
            c.next_restart = now + backoff;
            Say("launch: %s crashed (%s); restart %d in %.1f s\n", c.spec->name.c_str(), c.last_exit.c_str(),
                        c.restarts + 1, backoff);
          }
        }
      } else if (!c.failed && now >= c.next_restart) {
        ++c.restarts;
        try {
          c.pid = Spawn(*c.spec);
        } catch (const std::exception& e) {  // its log cannot be opened, fork failed, ...
          c.failed = true;
          Say("launch: cannot restart %s: %s; not restarted\n", c.spec->name.c_str(), e.what());
        }
      }
    }
    console_.Poll(now);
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
  std::printf("%-16s %7s %-9s %8s %8s %9s %9s %8s  %s\n", "PROCESS", "PID", "STATE", "RATE_Hz", "OVERRUN", "REJECTED",
              "RESTARTS", "AGE_s", "DETAIL");
  for (const Child& c : children_) {
    auto it = heartbeats_.find(c.spec->name);
    const bool have = it != heartbeats_.end();
    const char* state = c.failed ? "FAILED" : c.pid < 0 ? "restart" : !have ? "starting"
                        : now - it->second.second > 2.0 ? "STALE"
                        : it->second.first.state == heartbeat_t::STATE_DEGRADED ? "degraded"
                        : it->second.first.state == heartbeat_t::STATE_FAULT ? "FAULT" : "running";
    std::string detail = have ? it->second.first.detail : c.last_exit;
    if (detail.size() > 100) detail = detail.substr(0, 97) + "...";
    std::printf("%-16s %7d %-9s %8.1f %8lld %9lld %9d %8.1f  %s\n", c.spec->name.c_str(), c.pid, state,
                have ? it->second.first.loop_rate : 0.0, have ? static_cast<long long>(it->second.first.overruns) : 0LL,
                have ? static_cast<long long>(it->second.first.rejected) : 0LL, c.restarts,
                have ? now - it->second.second : -1.0, detail.c_str());
  }
  std::fflush(stdout);
}

void Launcher::RobotToRest() {
  // Only a bridge this launcher runs is its to bring to rest.
  bool bridge_running = false;
  for (const Child& c : children_) {
    bridge_running = bridge_running || (c.pid > 0 && c.spec->binary.find("robot_bridge") != std::string::npos);
  }
  if (!bridge_running) return;
  bridge_cmd_t cmd{};
  cmd.header.utime = WallUtime();
  cmd.command = bridge_cmd_t::DISARM;
  cmd.reason = "launcher stopping";
  node_.Publish(channels::kBridgeCmd, cmd);
  const double end = MonotonicSeconds() + 3.0;
  while (MonotonicSeconds() < end) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      double speed = 0.0;
      for (double dq : robot_.dq) speed = std::max(speed, std::abs(dq));
      if (robot_seen_ >= 0.0 && robot_.mode == robot_state_t::MODE_IDLE && speed < 1e-3) {
        Say("launch: robot at rest\n");
        return;
      }
    }
    usleep(20000);
  }
  Say("launch: robot not confirmed at rest within 3 s; stopping anyway\n");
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
        Say("launch: %s did not stop in 3 s: killed\n", it->spec->name.c_str());
        kill(it->pid, SIGKILL);
        waitpid(it->pid, &status, 0);
        break;
      }
      usleep(10000);
    }
    Say("launch: %s stopped (%s)\n", it->spec->name.c_str(),
                WIFEXITED(status) ? ("exit " + std::to_string(WEXITSTATUS(status))).c_str()
                                  : ("signal " + std::to_string(WTERMSIG(status))).c_str());
    it->pid = -1;
  }
  console_.Poll(MonotonicSeconds());
  Say("launch: all stopped\n");
}

}  // namespace femservo::tool
