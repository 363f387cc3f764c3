#pragma once
/// @file
/// Writes an LCM log file (the format of lcm-logger and lcm-logplayer: per
/// event a sync word 0xEDA1DA01, event number, timestamp, channel length,
/// data length, channel, data; big-endian) and never leaves a broken one.
///
/// Every write is checked. On the first failure (disk full, I/O error, file
/// size limit) the file is cut back to the end of the last event that
/// reached it whole, so what is there stays a valid log, and the writer
/// refuses every later event: error() says what happened.

#include <cstdint>
#include <string>
#include <vector>

namespace femservo::tool {

class LogWriter {
 public:
  /// Creates (truncates) `path`. Throws std::runtime_error naming it.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// Buffers one event; writes the buffer when it is large. False once failed.
  bool Append(int64_t timestamp_utime, const std::string& channel, const void* data, size_t size);
  /// Writes what is buffered. False once failed.
  bool Flush();

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  int64_t events() const { return events_; }
  /// Bytes in the file that are whole events.
  int64_t bytes() const { return good_size_; }
  const std::string& path() const { return path_; }

 private:
  /// `written` bytes of the buffer reached the file before the error.
  void Fail(const std::string& what, int err, size_t written);

  std::string path_;
  int fd_ = -1;
  std::vector<uint8_t> buffer_;
  std::vector<size_t> ends_;  // end of each buffered event in buffer_
  int64_t events_ = 0;       // events written whole (in the file)
  int64_t buffered_ = 0;     // events in buffer_
  int64_t good_size_ = 0;    // bytes of whole events in the file
  std::string error_;
};

}  // namespace femservo::tool
