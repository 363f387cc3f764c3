#include "procs/camera_capture/sim_rgbd_source.h"

#include <algorithm>

#include "procs/runtime/channels.h"
#include "procs/translators/truth_translator.h"

namespace femservo {

SimRgbdSource::SimRgbdSource(LcmNode& node, const perception::SimCameraOptions& options, double truth_timeout)
    : camera_(options), truth_timeout_(truth_timeout) {
  node.Subscribe<sim_object_truth_t>(
      channels::kSimObjectTruth,
      [this](const sim_object_truth_t& msg, const RxInfo& rx) {
        perception::SceneTruth truth = SceneTruthFromMessage(msg);
        std::lock_guard<std::mutex> lock(mutex_);
        truth_ = std::move(truth);
        truth_utime_ = msg.header.utime;
        truth_received_ = rx.recv_mono;
      },
      [](const sim_object_truth_t& msg) { return CheckSimObjectTruth(msg); });
}

std::optional<perception::RgbdImage> SimRgbdSource::Grab(int64_t seq, int64_t exposure_utime) {
  perception::SceneTruth truth;
  int64_t stamp = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!truth_) return std::nullopt;
    if (truth_timeout_ > 0.0 && MonotonicSeconds() - truth_received_ > truth_timeout_) return std::nullopt;
    truth = *truth_;  // a copy: rendering must not hold the receive thread
    // A truth shown before (SIM_OBJECT_TRUTH slower than the frames): the
    // world is taken to have stood still since, and the frame gets its tick.
    stamp = truth_utime_ > last_stamp_ ? truth_utime_ : std::max(exposure_utime, last_stamp_ + 1);
    last_stamp_ = stamp;
  }
  return camera_.Render(truth, seq, stamp);
}

}  // namespace femservo
