#pragma once
/// @file
/// The options of camera_capture's `files` backend: a recorded RGB-D
/// sequence in the TUM RGB-D layout (tum_sequence.h).

#include <string>

#include "common/name_value.h"

namespace femservo {

struct FilesOptions {
  std::string dir;                  ///< the sequence's folder
  bool loop = false;                ///< start again after the last frame
  std::string pace = "recorded";    ///< recorded: the recorded intervals; rate: one frame per tick of `rate`
  std::string stamps = "recorded";  ///< recorded: the files' timestamps; now: the time of publication
  double max_difference = 0.02;     ///< s, rgb.txt/depth.txt association (without associations.txt)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(
        FEMSERVO_NVP(dir).Doc("the sequence's folder: rgb/, depth/, rgb.txt, depth.txt or associations.txt, "
                              "camera.yaml"));
    a->Visit(FEMSERVO_NVP(loop).Doc("start again after the last frame (also --loop)"));
    a->Visit(FEMSERVO_NVP(pace)
                 .Doc("recorded: the recorded intervals (at most `rate`); rate: a frame per tick")
                 .OneOf({"recorded", "rate"}));
    a->Visit(FEMSERVO_NVP(stamps)
                 .Doc("recorded: each frame its file's timestamp (a loop adds the sequence's "
                      "length); now: the time it is published")
                 .OneOf({"recorded", "now"}));
    a->Visit(
        FEMSERVO_NVP(max_difference).Doc("s, the largest rgb-depth stamp difference to associate").Range(0.0, 1.0));
  }
};

}  // namespace femservo
