#pragma once
/// @file
/// One LCM connection of a process: typed subscriptions that check every
/// message before decoding it, counted publishing, and a receive thread.
///
/// LCM 1.3.1 skips a handler silently on a fingerprint mismatch and its
/// decoders allocate whatever a length field says. Here every subscription is
/// raw: the bytes are checked against the type's wire layout (fingerprint,
/// lengths, trailing bytes, finite numbers), decoded, then passed to an
/// optional semantic validator. A bad message is counted in ProcessHealth
/// (`rejected`), logged (rate limited) and dropped; the process goes on.

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "procs/runtime/clock.h"
#include "procs/runtime/logging.h"
#include "procs/runtime/process_health.h"
#include "procs/runtime/stop_token.h"
#include "procs/runtime/wire_schema.h"

namespace femservo {

/// When and how a message arrived.
struct RxInfo {
  int64_t recv_utime;    ///< LCM's receive time, us (CLOCK_REALTIME)
  double recv_mono;      ///< receipt on this host's monotonic clock, s
  const std::string* channel;
};

/// Error text from a validator, or nullopt when the message is fine.
using ValidationResult = std::optional<std::string>;

class LcmNode {
 public:
  /// Opens `url`. Throws std::runtime_error naming the URL when LCM cannot.
  LcmNode(const std::string& url, ProcessHealth& health);
  ~LcmNode();
  LcmNode(const LcmNode&) = delete;
  LcmNode& operator=(const LcmNode&) = delete;

  /// Delivers valid `Msg`s on `channel` to `handler` (on the receive thread).
  /// Subscribe before Start(): the first subscribe can block for seconds.
  template <class Msg>
  void Subscribe(const std::string& channel, std::function<void(const Msg&, const RxInfo&)> handler,
                 std::function<ValidationResult(const Msg&)> validate = nullptr);

  /// Delivers the raw bytes of messages on `channel` that pass the wire check
  /// of `type` (fingerprint, lengths, finite numbers); others are rejected and counted.
  void SubscribeChecked(const std::string& channel, const wire::TypeSchema& type,
                        std::function<void(const lcm::ReceiveBuffer&, const std::string& channel)> handler);

  /// Delivers every message on channels matching `regex`, unchecked.
  void SubscribeRaw(const std::string& regex,
                    std::function<void(const lcm::ReceiveBuffer&, const std::string& channel)> handler);

  /// Encodes and publishes; thread-safe. False (and logged) when LCM fails.
  template <class Msg>
  bool Publish(const std::string& channel, const Msg& msg);
  bool PublishRaw(const std::string& channel, const void* data, size_t size);

  /// Starts the receive thread; Stop() (or the destructor) joins it within ~50 ms.
  void Start();

  /// Stops the receive thread when it goes out of scope. Declare it after the
  /// objects the handlers use, so no handler runs once they are destroyed.
  class ReceiveScope {
   public:
    explicit ReceiveScope(LcmNode& node) : node_(node) { node_.Start(); }
    ~ReceiveScope() { node_.Stop(); }
    ReceiveScope(const ReceiveScope&) = delete;
    ReceiveScope& operator=(const ReceiveScope&) = delete;

   private:
    LcmNode& node_;
  };
  /// Starts the receive thread for the lifetime of the returned scope.
  [[nodiscard]] ReceiveScope StartReceiving() { return ReceiveScope(*this); }
  void Stop();
  /// Handles messages on the caller's thread for up to `seconds` (when not started).
  void HandleFor(double seconds);

  const std::string& url() const { return url_; }
  ProcessHealth& health() { return health_; }

 private:
  class Subscription {
   public:
    virtual ~Subscription() = default;
    virtual void Handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) = 0;
  };
  template <class Msg>
  class TypedSubscription;
  class RawSubscription;
  class CheckedSubscription;

  void Reject(log::RateLimiter& limiter, const std::string& channel, const std::string& why);

  std::string url_;
  ProcessHealth& health_;
  lcm::LCM lcm_;
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  std::mutex publish_mutex_;
  StopToken stop_;
  std::thread thread_;
};

// ---- templates ----

template <class Msg>
class LcmNode::TypedSubscription final : public LcmNode::Subscription {
 public:
  TypedSubscription(LcmNode& node, std::function<void(const Msg&, const RxInfo&)> handler,
                    std::function<ValidationResult(const Msg&)> validate)
      : node_(node), handler_(std::move(handler)), validate_(std::move(validate)),
        schema_(wire::FindTypeByFingerprint(static_cast<uint64_t>(Msg::getHash()))) {}

  void Handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) override {
    const RxInfo info{rbuf->recv_utime, MonotonicSeconds(), &channel};
    if (schema_ == nullptr) {
      node_.Reject(limiter_, channel, "no wire schema for this type");
      return;
    }
    if (std::optional<std::string> err = wire::CheckEncoded(*schema_, rbuf->data, rbuf->data_size)) {
      node_.Reject(limiter_, channel, *err);
      return;
    }
    Msg msg;
    int used = -1;
    try {
      used = msg.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size));
    } catch (const std::exception& e) {
      node_.Reject(limiter_, channel, std::string("decode threw: ") + e.what());
      return;
    }
    if (used != static_cast<int>(rbuf->data_size)) {
      node_.Reject(limiter_, channel, "decode failed");
      return;
    }
    if (validate_) {
      if (ValidationResult err = validate_(msg)) {
        node_.Reject(limiter_, channel, *err);
        return;
      }
    }
    node_.health_.received.fetch_add(1);
    handler_(msg, info);
  }

 private:
  LcmNode& node_;
  std::function<void(const Msg&, const RxInfo&)> handler_;
  std::function<ValidationResult(const Msg&)> validate_;
  const wire::TypeSchema* schema_;
  log::RateLimiter limiter_{1.0};
};

template <class Msg>
void LcmNode::Subscribe(const std::string& channel, std::function<void(const Msg&, const RxInfo&)> handler,
                        std::function<ValidationResult(const Msg&)> validate) {
  auto sub = std::make_unique<TypedSubscription<Msg>>(*this, std::move(handler), std::move(validate));
  lcm_.subscribe(channel, &Subscription::Handle, static_cast<Subscription*>(sub.get()));
  subscriptions_.push_back(std::move(sub));
}

template <class Msg>
bool LcmNode::Publish(const std::string& channel, const Msg& msg) {
  thread_local std::vector<uint8_t> buffer;
  const int size = msg.getEncodedSize();
  buffer.resize(static_cast<size_t>(size));
  if (msg.encode(buffer.data(), 0, size) != size) return false;
  return PublishRaw(channel, buffer.data(), buffer.size());
}

}  // namespace femservo
