#include "procs/femservo_tool/replay_rerun.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include "femservo/heartbeat_t.hpp"
#include "procs/femservo_tool/child_process.h"
#include "procs/femservo_tool/deployment.h"
#include "procs/femservo_tool/launcher.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/process_health.h"

namespace femservo::tool {
namespace {

// What each re-runnable process publishes: left out of the playback, captured fresh.
const std::map<std::string, std::vector<std::string>>& OutputsByBinary() {
  static const std::map<std::string, std::vector<std::string>> outputs = {
      {"femservo_fem_server", {channels::kDeformationModel, channels::kFemState}},
      {"femservo_controller", {channels::kGripperCmd, channels::kControlStatus}},
  };
  return outputs;
}

std::string PrivateUrl() {
  // Its own port (even: images would use port + 1), ttl=0: a re-run never
  // reaches a live system on this host or the network.
  const int port = 7800 + 2 * static_cast<int>(getpid() % 90);
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

struct Captured {
  std::string channel;
  std::vector<uint8_t> data;
  int64_t utime;
};

class Capture {
 public:
  // Subscribes to `channels` only (the fresh processes' outputs and
  // HEARTBEAT), not to the played inputs.
  Capture(const std::string& url, const std::string& channels, const std::set<std::string>& names)
      : node_(ProcessLcmUrl(url), health_), names_(names) {
    node_.SubscribeRaw(channels, [this](const lcm::ReceiveBuffer& rb, const std::string& channel) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (channel == channels::kHeartbeat) {
        heartbeat_t hb;
        if (hb.decode(rb.data, 0, static_cast<int>(rb.data_size)) == static_cast<int>(rb.data_size) &&
            names_.count(hb.name) > 0 && hb.state != heartbeat_t::STATE_STARTING) {
          ready_.insert(hb.name);
        }
        return;
      }
      const auto* p = static_cast<const uint8_t*>(rb.data);
      events_.push_back({channel, std::vector<uint8_t>(p, p + rb.data_size), rb.recv_utime});
    });
    node_.Start();
  }
  ~Capture() { node_.Stop(); }
  bool AllReady() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ready_.size() == names_.size();
  }
  std::vector<Captured> Take() {
    node_.Stop();
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(events_);
  }

 private:
  ProcessHealth health_;
  LcmNode node_;
  std::set<std::string> names_;
  std::mutex mutex_;
  std::set<std::string> ready_;
  std::vector<Captured> events_;
};

std::string Alternatives(const std::vector<std::string>& channels) {
  std::string alt;
  for (const std::string& c : channels) alt += (alt.empty() ? "" : "|") + c;
  return alt;
}

// lcm-logplayer's -e keeps the channels matching; this leaves out `skip`.
std::string PlaybackRegex(const std::vector<std::string>& skip) { return "^(?!(" + Alternatives(skip) + ")$).*$"; }

void WriteLog(const std::string& path, const std::vector<Captured>& events) {
  lcm::LogFile out(path, "w");
  if (!out.good()) throw std::runtime_error("cannot write " + path);
  int64_t n = 0;
  for (const Captured& e : events) {
    lcm::LogEvent ev;
    ev.eventnum = n++;
    ev.timestamp = e.utime;
    ev.channel = e.channel;
    ev.datalen = static_cast<int32_t>(e.data.size());
    ev.data = const_cast<uint8_t*>(e.data.data());
    out.writeEvent(&ev);
  }
}

double LogSeconds(const std::string& path) {
  lcm::LogFile log(path, "r");
  int64_t first = -1, last = 0;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    if (first < 0) first = e->timestamp;
    last = e->timestamp;
  }
  return first < 0 ? 0.0 : 1e-6 * static_cast<double>(last - first);
}

}  // namespace

