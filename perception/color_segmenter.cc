#include "perception/color_segmenter.h"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "common/field_check.h"

namespace femservo::perception {

void SegmenterOptions::Validate() const {
  CheckFields(*this);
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
  if (image.color.type() != CV_8UC3 || image.color.cols != image.intrinsics.width_px ||
      image.color.rows != image.intrinsics.height_px) {
    throw std::invalid_argument("Segment: need an RGB CV_8UC3 image of " + std::to_string(image.intrinsics.width_px) +
                                "x" + std::to_string(image.intrinsics.height_px) + " px, got " +
                                std::to_string(image.color.cols) + "x" + std::to_string(image.color.rows));
  }
  ThresholdHsv(image.color, options_.hsv, &hsv_, &mask_);
  if (!open_kernel_.empty()) {
    cv::morphologyEx(mask_, tmp_, cv::MORPH_OPEN, open_kernel_);
    cv::swap(mask_, tmp_);
  }
  if (!close_kernel_.empty()) {
    cv::morphologyEx(mask_, tmp_, cv::MORPH_CLOSE, close_kernel_);
    cv::swap(mask_, tmp_);
  }
  SegmentedCloud out;
  const BackProjectionCounts counts = BackProjectMasked(mask_, image, options_.min_depth, options_.max_depth,
                                                        options_.filter.outlier_window_px, &rays_, &raw_);
  out.mask_pixels = counts.mask_pixels;
  out.raw_points = counts.valid_points;
  out.outliers = filter_.Filter(raw_, &out.points_C).outliers;
  return out;
}

}  // namespace femservo::perception
