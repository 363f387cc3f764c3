#include "procs/camera_capture/files_rgbd_source.h"

#include <spdlog/spdlog.h>

#include "procs/runtime/config.h"

namespace femservo {

FilesRgbdSource::FilesRgbdSource(const FilesOptions& options, double rate) : options_(options) {
  try {
    sequence_ = ReadTumSequence(options.dir, options.max_difference);
  } catch (const SequenceError& e) {
    throw ConfigError("files.dir", e.what());
  } catch (const ConfigError& e) {
    throw ConfigError("files.dir", std::string("its camera.yaml: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw ConfigError("files.dir", std::string("its camera.yaml: ") + e.what());
  }
  const std::vector<SequenceFrame>& f = sequence_.frames;
  const int64_t span = f.back().utime - f.front().utime;
  const int64_t period = f.size() > 1 ? span / static_cast<int64_t>(f.size() - 1) : static_cast<int64_t>(1e6 / rate);
  loop_length_us_ = span + period;
  spdlog::info("files: {} frames from {} ({:.1f} s, camera {}x{}, depth_scale {:g} m), pace {}, stamps {}{}", f.size(),
               options.dir, 1e-6 * span, sequence_.camera.intrinsics.width_px, sequence_.camera.intrinsics.height_px,
               sequence_.camera.depth_scale, options.pace, options.stamps, options.loop ? ", loop" : "");
}

std::optional<perception::RgbdImage> FilesRgbdSource::Grab(int64_t seq, int64_t exposure_utime) {
  if (finished_) return std::nullopt;
  const std::vector<SequenceFrame>& frames = sequence_.frames;
  if (start_utime_ < 0) start_utime_ = exposure_utime;
  const int64_t offset = loops_ * loop_length_us_;
  if (options_.pace == "recorded" &&
      exposure_utime < start_utime_ + offset + (frames[next_].utime - frames.front().utime)) {
    return std::nullopt;
  }
  const size_t i = next_;
  if (++next_ == frames.size()) {
    if (options_.loop) {
      next_ = 0;
      ++loops_;
    } else {
      finished_ = true;
    }
  }
  std::optional<perception::RgbdImage> img;
  try {
    img = LoadTumFrame(sequence_, i);
    img->seq = seq;
    img->utime = options_.stamps == "now" ? exposure_utime : img->utime + offset;
    status_.problem.clear();
    ++played_;
  } catch (const SequenceError& e) {
    ++status_.rejected;
    status_.problem = std::string("frame skipped: ") + e.what();
    spdlog::warn("files: {}", status_.problem);
  }
  if (finished_) {
    status_.problem = "end of the sequence: " + std::to_string(played_) + " of " + std::to_string(frames.size()) +
                      " frames played (files.loop or --loop plays it again)";
    spdlog::info("files: {}", status_.problem);
  }
  return img;
}

}  // namespace femservo
