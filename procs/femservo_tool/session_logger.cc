#include "procs/femservo_tool/session_logger.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace femservo::tool {

SessionLogger::SessionLogger(const std::string& url, const std::string& channels, const std::string& path)
    : lcm_(url), log_(path, "w") {
  if (!lcm_.good()) throw std::runtime_error("cannot open LCM URL " + url);
  if (!log_.good()) throw std::runtime_error("cannot create the log " + path);
  lcm::Subscription* sub = lcm_.subscribe(channels, &SessionLogger::OnMessage, this);
  if (sub == nullptr) throw std::runtime_error("cannot subscribe to '" + channels + "' on " + url);
  sub->setQueueCapacity(0);  // no limit: this thread only moves messages to queue_
  receiver_ = std::thread([this] { Receive(); });
  writer_ = std::thread([this] { Write(); });
}

SessionLogger::~SessionLogger() {
  receiving_.store(false);
  receiver_.join();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  writer_.join();
}

void SessionLogger::OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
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
  int64_t eventnum = 0;
  for (;;) {
    cv_.wait_for(lock, std::chrono::milliseconds(50), [this] { return stopping_ || !queue_.empty(); });
    std::deque<Event> batch;
    batch.swap(queue_);
    const bool last = stopping_;
    lock.unlock();
    for (Event& e : batch) {
      lcm::LogEvent ev;
      ev.eventnum = eventnum++;
      ev.timestamp = e.recv_utime;
      ev.channel = e.channel;
      ev.datalen = static_cast<int32_t>(e.data.size());
      ev.data = e.data.data();
      if (log_.writeEvent(&ev) != 0) std::fprintf(stderr, "femservo record: write failed on %s\n", e.channel.c_str());
      written_.fetch_add(1);
    }
    const auto now = std::chrono::steady_clock::now();
    if (last || now - last_flush > std::chrono::milliseconds(50)) {
      std::fflush(log_.getFilePtr());
      last_flush = now;
    }
    lock.lock();
    if (last && queue_.empty()) return;
  }
}

}  // namespace femservo::tool
