#include "tests/harness/two_host_system.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "procs/runtime/clock.h"

namespace femservo::testing {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The URL with ttl=1: the test's own port, crossing the LAN's one hop.
std::string LanUrl() {
  std::string url = UniqueLcmUrl();
  const size_t ttl = url.find("ttl=0");
  if (ttl == std::string::npos) throw std::runtime_error("UniqueLcmUrl has no ttl=0: " + url);
  return url.replace(ttl, 5, "ttl=1");
}

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

/// When a message reached this host, on the monotonic clock: LCM stamps its
/// receipt (wall clock) as it reads the socket, so this is free of the
/// queueing before the handler runs, which on a loaded host is 0.1-0.2 s.
double Receipt(const RxInfo& rx) {
  const double queued = 1e-6 * static_cast<double>(WallUtime() - rx.recv_utime);
  return rx.recv_mono - std::clamp(queued, 0.0, 5.0);
}

}  // namespace

TwoHostSystem::TwoHostSystem(const Options& options) : root_(FEMSERVO_SOURCE_DIR), url_(LanUrl()) {
  lan_ = std::make_unique<NamespaceLan>(std::vector<std::string>{kFemHost, kRobotHost});
  limits_ = std::make_unique<LimitWatch>(root_ + "/config/robot_bridge.yaml");
  key_file_ = dir_.File("command.key");
  {
    TestProcess keygen({BinaryPath("femservo"), "keygen", key_file_});
    if (keygen.Wait(20.0) != 0) throw std::runtime_error("femservo keygen failed: " + keygen.output());
  }
  const std::string deployment = WriteDeployment(options);
  ObserveRobotHost();
  if (options.relays) {
    StartFemHostBehindRelays(options);
  } else {
    ObserveFemHost(url_);
    processes_.emplace_back("launch fem-host", std::make_unique<TestProcess>(lan_->Exec(
        kFemHost, {BinaryPath("femservo"), "launch", deployment, "--host", kFemHost, "--quiet"})));
  }
  processes_.emplace_back("launch robot-host", std::make_unique<TestProcess>(lan_->Exec(
      kRobotHost, {BinaryPath("femservo"), "launch", deployment, "--host", kRobotHost, "--quiet"})));
}

TwoHostSystem::~TwoHostSystem() {
  // The robot host first: its launcher brings the robot to rest, then stops the rest.
  for (auto it = processes_.rbegin(); it != processes_.rend(); ++it) it->second->Stop(15.0);
  robot_node_.reset();
  fem_node_.reset();
}

std::string TwoHostSystem::ConfigCopy(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = ReadFile(root_ + "/config/" + name);
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("config/" + name + " has no '" + from + "' any more");
  text.replace(at, from.size(), to);
  const std::string path = dir_.File(name);
  std::ofstream(path) << text;
  return path;
}

std::string TwoHostSystem::WriteDeployment(const Options& options) {
  bridge_config_ = root_ + "/config/robot_bridge.yaml";
  std::string controller_config = root_ + "/config/controller.yaml";
  if (options.command_timeout > 0.0) {
    const std::string t = std::to_string(options.command_timeout);
    bridge_config_ = ConfigCopy("robot_bridge.yaml", "commands: {timeout: 0.05,", "commands: {timeout: " + t + ",");
    controller_config = ConfigCopy("controller.yaml", "command_timeout: 0.1 ", "command_timeout: " + t + " ");
  }
  // The shipped file, with this test's URL and key, and its configs made absolute.
  std::istringstream shipped(ReadFile(root_ + "/deploy/sim-two-hosts.yaml"));
  std::ostringstream out;
  bool url_set = false, key_set = false;
  int copies_used = 0;
  for (std::string line; std::getline(shipped, line);) {
    if (line.rfind("lcm_url:", 0) == 0) {
      line = "lcm_url: \"" + url_ + "\"";
      url_set = true;
    } else if (line.rfind("key_file:", 0) == 0) {
      line = "key_file: " + key_file_;
      key_set = true;
    }
    for (size_t p; (p = line.find("../config/")) != std::string::npos;) line.replace(p, 10, root_ + "/config/");
    for (const auto& [shipped, used] : {std::pair<std::string, std::string>{root_ + "/config/robot_bridge.yaml", bridge_config_},
                                        {root_ + "/config/controller.yaml", controller_config}}) {
      const size_t p = line.find(shipped + ",");
      if (p != std::string::npos && shipped != used) {
        line.replace(p, shipped.size(), used);
        ++copies_used;
      }
    }
    const size_t name = line.find("{name: ");
    if (name != std::string::npos) names_.push_back(line.substr(name + 7, line.find(',', name) - name - 7));
    out << line << "\n";
  }
  if (!url_set || !key_set) throw std::runtime_error("deploy/sim-two-hosts.yaml lost its lcm_url or key_file line");
  if (options.command_timeout > 0.0 && copies_used != 2) {
    throw std::runtime_error("deploy/sim-two-hosts.yaml: robot_bridge's or controller's config line not found");
  }
  const std::string path = dir_.File("sim-two-hosts.yaml");
  std::ofstream(path) << out.str();
  return path;
}

