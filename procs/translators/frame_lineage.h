#pragma once
/// @file
/// The stamps of a message computed from one camera frame: header utime =
/// the frame's exposure, the message's own seq, frame C, and the source
/// frame's seq and utime, so every consumer can tell which frame it
/// descends from and how old its information is.

#include <cstdint>

#include "perception/rgbd_image.h"

namespace femservo {

template <class Msg>
void StampFromFrame(const perception::RgbdImage& source, int64_t seq, Msg* m) {
  m->header.utime = source.utime;
  m->header.seq = seq;
  m->header.frame = "C";
  m->source_seq = source.seq;
  m->source_utime = source.utime;
}

}  // namespace femservo
