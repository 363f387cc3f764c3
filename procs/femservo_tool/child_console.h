#pragma once
/// @file
/// The launcher's console of its children: each child writes to its own log
/// file in the session folder (so a closed terminal or a dead pipe never
/// touches it); this prints what they add, line by line, prefixed with the
/// process name and limited in rate, so that a chatty child cannot flood the
/// operator's terminal. The files keep everything.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace femservo::tool {

class ChildConsole {
 public:
  /// Where a line goes (with its newline).
  using Sink = std::function<void(const std::string& line)>;
  /// At most `burst` lines at once per process, refilled at `lines_per_second`.
  explicit ChildConsole(Sink sink, double lines_per_second = 20.0, double burst = 40.0);

  /// Follows `path` (the log of `name`) from its current end.
  void Follow(const std::string& name, const std::string& path);
  /// Prints the complete lines added to every followed file since the last call.
  void Poll(double now);
  /// The last `max_lines` lines of `name`'s file (for a child that died at start).
  std::string Tail(const std::string& name, size_t max_lines) const;

 private:
  struct Followed {
    std::string path;
    int64_t offset = 0;
    std::string partial;  // a line not yet complete
    double tokens = 0.0;
    double last = -1.0;
    int64_t suppressed = 0;
  };
  void Print(const std::string& name, Followed& f, const std::string& line, double now);

  Sink sink_;
  double rate_;
  double burst_;
  std::map<std::string, Followed> followed_;
};

}  // namespace femservo::tool