void TwoHostSystem::StartFemHostBehindRelays(const Options& options) {
  std::string fem_url = UniqueLcmUrl();  // ttl=0: stays on fem-host
  ObserveFemHost(fem_url);
  auto relay = [&](const std::string& name, const std::string& channels, const std::string& out_url, int seed) {
    const std::string cfg = dir_.File(name + ".yaml");
    std::ofstream(cfg) << "channels: [" << channels << "]\noutput_url: \"" << out_url << "\"\n"
                       << "drop_probability: " << options.drop_probability << "\ndelay: " << options.delay
                       << "\nseed: " << seed << "\n";
    return cfg;
  };
  // Into fem-host: what fem_server reads. Out: what it publishes, and its
  // HEARTBEAT (not relayed inwards, so no heartbeat loops between the two).
  const std::string in_cfg = relay("relay_in", "ROBOT_STATE, OBJECT_CLOUD", fem_url, 1);
  const std::string out_cfg = relay("relay_out", "DEFORMATION_MODEL, FEM_STATE, HEARTBEAT", url_, 2);
  processes_.emplace_back("relay_in", std::make_unique<TestProcess>(lan_->Exec(
      kFemHost, {BinaryPath("femservo_relay"), "--name", "relay_in", "--config", in_cfg, "--lcm-url", url_})));
  processes_.emplace_back("relay_out", std::make_unique<TestProcess>(lan_->Exec(
      kFemHost, {BinaryPath("femservo_relay"), "--name", "relay_out", "--config", out_cfg, "--lcm-url", fem_url})));
  processes_.emplace_back("fem_server", std::make_unique<TestProcess>(lan_->Exec(
      kFemHost, {BinaryPath("femservo_fem_server"), "--name", "fem_server", "--config",
                 root_ + "/config/fem_server.yaml", "--lcm-url", fem_url, "--key-file", key_file_})));
  names_.push_back("relay_in");
  names_.push_back("relay_out");
}

