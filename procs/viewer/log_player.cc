#include "procs/viewer/log_player.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace femservo::viewer {

LogPlayer::LogPlayer(const std::string& path, ViewerInputs& inputs) : path_(path), inputs_(inputs) {
  lcm::LogFile scan(path, "r");
  if (!scan.good()) throw std::runtime_error("cannot read the log " + path);
  bool any = false;
  for (const lcm::LogEvent* ev = scan.readNextEvent(); ev != nullptr; ev = scan.readNextEvent()) {
    if (!any) start_ = ev->timestamp;
    end_ = std::max(end_, ev->timestamp);
    any = true;
  }
  if (!any) throw std::runtime_error("the log " + path + " holds no event");
  log_ = std::make_unique<lcm::LogFile>(path, "r");
  cursor_ = anchor_log_ = start_;
  state_.start = start_ * 1e-6;
  state_.end = end_ * 1e-6;
  state_.t = state_.start;
}

int64_t LogPlayer::IngestUpTo(int64_t log_utime) {
  int64_t rejected = 0;
  for (;;) {
    if (pending_ == nullptr) pending_ = log_->readNextEvent();
    if (pending_ == nullptr || pending_->timestamp > log_utime) break;
    if (!inputs_.Ingest(pending_->channel, pending_->data, static_cast<size_t>(pending_->datalen)).empty()) ++rejected;
    pending_ = nullptr;
  }
  return rejected;
}

int64_t LogPlayer::Advance(double now, bool* rewound) {
  std::lock_guard<std::mutex> lock(mutex_);
  *rewound = false;
  int64_t rejected = 0;
  if (seek_to_ >= 0) {
    if (seek_to_ < cursor_) {
      // Back: from the start again, so the channels sent once (TASK, the
      // mesh topology) are there at the new time too.
      log_ = std::make_unique<lcm::LogFile>(path_, "r");
      pending_ = nullptr;
      inputs_.Clear();
      *rewound = true;
    }
    rejected += IngestUpTo(seek_to_);
    cursor_ = seek_to_;
    seek_to_ = -1;
    anchor_wall_ = -1;
  }
  if (anchor_wall_ < 0) {
    anchor_wall_ = now;
    anchor_log_ = cursor_;
  }
  if (state_.playing) {
    const int64_t target = anchor_log_ + static_cast<int64_t>((now - anchor_wall_) * state_.speed * 1e6);
    cursor_ = std::min(target, end_);
    rejected += IngestUpTo(cursor_);
    if (cursor_ >= end_) state_.playing = false;
  }
  state_.t = cursor_ * 1e-6;
  return rejected;
}

std::string LogPlayer::Command(const std::string& json_text) {
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("command") || !j["command"].is_string()) {
    return "playback command: not {\"command\": ...}";
  }
  const std::string c = j["command"];
  std::lock_guard<std::mutex> lock(mutex_);
  if (c == "play") {
    if (cursor_ >= end_) seek_to_ = start_;  // play at the end: from the start
    state_.playing = true;
  } else if (c == "pause") {
    state_.playing = false;
  } else if (c == "seek") {
    if (!j.contains("t") || !j["t"].is_number()) return "seek: no t (s, log time)";
    const double t = j["t"];
    seek_to_ = std::clamp(static_cast<int64_t>(t * 1e6), start_, end_);
  } else if (c == "speed") {
    if (!j.contains("speed") || !j["speed"].is_number()) return "speed: no speed";
    const double s = j["speed"];
    if (!(s > 0 && s <= 100)) return "speed " + std::to_string(s) + " outside (0, 100]";
    state_.speed = s;
  } else {
    return "unknown playback command '" + c.substr(0, 40) + "'";
  }
  anchor_wall_ = -1;  // re-anchor the timeline at the next Advance
  return "";
}

PlaybackState LogPlayer::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

}  // namespace femservo::viewer
