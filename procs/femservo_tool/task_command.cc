// femservo task: send a TASK (targets of the feature points) and follow it.
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>

#include "femservo/control_status_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/heartbeat_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/femservo_tool/commands.h"
#include "procs/femservo_tool/operator_key.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/config.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/message_auth.h"

namespace femservo::tool {
namespace {

std::vector<double> ParseNumbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    size_t used = 0;
    const double v = std::stod(item, &used);
    if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument("not a number: '" + item + "'");
    out.push_back(v);
  }
  return out;
}

const char* StateName(int8_t s) {
  switch (s) {
    case control_status_t::STATE_IDLE: return "idle";
    case control_status_t::STATE_RUNNING: return "running";
    case control_status_t::STATE_CONVERGED: return "step reached";
    case control_status_t::STATE_DONE: return "done";
    case control_status_t::STATE_STOPPED: return "stopped";
    default: return "?";
  }
}

struct TaskArgs {
  std::string url;
  std::vector<int> features;
  std::vector<std::string> targets;  // one "x,y,z[,x,y,z...]" per step, m, in C
  bool relative = false;             // targets are offsets from the features' measured positions
  double tolerance = 0.002;
  double hold = 0.5;
  double timeout = 0.0;
  int64_t id = 0;
  bool stop = false;
  double wait = 0.0;
  std::string controller = "controller";  // HEARTBEAT name of the controller that runs the task
  bool resend = true;                     // re-send the task to a restarted controller while waiting
  std::string key_file;                   // command key ("" = $FEMSERVO_KEY_FILE, else the host key)
};

// The steps of `t` from `first` on (same id, fresh stamp): what a restarted
// controller, which lost the task, is sent again.
task_t RemainingSteps(const task_t& t, int first) {
  task_t r = t;
  r.header.utime = WallUtime();
  const size_t per_step = 3 * static_cast<size_t>(t.n_features);
  r.targets_C.assign(t.targets_C.begin() + static_cast<long>(per_step * static_cast<size_t>(first)), t.targets_C.end());
  r.n_steps = t.n_steps - first;
  r.n_targets = static_cast<int32_t>(r.targets_C.size());
  return r;
}

