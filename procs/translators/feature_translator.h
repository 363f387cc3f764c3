#pragma once
/// @file
/// perception's feature measurements -> FEATURE_POINTS (feature_points_t).

#include <cstdint>
#include <vector>

#include "femservo/feature_points_t.hpp"
#include "perception/apriltag_tracker.h"
#include "perception/rgbd_image.h"

namespace femservo {

/// One entry per measurement, in order; an invalid one carries p_C = 0 and
/// quality 0. Stamps as CloudToMessage (utime of exposure, source seq/utime, "C").
feature_points_t FeaturesToMessage(const std::vector<perception::MarkerMeasurement>& features,
                                   const perception::RgbdImage& source, int64_t seq);

}  // namespace femservo
