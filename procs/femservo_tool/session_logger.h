#pragma once
/// @file
/// Records the messages of one LCM URL into an LCM log file (lcm::LogFile,
/// the format of lcm-logger and lcm-logplayer) without losing any on a
/// loaded host.
///
/// Why not lcm-logger: it keeps LCM's default subscription queue of 30
/// messages, so a stall of its thread longer than 30 ms at ROBOT_STATE's
/// 1 kHz drops messages that reached the host (tests/reliability/
/// kill_campaign_test.cc saw 2 of 7,275 lost on 2 loaded cores). Here the
/// receive thread only moves each message into an unbounded queue, and a
/// writer thread writes and flushes (every 50 ms), so only a kernel socket
/// overflow (4 MB receive buffer) could lose one. A write error (disk full)
/// stops the recording: failed() turns true, error() says why, and the file
/// keeps every event written whole (LogWriter).

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "procs/femservo_tool/log_writer.h"

namespace femservo::tool {

class SessionLogger {
 public:
  /// Opens `url` and creates `path` (truncated). Throws std::runtime_error
  /// naming the URL or the file. Records channels matching `channels` (a
  /// regex, as lcm_subscribe takes) from construction on.
  SessionLogger(const std::string& url, const std::string& channels, const std::string& path);
  /// Stops receiving and writes what is queued (idempotent). Afterwards
  /// failed() and error() are final: a write that failed on the way is there.
  void Stop();
  /// Stop(), then closes the file.
  ~SessionLogger();
  SessionLogger(const SessionLogger&) = delete;
  SessionLogger& operator=(const SessionLogger&) = delete;

  /// Events received so far (written, queued, or lost to a write error).
  int64_t received() const { return received_.load(); }
  /// Bytes received so far.
  int64_t received_bytes() const { return received_bytes_.load(); }
  /// Events written whole to the file so far.
  int64_t written() const { return written_.load(); }
  /// True once a write failed: nothing more is written.
  bool failed() const { return failed_.load(); }
  /// Why it failed ("" when it did not).
  std::string error() const;
  const std::string& path() const { return path_; }

 private:
  struct Event {
    int64_t recv_utime;
    std::string channel;
    std::string data;
  };
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void Receive();
  void Write();

  std::string path_;
  lcm::LCM lcm_;
  LogWriter log_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Event> queue_;
  bool stopping_ = false;
  bool stopped_ = false;  // Stop() has joined the threads
  std::atomic<bool> receiving_{true};
  std::atomic<int64_t> written_{0};
  std::atomic<int64_t> received_{0};
  std::atomic<int64_t> received_bytes_{0};
  std::atomic<bool> failed_{false};
  std::string error_;  // under mutex_
  std::thread receiver_;
  std::thread writer_;
};

}  // namespace femservo::tool
