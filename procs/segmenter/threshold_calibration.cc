#include "procs/segmenter/threshold_calibration.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/hsv_thresholds.h"
#include "procs/segmenter/segmenter_config.h"

namespace femservo {

int RunThresholdCalibration(const std::string& frame_path, const std::string& roi_text, const std::string& write_path) {
  const cv::Mat bgr = cv::imread(frame_path, cv::IMREAD_COLOR);
  if (bgr.empty()) {
    std::fprintf(stderr, "femservo_segmenter: cannot read the image %s\n", frame_path.c_str());
    return 2;
  }
  cv::Rect roi;
  char c1 = 0, c2 = 0, c3 = 0;
  std::istringstream in(roi_text);
  if (!(in >> roi.x >> c1 >> roi.y >> c2 >> roi.width >> c3 >> roi.height) || c1 != ',' || c2 != ',' || c3 != ',') {
    std::fprintf(stderr, "femservo_segmenter: --roi must be x,y,w,h in px, got '%s'\n", roi_text.c_str());
    return 2;
  }
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  perception::HsvThresholds t;
  try {
    t = perception::ProposeHsvThresholds(rgb, roi);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "femservo_segmenter: %s\n", e.what());
    return 2;
  }
  cv::Mat hsv, mask;
  perception::ThresholdHsv(rgb, t, &hsv, &mask);
  std::printf("hsv: {h_min: %d, h_max: %d, s_min: %d, s_max: %d, v_min: %d, v_max: %d}\n", t.h_min, t.h_max, t.s_min,
              t.s_max, t.v_min, t.v_max);
  std::printf("selects %.1f %% of the image, %.1f %% of the region\n", 100.0 * cv::countNonZero(mask) / mask.total(),
              100.0 * cv::countNonZero(mask(roi)) / roi.area());
  if (!write_path.empty()) {
    WriteHsvThresholds(write_path, t);
    std::printf("written to %s\n", write_path.c_str());
  }
  return 0;
}

}  // namespace femservo
