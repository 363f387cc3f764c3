#include "procs/perception_lcm/rgbd_frame_queue.h"

#include <chrono>

#include "procs/runtime/channels.h"
#include "procs/translators/rgbd_frame_translator.h"

namespace femservo {

RgbdFrameQueue::RgbdFrameQueue(LcmNode& image_node, ProcessHealth& health) : health_(health) {
  image_node.Subscribe<rgbd_frame_t>(
      channels::kCameraRgbd,
      [this](const rgbd_frame_t& frame, const RxInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (pending_) health_.dropped.fetch_add(1);
        pending_ = frame;
        cv_.notify_one();
      },
      [](const rgbd_frame_t& frame) { return CheckRgbdFrame(frame); });
}

std::optional<perception::RgbdImage> RgbdFrameQueue::Next(StopToken& stop, double timeout) {
  std::optional<rgbd_frame_t> frame;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    // Short waits so a stop request is seen within ~20 ms.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (!pending_ && !stop.stop_requested() && std::chrono::steady_clock::now() < deadline) {
      cv_.wait_for(lock, std::chrono::milliseconds(20));
    }
    if (!pending_) return std::nullopt;
    frame.swap(pending_);
  }
  try {
    return RgbdImageFromMessage(*frame);
  } catch (const perception::ImageDecodeError& e) {
    health_.rejected.fetch_add(1);
    int64_t suppressed = 0;
    if (limiter_.Allow(&suppressed)) {
      spdlog::warn("rejected a frame on CAMERA_RGBD (seq {}): {} ({} similar suppressed)", frame->header.seq, e.what(),
                   suppressed);
    }
    return std::nullopt;
  }
}

}  // namespace femservo
