#include "procs/femservo_tool/log_writer.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace femservo::tool {
namespace {

constexpr uint32_t kSync = 0xEDA1DA01u;
constexpr size_t kFlushAt = 1 << 20;  // bytes buffered before a write

void PutBE(std::vector<uint8_t>* out, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}

}  // namespace

LogWriter::LogWriter(const std::string& path) : path_(path) {
  // A file over RLIMIT_FSIZE must be an EFBIG error here, not a SIGXFSZ death.
  std::signal(SIGXFSZ, SIG_IGN);
  fd_ = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create the log " + path + ": " + std::strerror(errno));
  buffer_.reserve(kFlushAt + 65536);
}

LogWriter::~LogWriter() {
  Flush();
  if (fd_ >= 0) close(fd_);
}

void LogWriter::Fail(const std::string& what, int err, size_t written) {
  // The events of the buffer that reached the file whole are kept.
  size_t kept = 0;
  int64_t whole = 0;
  for (size_t end : ends_) {
    if (end > written) break;
    kept = end;
    ++whole;
  }
  good_size_ += static_cast<int64_t>(kept);
  events_ += whole;
  error_ = what + " " + path_ + ": " + std::strerror(err) + " (after " + std::to_string(events_) +
           " whole events, " + std::to_string(good_size_) + " bytes, kept as a valid log)";
  buffer_.clear();
  ends_.clear();
  buffered_ = 0;
  // Cut a partly written event off, so lcm-logplayer reads the file to its end.
  if (ftruncate(fd_, static_cast<off_t>(good_size_)) != 0) {
    error_ += "; the file could not be cut back to its last whole event: " + std::string(std::strerror(errno));
  }
}

bool LogWriter::Append(int64_t timestamp_utime, const std::string& channel, const void* data, size_t size) {
  if (failed()) return false;
  PutBE(&buffer_, kSync, 4);
  PutBE(&buffer_, static_cast<uint64_t>(events_ + buffered_), 8);
  PutBE(&buffer_, static_cast<uint64_t>(timestamp_utime), 8);
  PutBE(&buffer_, static_cast<uint32_t>(channel.size()), 4);
  PutBE(&buffer_, static_cast<uint32_t>(size), 4);
  buffer_.insert(buffer_.end(), channel.begin(), channel.end());
  const auto* bytes = static_cast<const uint8_t*>(data);
  buffer_.insert(buffer_.end(), bytes, bytes + size);
  ends_.push_back(buffer_.size());
  ++buffered_;
  return buffer_.size() < kFlushAt || Flush();
}

bool LogWriter::Flush() {
  if (failed()) return false;
  size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Fail("cannot write", n < 0 ? errno : ENOSPC, done);
      return false;
    }
    done += static_cast<size_t>(n);
  }
  good_size_ += static_cast<int64_t>(buffer_.size());
  events_ += buffered_;
  buffer_.clear();
  ends_.clear();
  buffered_ = 0;
  return true;
}

}  // namespace femservo::tool
