#pragma once
/// @file
/// camera_capture's `files` backend: plays a recorded sequence in the TUM
/// RGB-D layout (tum_sequence.h), so segmenter, marker_tracker and
/// fem_server run on recorded real frames.

#include <string>

#include "procs/camera_capture/files_options.h"
#include "procs/camera_capture/rgbd_source.h"
#include "procs/camera_capture/tum_sequence.h"

namespace femservo {

class FilesRgbdSource final : public RgbdSource {
 public:
  /// Reads the sequence's index and camera (not its images). `rate` (Hz) is
  /// the loop's, the period a loop adds between the last frame and the
  /// first of a one-frame sequence. Throws ConfigError (key files.dir)
  /// naming the file and what is wrong.
  FilesRgbdSource(const FilesOptions& options, double rate);

  /// The next frame: with pace recorded, once its recorded offset from the
  /// first frame has passed since the first call (late frames are played in
  /// order, none skipped); with pace rate, at every call. Stamped with its
  /// file's stamp (plus, after each loop, the sequence's length and one mean
  /// period) or `exposure_utime` (stamps now). A frame that cannot be loaded
  /// is skipped and counted (status().rejected, status().problem names the
  /// file). After the last frame without loop: nullopt, and status() says so.
  std::optional<perception::RgbdImage> Grab(int64_t seq, int64_t exposure_utime) override;
  SourceStatus status() const override { return status_; }

  const TumSequence& sequence() const { return sequence_; }

 private:
  FilesOptions options_;
  TumSequence sequence_;
  int64_t loop_length_us_ = 0;  // a loop's added stamp offset
  size_t next_ = 0;
  int64_t loops_ = 0;
  int64_t start_utime_ = -1;  // the first call's time
  int64_t played_ = 0;
  bool finished_ = false;
  SourceStatus status_;
};

}  // namespace femservo
