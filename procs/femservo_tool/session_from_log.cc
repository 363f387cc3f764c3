#include "procs/femservo_tool/session_from_log.h"

#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <lcm/lcm-cpp.hpp>

#include "femservo/control_status_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/wire_schema.h"

namespace femservo::tool {
namespace {

/// Wire check then decode; false for a message to count as rejected.
template <class Msg>
bool Decode(const lcm::LogEvent& ev, Msg* msg) {
  const wire::TypeSchema* schema = wire::FindTypeByFingerprint(static_cast<uint64_t>(Msg::getHash()));
  if (schema == nullptr || wire::CheckEncoded(*schema, ev.data, static_cast<size_t>(ev.datalen))) return false;
  return msg->decode(ev.data, 0, ev.datalen) == ev.datalen;
}

struct TaskInfo {
  std::vector<int> ids;
  std::vector<Eigen::Vector3d> targets_C;  // step-major, feature-minor
};

struct Reader {
  std::map<int64_t, TaskInfo> tasks;
  std::vector<std::pair<int64_t, feature_points_t>> features;  // by log time
  std::set<std::string> channels;
  int64_t rejected = 0;
  int64_t events = 0;
  bool numbered_by_position = false;
  std::optional<int64_t> t0_utime;
  int64_t first_log_utime = 0, last_log_utime = 0;
  plots::Session s;

  void OnTask(const task_t& m) {
    if (m.action != task_t::ACTION_START) return;
    const int F = m.n_features;
    if (F <= 0 || m.n_targets != 3 * F * m.n_steps) return;
    TaskInfo info;
    info.ids.assign(m.feature_ids.begin(), m.feature_ids.end());
    for (int k = 0; k < F * m.n_steps; ++k) {
      info.targets_C.emplace_back(m.targets_C[3 * k], m.targets_C[3 * k + 1], m.targets_C[3 * k + 2]);
    }
    tasks[m.task_id] = info;
  }

  void OnStatus(int64_t log_utime, const control_status_t& m) {
    if (m.n3 <= 0 || m.n3 % 3 != 0) return;
    const int F = m.n3 / 3;
    auto task = tasks.find(m.task_id);
    const bool known = task != tasks.end() && static_cast<int>(task->second.ids.size()) == F;
    if (!known) numbered_by_position = true;
    if (!t0_utime) t0_utime = m.header.utime, first_log_utime = log_utime;
    last_log_utime = log_utime;
    const double t = 1e-6 * static_cast<double>(m.header.utime - *t0_utime);
    for (int f = 0; f < F; ++f) {
      const int id = known ? task->second.ids[static_cast<size_t>(f)] : f;
      if (std::find(s.feature_ids.begin(), s.feature_ids.end(), id) == s.feature_ids.end()) s.feature_ids.push_back(id);
      plots::ErrorSample e;
      e.t = t;
      e.log_utime = log_utime;
      e.task_id = m.task_id;
      e.feature_id = id;
      e.e_C = Eigen::Vector3d(m.error[3 * f], m.error[3 * f + 1], m.error[3 * f + 2]);
      s.errors.push_back(e);
    }
    plots::TwistSample tw;
    tw.t = t;
    tw.log_utime = log_utime;
    for (int k = 0; k < 6; ++k) tw.V_G_C(k) = m.V_G_C[k];
    s.twists.push_back(tw);
  }

  /// Trajectories: measured positions while tasks ran; every task's targets.
  void BuildTrajectories() {
    for (int id : s.feature_ids) {
      plots::Trajectory tr;
      tr.feature_id = id;
      for (const auto& [log_utime, m] : features) {
        if (log_utime < first_log_utime || log_utime > last_log_utime) continue;
        for (int i = 0; i < m.n; ++i) {
          if (m.ids[static_cast<size_t>(i)] != id || !m.valid[static_cast<size_t>(i)]) continue;
          tr.p_C.emplace_back(m.p_C[3 * i], m.p_C[3 * i + 1], m.p_C[3 * i + 2]);
        }
      }
      if (!numbered_by_position) {
        for (const auto& [task_id, info] : tasks) {
          for (size_t k = 0; k < info.targets_C.size(); ++k) {
            if (info.ids[k % info.ids.size()] != id) continue;
            if (std::find(tr.targets_C.begin(), tr.targets_C.end(), info.targets_C[k]) == tr.targets_C.end())
              tr.targets_C.push_back(info.targets_C[k]);
          }
        }
      }
      s.trajectories.push_back(tr);
    }
  }
};

std::string Join(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

plots::Session ReadSessionFromLog(const std::string& path, std::vector<std::string>* notes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw PlotInputError("no such log file: " + path);
  if (std::filesystem::file_size(path, ec) == 0) throw PlotInputError(path + " is empty: no messages to plot");
  lcm::LogFile log(path, "r");
  if (!log.good()) throw PlotInputError("cannot read " + path + " as an LCM log");
  Reader r;
  for (const lcm::LogEvent* ev = log.readNextEvent(); ev != nullptr; ev = log.readNextEvent()) {
    ++r.events;
    r.channels.insert(ev->channel);
    if (ev->channel == channels::kTask) {
      task_t m;
      if (!Decode(*ev, &m)) ++r.rejected;
      else r.OnTask(m);
    } else if (ev->channel == channels::kControlStatus) {
      control_status_t m;
      if (!Decode(*ev, &m)) ++r.rejected;
      else r.OnStatus(ev->timestamp, m);
    } else if (ev->channel == channels::kFeaturePoints) {
      feature_points_t m;
      if (!Decode(*ev, &m) || m.n < 0 || m.n3 != 3 * m.n) ++r.rejected;
      else r.features.emplace_back(ev->timestamp, std::move(m));
    }
  }
  if (r.events == 0) throw PlotInputError(path + " holds no LCM messages (not an LCM log, or empty)");
  if (r.s.errors.empty()) {
    throw PlotInputError(path + " has no CONTROL_STATUS of a running task (n3 > 0), nothing to plot; channels in it: " +
                         Join(r.channels));
  }
  r.BuildTrajectories();
  r.s.title = std::filesystem::path(path).filename().string();
  r.s.positions_from = "measured (FEATURE_POINTS)";
  notes->push_back(std::to_string(r.events) + " messages; " + std::to_string(r.s.twists.size()) +
                   " CONTROL_STATUS of a running task, " + std::to_string(r.tasks.size()) + " TASK start(s)");
  if (r.rejected > 0) notes->push_back(std::to_string(r.rejected) + " messages rejected (malformed), not plotted");
  if (r.numbered_by_position) {
    notes->push_back("a task's TASK is not in the log: its features are numbered by position (0, 1, ...), no targets");
  }
  return r.s;
}

}  // namespace femservo::tool