int Run(const TaskArgs& a) {
  std::optional<CommandKey> key;
  if (!a.stop) {
    try {
      key = LoadOperatorKey(a.key_file, "task");
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "femservo task: %s\n", e.what());
      return 2;
    }
  }
  // Signed with a fresh stamp each time it is sent (the controller refuses a stale or replayed TASK).
  auto sign = [&key](task_t* m) {
    m->header.utime = WallUtime();
    m->mac_size = 0;
    m->mac.clear();
    if (key) SignMessage(*key, m);
  };
  task_t t{};  // stamped and signed by sign() as it is sent
  t.header.frame = "C";
  t.task_id = a.id != 0 ? a.id : WallUtime() / 1000;
  if (a.stop) {
    t.action = task_t::ACTION_STOP;
  } else {
    t.action = task_t::ACTION_START;
    if (a.features.empty() || a.targets.empty()) {
      std::fprintf(stderr, "femservo task: give --features and at least one --target (or --stop)\n");
      return 2;
    }
    t.n_features = static_cast<int32_t>(a.features.size());
    t.feature_ids = a.features;
    for (const std::string& step : a.targets) {
      const std::vector<double> v = ParseNumbers(step);
      if (v.size() != 3 * a.features.size()) {
        std::fprintf(stderr, "femservo task: target '%s' has %zu numbers, need 3 per feature (%zu)\n", step.c_str(),
                     v.size(), 3 * a.features.size());
        return 2;
      }
      t.targets_C.insert(t.targets_C.end(), v.begin(), v.end());
    }
    t.n_steps = static_cast<int32_t>(a.targets.size());
    t.n_targets = static_cast<int32_t>(t.targets_C.size());
    t.tolerance = a.tolerance;
    t.hold = a.hold;
    t.timeout = a.timeout;
  }
  // What the receive thread writes, declared before the node so that the
  // node (and its thread) goes first when Run returns.
  std::mutex mutex;
  control_status_t last{};
  bool seen = false;
  feature_points_t features{};
  bool have_features = false;
  bool lost = false;
  std::string instance;
  robot_state_t robot{};
  bool have_robot = false;
  ProcessHealth health;
  LcmNode node(a.url, health);
  // A fault of the bridge ends the task (the controller drops it too): say so at once.
  node.Subscribe<robot_state_t>(channels::kRobotState, [&](const robot_state_t& m, const RxInfo&) {
    if (m.header.seq % 50 != 0 && m.mode != robot_state_t::MODE_FAULT) return;  // 20 Hz is plenty
    std::lock_guard<std::mutex> lock(mutex);
    robot = m;
    have_robot = true;
  });
  if (a.relative && !a.stop) {
    node.Subscribe<feature_points_t>(channels::kFeaturePoints, [&](const feature_points_t& m, const RxInfo&) {
      std::lock_guard<std::mutex> lock(mutex);
      features = m;
      have_features = true;
    });
  }
  // A controller that ran our task and now reports no task at all (id -1: it
  // never received one) is a new instance that lost it.
  node.Subscribe<control_status_t>(channels::kControlStatus, [&](const control_status_t& s, const RxInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    if (s.task_id == -1 && seen) lost = true;
    if (s.task_id != t.task_id) return;
    last = s;
    seen = true;
  });
  // The controller's instance (host, pid): a new one has lost the task (it
  // keeps none across a restart), so while we wait we send it the rest again.
  node.Subscribe<heartbeat_t>(channels::kHeartbeat, [&](const heartbeat_t& h, const RxInfo&) {
    if (h.name != a.controller || h.state == heartbeat_t::STATE_STOPPING) return;
    const std::string id = h.host + ":" + std::to_string(h.pid);
    std::lock_guard<std::mutex> lock(mutex);
    if (!instance.empty() && id != instance) lost = true;
    instance = id;
  });
  node.Start();
  if (a.relative && !a.stop) {
    // Offsets from where the features are now: wait for FEATURE_POINTS.
    const double give_up = MonotonicSeconds() + 5.0;
    StopToken waiter;
    while (MonotonicSeconds() < give_up) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (have_features) break;
      }
      waiter.SleepFor(0.05);
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (!have_features) {
      std::fprintf(stderr, "femservo task: --relative needs FEATURE_POINTS: none within 5 s\n");
      return 1;
    }
    for (size_t k = 0; k < a.features.size(); ++k) {
      int found = -1;
      for (int j = 0; j < features.n; ++j) {
        if (features.ids[j] == a.features[k] && features.valid[j]) found = j;
      }
      if (found < 0) {
        std::fprintf(stderr, "femservo task: feature %d is not measured (invalid or absent in FEATURE_POINTS)\n",
                     a.features[k]);
        return 1;
      }
      for (int32_t step = 0; step < t.n_steps; ++step) {
        for (int i = 0; i < 3; ++i) {
          t.targets_C[static_cast<size_t>(3 * a.features.size() * step + 3 * k + i)] +=
              features.p_C[static_cast<size_t>(3 * found + i)];
        }
      }
    }
  }
  sign(&t);
  node.Publish(channels::kTask, t);
  std::printf("task %lld sent: %s\n", static_cast<long long>(t.task_id), a.stop ? "stop" : "start");
  std::fflush(stdout);
  if (a.wait <= 0.0) return 0;
  // On giving up, the task is stopped: nothing goes on that nobody follows.
  auto give_up = [&](const std::string& why) {
    if (!a.stop) {
      task_t stop = t;
      stop.action = task_t::ACTION_STOP;
      sign(&stop);
      node.Publish(channels::kTask, stop);
    }
    std::fprintf(stderr, "femservo task: %s%s\n", why.c_str(), a.stop ? "" : "; the task was stopped");
    return 1;
  };
  const double end = MonotonicSeconds() + a.wait;
  const bool resend = a.resend && !a.stop;
  int done_steps = 0;            // steps reached by earlier controller instances
  // Until a CONTROL_STATUS names the task, it is sent again every second
  // (lost on the way, or sent while no controller ran).
  double next_resend = resend ? MonotonicSeconds() + 1.0 : -1.0;  // monotonic s; < 0: nothing to send
  task_t pending = t;
  StopToken sleeper;
  const double sent_at = MonotonicSeconds();
  bool hinted = false;
  for (int tick = 0; MonotonicSeconds() < end; ++tick) {
    sleeper.SleepFor(0.1);
    std::lock_guard<std::mutex> lock(mutex);
    const double now = MonotonicSeconds();
    if (!a.stop && have_robot && robot.mode == robot_state_t::MODE_FAULT) {
      std::printf("  robot_bridge FAULT: %s\n", robot.fault.c_str());
      std::fflush(stdout);
      return give_up("task " + std::to_string(t.task_id) + " ended by a robot_bridge fault: " + robot.fault +
                     " (femservo arm clears it; then send a new task)");
    }
    if (!a.stop && !seen && !hinted && now - sent_at > 3.0) {
      hinted = true;
      std::printf("  no CONTROL_STATUS names task %lld yet: is the controller running, and does it take this "
                  "task's key (its log says why it refuses one)?\n",
                  static_cast<long long>(t.task_id));
      std::fflush(stdout);
    }
    if (lost && resend && next_resend < 0.0) {
      if (seen) done_steps += last.step;
      pending = RemainingSteps(t, done_steps);
      seen = false;
      next_resend = now;
      std::printf("  controller restarted (%s): task %lld sent again from step %d\n", instance.c_str(),
                  static_cast<long long>(t.task_id), done_steps);
      std::fflush(stdout);
    }
    lost = false;
    if (next_resend >= 0.0 && seen) next_resend = -1.0;  // the new instance runs it
    if (next_resend >= 0.0 && now >= next_resend) {
      sign(&pending);
      node.Publish(channels::kTask, pending);
      next_resend = now + 1.0;  // until its CONTROL_STATUS names the task
    }
    if (!seen) continue;
    const bool over = last.state == control_status_t::STATE_DONE || last.state == control_status_t::STATE_STOPPED;
    if (tick % 5 != 4 && !over) continue;
    std::printf("  step %d %-12s error %7.2f mm %s\n", done_steps + last.step, StateName(last.state),
                1e3 * last.error_norm, last.reason.c_str());
    std::fflush(stdout);
    if (last.state == control_status_t::STATE_DONE) return 0;
    if (last.state == control_status_t::STATE_STOPPED) return 1;
  }
  return give_up("not done after " + std::to_string(static_cast<int>(a.wait)) + " s");
}

}  // namespace

void AddTaskCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("task", "set the targets of the feature points (TASK) and follow CONTROL_STATUS");
  auto a = std::make_shared<TaskArgs>();
  cmd->add_option("--lcm-url", a->url, "LCM URL");
  cmd->add_option("--features", a->features, "feature ids, comma separated (as in FEATURE_POINTS)")->delimiter(',');
  cmd->add_option("--target", a->targets, "x,y,z per feature in m, camera frame C; repeat for a sequence");
  cmd->add_flag("--relative", a->relative, "targets are offsets from the features' current FEATURE_POINTS positions");
  cmd->add_option("--tolerance", a->tolerance, "m, per-feature convergence band (default 0.002)");
  cmd->add_option("--hold", a->hold, "s inside the band before a step counts as reached (default 0.5)");
  cmd->add_option("--timeout", a->timeout, "s per step, 0 = none");
  cmd->add_option("--id", a->id, "task id (default: from the clock)");
  cmd->add_flag("--stop", a->stop, "stop the running task");
  cmd->add_option("--wait", a->wait, "follow the task up to this many seconds; exit 0 when done, 1 when stopped");
  cmd->add_option("--controller", a->controller, "HEARTBEAT name of the controller (default controller)");
  cmd->add_option("--key-file", a->key_file,
                  "command key (default: $FEMSERVO_KEY_FILE, else the host key femservo launch made)");
  cmd->add_flag("!--no-resend", a->resend,
                "while waiting, do not send the task again to a restarted controller (default: send the rest again)");
  cmd->callback([=] {
    a->url = Url(a->url);
    *rc = Run(*a);
  });
}

}  // namespace femservo::tool
