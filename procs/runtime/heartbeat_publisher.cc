#include "procs/runtime/heartbeat_publisher.h"

#include <unistd.h>

#include "femservo/heartbeat_t.hpp"
#include "procs/runtime/channels.h"

namespace femservo {

HeartbeatPublisher::HeartbeatPublisher(LcmNode& node, const Clock& clock, std::string name, double period)
    : node_(node), clock_(clock), name_(std::move(name)), period_(period) {
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  host_ = host;
  last_publish_ = MonotonicSeconds();
}

HeartbeatPublisher::~HeartbeatPublisher() {
  stop_.RequestStop();
  if (thread_.joinable()) thread_.join();
}

void HeartbeatPublisher::PublishNow() {
  femservo::heartbeat_t hb;
  hb.header.utime = clock_.NowUtime();
  hb.header.seq = seq_++;
  hb.header.frame = "";
  hb.name = name_;
  hb.host = host_;
  hb.pid = static_cast<int32_t>(getpid());
  ProcessHealth& h = node_.health();
  hb.state = h.state.load();
  hb.detail = h.detail();
  const double now = MonotonicSeconds();
  const double window = std::max(1e-6, now - last_publish_);
  last_publish_ = now;
  hb.loop_rate = 0.0;
  hb.worst_loop_time = 0.0;
  hb.overruns = 0;
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    if (loop_stats_ != nullptr) {
      const LoopStats::Window w = loop_stats_->TakeWindow();
      hb.loop_rate = static_cast<double>(w.ticks) / window;
      hb.worst_loop_time = w.worst_body;
      hb.overruns = loop_stats_->overruns.load();
    }
  }
  hb.rejected = h.rejected.load();
  hb.dropped = h.dropped.load();
  hb.received = h.received.load();
  hb.published = h.published.load() + 1;
  node_.Publish(channels::kHeartbeat, hb);
  service_.Observe(hb.state, hb.detail);
}

void HeartbeatPublisher::set_loop_stats(LoopStats* stats) {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  loop_stats_ = stats;
}

void HeartbeatPublisher::Start() {
  if (thread_.joinable()) return;
  PublishNow();
  thread_ = std::thread([this] {
    while (stop_.SleepFor(period_)) PublishNow();
  });
}

void HeartbeatPublisher::Stop() {
  stop_.RequestStop();
  if (thread_.joinable()) {
    thread_.join();
    node_.health().state.store(femservo::heartbeat_t::STATE_STOPPING);
    PublishNow();
  }
}

}  // namespace femservo
