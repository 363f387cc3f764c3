#include "perception/color_segmenter.h"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace femservo::perception {

void SegmenterOptions::Validate() const {
  thresholds.Validate();
  if (open_px < 0 || open_px > 31 || close_px < 0 || close_px > 31) {
    throw std::invalid_argument("open_px/close_px outside [0, 31]");
  }
  if (!(min_depth >= 0.0 && max_depth > min_depth && max_depth <= 20.0)) {
    throw std::invalid_argument("depth range [" + std::to_string(min_depth) + ", " + std::to_string(max_depth) +
                                "] m is empty or beyond 20 m");
  }
  filter.Validate();
}

ColorSegmenter::ColorSegmenter(const SegmenterOptions& options)
    : options_((options.Validate(), options)), filter_(options.filter) {
  if (options_.open_px > 0) {
    open_kernel_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, {options_.open_px, options_.open_px});
  }
  if (options_.close_px > 0) {
    close_kernel_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, {options_.close_px, options_.close_px});
  }
}

SegmentedCloud ColorSegmenter::Segment(const RgbdImage& image) {
  ThresholdHsv(image.color, options_.thresholds, &hsv_, &mask_);
  if (!open_kernel_.empty()) {
    cv::morphologyEx(mask_, tmp_, cv::MORPH_OPEN, open_kernel_);
    cv::swap(mask_, tmp_);
  }
  if (!close_kernel_.empty()) {
    cv::morphologyEx(mask_, tmp_, cv::MORPH_CLOSE, close_kernel_);
    cv::swap(mask_, tmp_);
  }
  SegmentedCloud out;
  raw_.clear();
  const CameraIntrinsics& k = image.intrinsics;
  const double min_units = options_.min_depth / image.depth_scale;
  const double max_units = options_.max_depth / image.depth_scale;
  for (int v = 0; v < mask_.rows; ++v) {
    const uint8_t* m = mask_.ptr<uint8_t>(v);
    const uint16_t* d = image.depth.ptr<uint16_t>(v);
    for (int u = 0; u < mask_.cols; ++u) {
      if (m[u] == 0) continue;
      ++out.mask_pixels;
      if (d[u] == 0 || d[u] < min_units || d[u] > max_units) continue;
      raw_.push_back(k.BackProject(u, v, image.depth_scale * d[u]).cast<float>());
    }
  }
  out.raw_points = static_cast<int>(raw_.size());
  filter_.Filter(raw_, &out.points_C);
  return out;
}

}  // namespace femservo::perception