void TwoHostSystem::ObserveRobotHost() {
  NamespaceLan::Enter inside(*lan_, kRobotHost);
  robot_node_ = std::make_unique<TestNode>(url_);
  LcmNode& node = robot_node_->node;
  node.Subscribe<robot_state_t>("ROBOT_STATE", [this](const robot_state_t& s, const RxInfo& rx) {
    limits_->Check(s);
    double dq = 0.0, dq_cmd = 0.0;
    for (int i = 0; i < 7; ++i) {
      dq = std::max(dq, std::abs(s.dq[i]));
      dq_cmd = std::max(dq_cmd, std::abs(s.dq_cmd[i]));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (motion_.empty() || motion_.back().mode != s.mode) {
      char line[300];
      std::snprintf(line, sizeof(line), "  t=%.3f mode %d fault '%s'\n", Receipt(rx), s.mode, s.fault.c_str());
      mode_changes_.push_back(line);
    }
    motion_.push_back({Receipt(rx), dq, dq_cmd, s.mode});
    if (last_fault_ != s.fault) last_fault_ = s.fault;
  });
  node.Subscribe<control_status_t>("CONTROL_STATUS", [this](const control_status_t& s, const RxInfo& rx) {
    control_status_t brief = s;
    brief.n3 = 0;
    brief.error.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    statuses_.push_back({Receipt(rx), brief});
    arrivals_["CONTROL_STATUS"].push_back({Receipt(rx), s.header.seq, 0});
  });
  node.Subscribe<deformation_model_t>("DEFORMATION_MODEL", [this](const deformation_model_t& m, const RxInfo& rx) {
    std::lock_guard<std::mutex> lock(mutex_);
    arrivals_["DEFORMATION_MODEL"].push_back({Receipt(rx), m.header.seq, m.status});
  });
  node.Subscribe<heartbeat_t>("HEARTBEAT", [this](const heartbeat_t& h, const RxInfo& rx) {
    std::lock_guard<std::mutex> lock(mutex_);
    Liveness& l = heartbeats_[h.name];
    if (l.first_pid == 0) l.first_pid = h.pid;
    l.last = h;
    l.t = rx.recv_mono;
  });
  node.Start();
}

void TwoHostSystem::ObserveFemHost(const std::string& url) {
  NamespaceLan::Enter inside(*lan_, kFemHost);
  fem_node_ = std::make_unique<TestNode>(url);
  LcmNode& node = fem_node_->node;
  // Only the header matters; the checked subscription still validates the whole message.
  node.Subscribe<robot_state_t>("ROBOT_STATE", [this](const robot_state_t& s, const RxInfo& rx) {
    std::lock_guard<std::mutex> lock(mutex_);
    arrivals_["ROBOT_STATE"].push_back({Receipt(rx), s.header.seq, 0});
  });
  node.Subscribe<point_cloud_t>("OBJECT_CLOUD", [this](const point_cloud_t& c, const RxInfo& rx) {
    std::lock_guard<std::mutex> lock(mutex_);
    arrivals_["OBJECT_CLOUD"].push_back({Receipt(rx), c.header.seq, 0});
  });
  node.Start();
}

std::string TwoHostSystem::WaitReady(double timeout) {
  const double end = MonotonicSeconds() + timeout;
  std::string missing;
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool armed = !motion_.empty() && (motion_.back().mode == robot_state_t::MODE_ARMED ||
                                              motion_.back().mode == robot_state_t::MODE_RUNNING);
      const std::vector<Arrival>& models = arrivals_["DEFORMATION_MODEL"];
      const bool tracked = !models.empty() && models.back().status == deformation_model_t::STATUS_TRACKED &&
                           MonotonicSeconds() - models.back().t < 1.0;
      const bool status = !statuses_.empty() && MonotonicSeconds() - statuses_.back().t < 1.0;
      missing = std::string(armed ? "" : " bridge armed (ROBOT_STATE)") + (tracked ? "" : " a tracked DEFORMATION_MODEL") +
                (status ? "" : " CONTROL_STATUS");
    }
    if (missing.empty()) return "";
    if (MonotonicSeconds() > end) return "robot-host did not see:" + missing;
    Sleep(0.1);
  }
}

int64_t TwoHostSystem::SendRelativeTask(int feature, double dx, double dy, double dz) {
  static int64_t next_id = 0;
  const int64_t id = WallUtime() / 1000 + (++next_id);
  char target[96];
  std::snprintf(target, sizeof(target), "%.6f,%.6f,%.6f", dx, dy, dz);
  TestProcess task(lan_->Exec(kRobotHost, {BinaryPath("femservo"), "task", "--lcm-url", url_, "--features",
                                           std::to_string(feature), "--target", target, "--relative", "--id",
                                           std::to_string(id)}));
  const int rc = task.Wait(30.0);
  if (rc != 0) throw std::runtime_error("femservo task exited " + std::to_string(rc) + ": " + task.output());
  return id;
}

std::optional<TwoHostSystem::Status> TwoHostSystem::WaitStatus(int64_t task_id, double since, double timeout,
                                                               bool (*pred)(const control_status_t&)) {
  const double end = MonotonicSeconds() + timeout;
  size_t next = 0;
  while (true) {
    RearmAfterLocalTimeout();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (; next < statuses_.size(); ++next) {
        const Status& s = statuses_[next];
        if (s.t >= since && s.msg.task_id == task_id && pred(s.msg)) return s;
      }
    }
    if (MonotonicSeconds() > end) return std::nullopt;
    Sleep(0.02);
  }
}

