#include "tests/reliability/message_ledger.h"

#include <cstdio>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

namespace femservo::testing {
namespace {

int64_t BigEndian64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

// Every femservo message starts with its 8-byte fingerprint, then header_t:
// utime and seq (int64, big-endian). false for anything shorter.
bool HeaderOf(const void* data, size_t size, int64_t* utime, int64_t* seq) {
  if (size < 24) return false;
  const uint8_t* p = static_cast<const uint8_t*>(data);
  *utime = BigEndian64(p + 8);
  *seq = BigEndian64(p + 16);
  return true;
}

}  // namespace

MessageLedger::MessageLedger(LcmNode& node) {
  node.SubscribeRaw(".*", [this](const lcm::ReceiveBuffer& rbuf, const std::string& channel) {
    int64_t utime = 0, seq = 0;
    if (!HeaderOf(rbuf.data, rbuf.data_size, &utime, &seq)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (counting_) seen_.emplace(channel, utime, seq);
  });
}

void MessageLedger::StartCounting() {
  std::lock_guard<std::mutex> lock(mutex_);
  counting_ = true;
}

void MessageLedger::StopCounting() {
  std::lock_guard<std::mutex> lock(mutex_);
  counting_ = false;
}

size_t MessageLedger::counted() {
  std::lock_guard<std::mutex> lock(mutex_);
  return seen_.size();
}

MessageLedger::Comparison MessageLedger::CompareWithLog(const std::string& log_path) {
  lcm::LogFile log(log_path, "r");
  if (!log.good()) throw std::runtime_error("cannot read the log " + log_path);
  std::set<Key> logged;
  Comparison c;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    ++c.log_events;
    int64_t utime = 0, seq = 0;
    if (HeaderOf(e->data, static_cast<size_t>(e->datalen), &utime, &seq)) logged.emplace(e->channel, utime, seq);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Key& k : seen_) {
    ChannelFigures& f = c.channels[std::get<0>(k)];
    ++f.seen;
    ++c.seen;
    if (logged.count(k) != 0) {
      ++f.logged;
    } else {
      ++c.missing;
      if (c.first_missing.empty()) {
        c.first_missing = std::get<0>(k) + " utime " + std::to_string(std::get<1>(k)) + " seq " +
                          std::to_string(std::get<2>(k));
      }
    }
  }
  return c;
}

std::string Describe(const MessageLedger::Comparison& c) {
  std::string out;
  char line[160];
  for (const auto& [channel, f] : c.channels) {
    std::snprintf(line, sizeof(line), "  %-18s seen %7lld  in the log %7lld\n", channel.c_str(),
                  static_cast<long long>(f.seen), static_cast<long long>(f.logged));
    out += line;
  }
  std::snprintf(line, sizeof(line), "  total: %lld seen, %lld missing from the log (%lld events in it)\n",
                static_cast<long long>(c.seen), static_cast<long long>(c.missing),
                static_cast<long long>(c.log_events));
  return out + line;
}

}  // namespace femservo::testing
