#include "procs/runtime/lcm_node.h"

#include <stdexcept>

#include "procs/runtime/clock.h"

namespace femservo {

class LcmNode::RawSubscription final : public LcmNode::Subscription {
 public:
  explicit RawSubscription(std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler)
      : handler_(std::move(handler)) {}
  void Handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) override { handler_(*rbuf, channel); }

 private:
  std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler_;
};

class LcmNode::CheckedSubscription final : public LcmNode::Subscription {
 public:
  CheckedSubscription(LcmNode& node, const wire::TypeSchema& type,
                      std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler)
      : node_(node), type_(type), handler_(std::move(handler)) {}
  void Handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) override {
    if (std::optional<std::string> err = wire::CheckEncoded(type_, rbuf->data, rbuf->data_size)) {
      node_.Reject(limiter_, channel, *err);
      return;
    }
    node_.health_.received.fetch_add(1);
    handler_(*rbuf, channel);
  }

 private:
  LcmNode& node_;
  const wire::TypeSchema& type_;
  std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler_;
  log::RateLimiter limiter_{1.0};
};

void LcmNode::SubscribeChecked(const std::string& channel, const wire::TypeSchema& type,
                               std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler) {
  auto sub = std::make_unique<CheckedSubscription>(*this, type, std::move(handler));
  lcm_.subscribe(channel, &Subscription::Handle, static_cast<Subscription*>(sub.get()));
  subscriptions_.push_back(std::move(sub));
}

LcmNode::LcmNode(const std::string& url, ProcessHealth& health) : url_(url), health_(health), lcm_(url) {
  if (!lcm_.good()) {
    throw std::runtime_error("cannot open LCM URL '" + url +
                             "' (for udpm: is there a multicast route? see scripts/lcm-loopback)");
  }
}

LcmNode::~LcmNode() { Stop(); }

void LcmNode::SubscribeRaw(const std::string& regex,
                           std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler) {
  auto sub = std::make_unique<RawSubscription>(std::move(handler));
  lcm_.subscribe(regex, &Subscription::Handle, static_cast<Subscription*>(sub.get()));
  subscriptions_.push_back(std::move(sub));
}

bool LcmNode::PublishRaw(const std::string& channel, const void* data, size_t size) {
  int rc;
  {
    std::lock_guard<std::mutex> lock(publish_mutex_);
    rc = lcm_.publish(channel, data, static_cast<unsigned int>(size));
  }
  if (rc != 0) {
    static log::RateLimiter limiter(1.0);
    int64_t suppressed = 0;
    if (limiter.Allow(&suppressed)) {
      spdlog::warn("publish on {} ({} bytes) failed ({} similar suppressed)", channel, size, suppressed);
    }
    return false;
  }
  health_.published.fetch_add(1);
  return true;
}

void LcmNode::Reject(log::RateLimiter& limiter, const std::string& channel, const std::string& why) {
  health_.rejected.fetch_add(1);
  int64_t suppressed = 0;
  if (limiter.Allow(&suppressed)) {
    spdlog::warn("rejected a message on {}: {} ({} more rejects suppressed)", channel, why, suppressed);
  }
}

void LcmNode::Start() {
  if (thread_.joinable()) return;
  thread_ = std::thread([this] {
    while (!stop_.stop_requested()) {
      lcm_.handleTimeout(50);
    }
  });
}

void LcmNode::Stop() {
  stop_.RequestStop();
  if (thread_.joinable()) thread_.join();
}

void LcmNode::HandleFor(double seconds) {
  const double end = MonotonicSeconds() + seconds;
  for (double now = MonotonicSeconds(); now < end; now = MonotonicSeconds()) {
    const int ms = static_cast<int>((end - now) * 1000.0) + 1;
    lcm_.handleTimeout(ms);
  }
}

}  // namespace femservo