void TwoHostSystem::RearmAfterLocalTimeout() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = MonotonicSeconds();
    if (motion_.empty() || motion_.back().mode != robot_state_t::MODE_FAULT || last_fault_ != "command timeout" ||
        now - last_rearm_ < 1.0) {
      return;
    }
    last_rearm_ = now;
    char line[120];
    std::snprintf(line, sizeof(line), "t=%.3f re-armed after '%s'", now, last_fault_.c_str());
    rearms_.push_back(line);
  }
  bridge_cmd_t arm{};
  arm.header.utime = WallUtime();
  arm.command = bridge_cmd_t::ARM;
  arm.controller = "controller";
  robot_node_->node.Publish("BRIDGE_CMD", arm);
}

std::vector<std::string> TwoHostSystem::rearms() {
  std::lock_guard<std::mutex> lock(mutex_);
  return rearms_;
}

std::optional<TwoHostSystem::Arrival> TwoHostSystem::WaitModel(double since, int8_t status, double timeout) {
  const double end = MonotonicSeconds() + timeout;
  size_t next = 0;
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::vector<Arrival>& models = arrivals_["DEFORMATION_MODEL"];
      for (; next < models.size(); ++next) {
        if (models[next].t >= since && models[next].status == status) return models[next];
      }
    }
    if (MonotonicSeconds() > end) return std::nullopt;
    Sleep(0.02);
  }
}

std::optional<double> TwoHostSystem::WaitRest(double since, double eps, double hold, double timeout) {
  const double end = MonotonicSeconds() + timeout;
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The start of the last stretch of rest, if it began after `since` and has lasted `hold`.
      double rest_from = -1.0;
      for (auto it = motion_.rbegin(); it != motion_.rend() && it->t >= since; ++it) {
        if (it->dq_max >= eps || it->dq_cmd_max >= eps) break;
        rest_from = it->t;
      }
      if (rest_from >= 0.0 && !motion_.empty() && motion_.back().t - rest_from >= hold) return rest_from;
    }
    if (MonotonicSeconds() > end) return std::nullopt;
    Sleep(0.02);
  }
}

std::optional<double> TwoHostSystem::WaitMotion(double since, double eps, double timeout) {
  const double end = MonotonicSeconds() + timeout;
  size_t next = 0;
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (; next < motion_.size(); ++next) {
        if (motion_[next].t >= since && motion_[next].dq_cmd_max > eps) return motion_[next].t;
      }
    }
    if (MonotonicSeconds() > end) return std::nullopt;
    Sleep(0.01);
  }
}

std::string TwoHostSystem::TaskHistory(int64_t task_id, double since) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, int> reasons;
  std::map<int, int> states;
  double last_t = -1.0, last_error = -1.0, min_recent = 1e9;
  for (const Status& s : statuses_) {
    if (s.t < since || s.msg.task_id != task_id) continue;
    ++reasons[s.msg.reason.empty() ? "(none)" : s.msg.reason];
    ++states[s.msg.state];
    last_t = s.t;
    last_error = s.msg.max_feature_error;
  }
  for (const Status& s : statuses_) {
    if (s.msg.task_id == task_id && s.t >= last_t - 5.0) min_recent = std::min(min_recent, s.msg.max_feature_error);
  }
  if (last_t < 0) return "task " + std::to_string(task_id) + ": no CONTROL_STATUS\n";
  char line[200];
  std::snprintf(line, sizeof(line), "task %lld: last error %.2f mm, smallest over its last 5 s %.2f mm; states",
                static_cast<long long>(task_id), 1e3 * last_error, 1e3 * min_recent);
  std::string out = line;
  for (const auto& [state, n] : states) out += " " + std::to_string(state) + " x" + std::to_string(n);
  out += "; reasons";
  for (const auto& [reason, n] : reasons) out += " '" + reason + "' x" + std::to_string(n);
  return out + "\n";
}

std::string TwoHostSystem::StopReason() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!last_fault_.empty()) return "bridge: " + last_fault_;
  if (!statuses_.empty() && !statuses_.back().msg.reason.empty()) return "controller: " + statuses_.back().msg.reason;
  return "";
}

