#include "procs/femservo_tool/session_logger.h"

#include <chrono>
#include <stdexcept>

namespace femservo::tool {

SessionLogger::SessionLogger(const std::string& url, const std::string& channels, const std::string& path)
    : path_(path), lcm_(url), log_(path) {
  if (!lcm_.good()) throw std::runtime_error("cannot open LCM URL " + url);
  lcm::Subscription* sub = lcm_.subscribe(channels, &SessionLogger::OnMessage, this);
  if (sub == nullptr) throw std::runtime_error("cannot subscribe to '" + channels + "' on " + url);
  sub->setQueueCapacity(0);  // no limit: this thread only moves messages to queue_
  receiver_ = std::thread([this] { Receive(); });
  writer_ = std::thread([this] { Write(); });
}

void SessionLogger::Stop() {
  if (stopped_) return;
  stopped_ = true;
  receiving_.store(false);
  receiver_.join();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  writer_.join();
}

SessionLogger::~SessionLogger() { Stop(); }

std::string SessionLogger::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void SessionLogger::OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  received_.fetch_add(1);
  received_bytes_.fetch_add(rbuf->data_size);
  if (failed_.load()) return;  // nothing more reaches the disk: do not queue without bound
  Event e{rbuf->recv_utime, channel, std::string(static_cast<const char*>(rbuf->data), rbuf->data_size)};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(e));
  }
  cv_.notify_one();
}

void SessionLogger::Receive() {
  while (receiving_.load()) lcm_.handleTimeout(50);
}

void SessionLogger::Write() {
  auto last_flush = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait_for(lock, std::chrono::milliseconds(50), [this] { return stopping_ || !queue_.empty(); });
    std::deque<Event> batch;
    batch.swap(queue_);
    const bool last = stopping_;
    lock.unlock();
    bool ok = !failed_.load();
    for (const Event& e : batch) {
      if (!ok) break;
      ok = log_.Append(e.recv_utime, e.channel, e.data.data(), e.data.size());
    }
    const auto now = std::chrono::steady_clock::now();
    if (ok && (last || now - last_flush > std::chrono::milliseconds(50))) {
      ok = log_.Flush();
      last_flush = now;
    }
    written_.store(log_.events());
    lock.lock();
    if (!ok && !failed_.load()) {
      error_ = log_.error();
      failed_.store(true);
      queue_.clear();
    }
    if (last && queue_.empty()) return;
  }
}

}  // namespace femservo::tool
