#pragma once
/// @file
/// perception's segmented cloud -> OBJECT_CLOUD (point_cloud_t).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "femservo/point_cloud_t.hpp"
#include "perception/rgbd_image.h"

namespace femservo {

/// The message of points in C (m) computed from `source`: header.utime = the
/// source's exposure time, header.seq = `seq`, source_seq/source_utime = the
/// source frame's, frame "C".
point_cloud_t CloudToMessage(const std::vector<Eigen::Vector3f>& points_C, const perception::RgbdImage& source,
                             int64_t seq);

/// The points of a message (for tests and tools). Precondition: n3 = 3 n.
std::vector<Eigen::Vector3f> CloudFromMessage(const point_cloud_t& msg);

}  // namespace femservo
