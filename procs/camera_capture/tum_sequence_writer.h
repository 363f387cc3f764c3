#pragma once
/// @file
/// Writes RGB-D frames as a sequence in the TUM RGB-D layout
/// (tum_sequence.h): lossless PNGs, so ReadTumSequence and LoadTumFrame give
/// back the same pixels, stamps (us), intrinsics and depth_scale.

#include <cstdio>
#include <memory>
#include <string>

#include "perception/rgbd_image.h"
#include "procs/camera_capture/tum_sequence.h"

namespace femservo {

class TumSequenceWriter {
 public:
  /// Creates `dir` (and rgb/, depth/) if needed. Throws SequenceError when
  /// it cannot, or when `dir` already holds a sequence (rgb.txt).
  explicit TumSequenceWriter(const std::string& dir);
  ~TumSequenceWriter();

  /// Appends a frame (RGB CV_8UC3 and CV_16UC1 of its intrinsics' size).
  /// The first frame fixes the camera (camera.yaml); a frame of another
  /// camera (intrinsics, depth_scale) or with a stamp not after the last is
  /// refused: SequenceError, nothing written.
  void Write(const perception::RgbdImage& image);
  /// Writes camera.yaml, associations.txt and flushes (also the destructor).
  /// Throws SequenceError on a write error.
  void Finish();
  int64_t frames() const { return frames_; }

 private:
  std::string dir_;
  std::unique_ptr<SequenceCamera> camera_;
  std::FILE* rgb_txt_ = nullptr;
  std::FILE* depth_txt_ = nullptr;
  std::FILE* associations_ = nullptr;
  int64_t last_utime_ = 0;
  int64_t frames_ = 0;
  bool finished_ = false;
};

}  // namespace femservo
