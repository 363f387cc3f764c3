#pragma once
/// @file
/// Is a depth image's scale plausible? A depth scale read wrong (1 mm for a
/// 0.125 mm camera) puts every point 8 times as far and nothing else
/// notices; the scene's median depth against the working range does.

#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace femservo {

/// The problem, or nullopt: the median of the measured (non-zero) depths of
/// `depth` (CV_16UC1, sampled every 4th pixel each way) times `depth_scale`
/// (m per unit) must lie in [min_m, max_m]. A frame where fewer than 1 % of
/// the samples measure anything is not judged (nullopt). The message names
/// the median, the scale, the range and a common scale that would put the
/// median inside it.
std::optional<std::string> CheckDepthRange(const cv::Mat& depth, double depth_scale, double min_m, double max_m);

}  // namespace femservo
