#pragma once
/// @file
/// An independent record of what reached this host: every message on the
/// URL, by channel and header (utime, seq), to compare with a recorded log.

#include <map>
#include <mutex>
#include <set>
#include <string>
#include <tuple>

#include "procs/runtime/lcm_node.h"

namespace femservo::testing {

class MessageLedger {
 public:
  /// Subscribes to every channel of `node` (before it starts). Counts
  /// nothing until StartCounting().
  explicit MessageLedger(LcmNode& node);
  void StartCounting();
  void StopCounting();
  size_t counted();

  struct ChannelFigures {
    int64_t seen = 0;     // by the ledger while counting
    int64_t logged = 0;   // of those, found in the log
  };
  struct Comparison {
    std::map<std::string, ChannelFigures> channels;
    int64_t seen = 0, missing = 0, log_events = 0;
    std::string first_missing;  // "CHANNEL utime seq", "" when none
  };
  /// Reads `log_path` (lcm::LogFile, up to its end or a truncated last
  /// event) and finds every counted message in it.
  Comparison CompareWithLog(const std::string& log_path);

 private:
  using Key = std::tuple<std::string, int64_t, int64_t>;  // channel, utime, seq
  std::mutex mutex_;
  bool counting_ = false;
  std::set<Key> seen_;
};

/// "CHANNEL seen/logged ..." lines of a comparison, for the test's output.
std::string Describe(const MessageLedger::Comparison& c);

}  // namespace femservo::testing
