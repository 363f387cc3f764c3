#include "procs/plots/test/png_stats.h"

#include <cstdlib>

#include <opencv2/imgcodecs.hpp>

namespace femservo::plots::testing {

PngStats ReadPngStats(const std::string& path) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_COLOR);
  PngStats s;
  if (m.empty()) return s;
  s.width = m.cols;
  s.height = m.rows;
  int64_t dark = 0;
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) {
      const cv::Vec3b p = m.at<cv::Vec3b>(r, c);
      if (p[0] < 250 || p[1] < 250 || p[2] < 250) ++dark;
    }
  s.non_white_fraction = static_cast<double>(dark) / static_cast<double>(m.rows * m.cols);
  return s;
}

int CountPixelsNear(const std::string& path, Rgb colour, int tolerance) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_COLOR);
  int n = 0;
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) {
      const cv::Vec3b p = m.at<cv::Vec3b>(r, c);
      if (std::abs(p[2] - colour.r) <= tolerance && std::abs(p[1] - colour.g) <= tolerance &&
          std::abs(p[0] - colour.b) <= tolerance)
        ++n;
    }
  return n;
}

}  // namespace femservo::plots::testing