int RunRerun(const RerunOptions& o) {
  if (!std::filesystem::exists(o.log)) {
    std::fprintf(stderr, "femservo replay: %s: no such log\n", o.log.c_str());
    return 2;
  }
  ReplayOutputs recorded;
  if (const std::string e = ReadReplayOutputs(o.log, &recorded); !e.empty()) {
    std::fprintf(stderr, "femservo replay: %s\n", e.c_str());
    return 2;
  }
  const Deployment deployment = LoadDeployment(o.deployment);
  const std::string url = o.url.empty() ? PrivateUrl() : o.url;
  std::vector<std::string> skip = {channels::kHeartbeat};
  std::set<std::string> names;
  std::vector<std::vector<std::string>> argvs;
  bool fem_server = false, controller = false;
  for (const std::string& name : o.processes) {
    const ProcessSpec* spec = nullptr;
    for (const ProcessSpec& p : deployment.processes) {
      if (p.name == name) spec = &p;
    }
    if (spec == nullptr) {
      std::fprintf(stderr, "femservo replay: no process '%s' in %s\n", name.c_str(), o.deployment.c_str());
      return 2;
    }
    const auto outputs = OutputsByBinary().find(spec->binary);
    if (outputs == OutputsByBinary().end()) {
      std::fprintf(stderr, "femservo replay: %s (%s) cannot be re-run: only fem_server and controller can\n",
                   name.c_str(), spec->binary.c_str());
      return 2;
    }
    const std::string binary = FindProcessBinary(spec->binary);
    if (binary.empty()) {
      std::fprintf(stderr, "femservo replay: binary %s not found (built?)\n", spec->binary.c_str());
      return 2;
    }
    skip.insert(skip.end(), outputs->second.begin(), outputs->second.end());
    names.insert(name);
    fem_server = fem_server || spec->binary == "femservo_fem_server";
    controller = controller || spec->binary == "femservo_controller";
    // Unauthenticated on the private URL: the recorded TASKs were signed with
    // the session's key, which a re-run need not hold, and no bridge listens.
    std::vector<std::string> argv = {binary, "--name", name, "--lcm-url", url, "--log-level", "error",
                                     "--unauthenticated"};
    if (!spec->config.empty()) argv.insert(argv.end(), {"--config", spec->config});
    argv.insert(argv.end(), spec->args.begin(), spec->args.end());
    argvs.push_back(argv);
  }
  if (names.empty()) {
    std::fprintf(stderr, "femservo replay: --rerun names no process\n");
    return 2;
  }

  Capture capture(url, "^(" + Alternatives(skip) + ")$", names);
  std::vector<int> pids;
  for (const auto& argv : argvs) pids.push_back(Spawn(argv));
  const double ready_by = MonotonicSeconds() + 30.0;
  while (!capture.AllReady() && MonotonicSeconds() < ready_by && !InterruptRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!capture.AllReady()) {
    std::fprintf(stderr, "femservo replay: the fresh processes did not report within 30 s\n");
    WaitForChildren(pids, 0.01);
    return 2;
  }
  std::printf("re-running %zu process(es) on %s; playing %s (%.1f s at %.2gx) without %zu channel(s)\n", names.size(),
              url.c_str(), o.log.c_str(), LogSeconds(o.log), o.speed, skip.size());
  std::fflush(stdout);
  const int player = Spawn({"lcm-logplayer", "-s", std::to_string(o.speed), "-l", url, "-e", PlaybackRegex(skip), o.log},
                           {"LCM_DEFAULT_URL=" + url});
  const int played = WaitForChildren({player});
  WaitForChildren(pids, 1.0);  // trailing outputs, then SIGINT
  const std::vector<Captured> events = capture.Take();
  if (played != 0) {
    std::fprintf(stderr, "femservo replay: lcm-logplayer failed (%d)\n", played);
    return 2;
  }
  if (!o.fresh_log.empty()) {
    WriteLog(o.fresh_log, events);
    std::printf("fresh outputs: %s\n", o.fresh_log.c_str());
  }
  ReplayOutputs fresh;
  for (const Captured& e : events) fresh.Add(e.channel, e.data.data(), e.data.size());

  std::vector<ChannelComparison> comparisons;
  if (fem_server) comparisons.push_back(CompareModels(recorded.models, fresh.models, o.tolerance));
  if (controller) comparisons.push_back(CompareCommands(recorded, fresh, /*exact=*/!fem_server, o.tolerance));
  return PrintComparisons(comparisons) ? 0 : 1;
}

}  // namespace femservo::tool
