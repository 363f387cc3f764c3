// TwoHostSystem: what the tests ask of the running system: tasks sent,
// waits on what robot-host and fem-host see, counts and reports for failure
// messages. Starting the hosts and observing them: two_host_system.cc.
#include "tests/harness/two_host_system.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "femservo/bridge_cmd_t.hpp"
#include "procs/runtime/clock.h"

namespace femservo::testing {
namespace {

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace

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
  TestProcess task(lan_->Exec(kRobotHost, {BinaryPath("femservo"), "task", "--lcm-url", url_, "--key-file",
                                           key_file_, "--features", std::to_string(feature), "--target", target,
                                           "--relative", "--id", std::to_string(id)}));
  const int rc = task.Wait(30.0);
  if (rc != 0) throw std::runtime_error("femservo task exited " + std::to_string(rc) + ": " + task.output());
  return id;
}

std::optional<TwoHostSystem::Status> TwoHostSystem::WaitStatus(int64_t task_id, double since, double timeout,
                                                               bool (*pred)(const control_status_t&)) {
  const double end = MonotonicSeconds() + timeout;
  size_t next = 0;
  while (true) {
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

int64_t TwoHostSystem::holds() {
  std::lock_guard<std::mutex> lock(mutex_);
  return holds_;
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
    out += "  command-timeout holds: " + std::to_string(holds_) + "\n";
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
