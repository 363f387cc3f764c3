#pragma once
/// @file
/// Plays a recorded session (an .lcmlog) into the viewer's inputs on a
/// timeline the page controls: play, pause, seek, speed. Log time is each
/// event's recorded receipt time (us).

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "procs/viewer/viewer_inputs.h"

namespace femservo::viewer {

struct PlaybackState {
  double t = 0;      ///< s, log time now
  double start = 0;  ///< s, first event
  double end = 0;    ///< s, last event
  bool playing = true;
  double speed = 1.0;
};

class LogPlayer {
 public:
  /// Opens `path` and scans it once for its time span. Throws
  /// std::runtime_error naming the file when it cannot be read or holds no event.
  LogPlayer(const std::string& path, ViewerInputs& inputs);

  /// Ingests every event up to where the timeline is at wall time `now` (s,
  /// monotonic); the number of events rejected (the caller counts them).
  /// At the end it pauses. Sets *rewound when a seek went back (the
  /// inputs were cleared and refilled).
  int64_t Advance(double now, bool* rewound);

  /// A command from the page: {"command": "play" | "pause" | "seek" | "speed",
  /// "t": s (seek), "speed": (0, 100] (speed)}. Returns "" or why it was refused.
  std::string Command(const std::string& json_text);

  PlaybackState state() const;
  const std::string& path() const { return path_; }

 private:
  int64_t IngestUpTo(int64_t log_utime);

  std::string path_;
  ViewerInputs& inputs_;
  std::unique_ptr<lcm::LogFile> log_;
  const lcm::LogEvent* pending_ = nullptr;  // read but not yet due
  int64_t start_ = 0, end_ = 0;
  mutable std::mutex mutex_;
  PlaybackState state_;
  int64_t cursor_ = 0;       // log utime reached
  double anchor_wall_ = -1;  // wall time at which the cursor was anchored
  int64_t anchor_log_ = 0;
  int64_t seek_to_ = -1;  // a pending seek, log utime
};

}  // namespace femservo::viewer