bool TwoHostSystem::WaitMovingNow(double eps, double timeout) {
  const double end = MonotonicSeconds() + timeout;
  while (true) {
    RearmAfterLocalTimeout();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!motion_.empty() && motion_.back().mode == robot_state_t::MODE_RUNNING && motion_.back().dq_cmd_max > eps) {
        return true;
      }
    }
    if (MonotonicSeconds() > end) return false;
    Sleep(0.005);
  }
}

double TwoHostSystem::SpeedBefore(double t) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = motion_.rbegin(); it != motion_.rend(); ++it) {
    if (it->t < t) return it->dq_cmd_max;
  }
  return 0.0;
}

std::map<std::string, TwoHostSystem::Liveness> TwoHostSystem::heartbeats() {
  std::lock_guard<std::mutex> lock(mutex_);
  return heartbeats_;
}

std::string TwoHostSystem::CheckAlive(double max_age) {
  const std::map<std::string, Liveness> all = heartbeats();
  const double now = MonotonicSeconds();
  std::string problems;
  for (const std::string& name : names_) {
    auto it = all.find(name);
    if (it == all.end()) {
      problems += " " + name + ": no HEARTBEAT;";
    } else if (now - it->second.t > max_age) {
      problems += " " + name + ": last HEARTBEAT " + std::to_string(now - it->second.t) + " s ago;";
    } else if (it->second.last.pid != it->second.first_pid) {
      problems += " " + name + ": restarted (pid " + std::to_string(it->second.first_pid) + " -> " +
                  std::to_string(it->second.last.pid) + ");";
    }
  }
  return problems;
}

TwoHostSystem::Count TwoHostSystem::Arrivals(const std::string& channel, double from, double to) {
  std::lock_guard<std::mutex> lock(mutex_);
  Count c;
  int64_t lo = 0, hi = -1;
  for (const Arrival& a : arrivals_[channel]) {
    if (a.t < from || a.t > to) continue;
    if (c.received == 0) lo = hi = a.seq;
    lo = std::min(lo, a.seq);
    hi = std::max(hi, a.seq);
    ++c.received;
  }
  c.lost = c.received == 0 ? 0 : std::max<int64_t>(0, (hi - lo + 1) - c.received);
  return c;
}

std::string TwoHostSystem::Outputs() {
  std::string out = "robot-host saw, last:\n";
  char line[400];
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = MonotonicSeconds();
    if (!statuses_.empty()) {
      const control_status_t& c = statuses_.back().msg;
      std::snprintf(line, sizeof(line), "  CONTROL_STATUS %.2f s ago: task %lld step %d state %d reason '%s' error %.2f mm\n",
                    now - statuses_.back().t, static_cast<long long>(c.task_id), c.step, c.state, c.reason.c_str(),
                    1e3 * c.max_feature_error);
      out += line;
    }
    const std::vector<Arrival>& models = arrivals_["DEFORMATION_MODEL"];
    if (!models.empty()) {
      std::snprintf(line, sizeof(line), "  DEFORMATION_MODEL %.2f s ago: status %d\n", now - models.back().t,
                    models.back().status);
      out += line;
    }
    if (!motion_.empty()) {
      std::snprintf(line, sizeof(line), "  ROBOT_STATE %.2f s ago: mode %d, |dq_cmd| %.4f rad/s\n", now - motion_.back().t,
                    motion_.back().mode, motion_.back().dq_cmd_max);
      out += line;
    }
    std::snprintf(line, sizeof(line), "  (now t=%.3f) the bridge's mode changes:\n", now);
    out += line;
    for (const std::string& m : mode_changes_) out += "  " + m;
    for (const std::string& r : rearms_) out += "    " + r + "\n";
    for (const auto& [name, l] : heartbeats_) {
      std::snprintf(line, sizeof(line), "  HEARTBEAT %s %.2f s ago: pid %d state %d '%s' rejected %lld dropped %lld\n",
                    name.c_str(), now - l.t, l.last.pid, l.last.state, l.last.detail.c_str(),
                    static_cast<long long>(l.last.rejected), static_cast<long long>(l.last.dropped));
      out += line;
    }
  }
  for (const auto& [name, p] : processes_) {
    const std::string text = p->output();
    out += "--- " + name + "\n" + (text.size() > 4000 ? "..." + text.substr(text.size() - 4000) : text);
  }
  return out;
}

}  // namespace femservo::testing
