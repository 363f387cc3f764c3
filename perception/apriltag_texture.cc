#include "perception/apriltag_texture.h"

#include <stdexcept>
#include <string>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

namespace femservo::perception {

cv::Mat MakeAprilTagTexture(int id, int px_per_cell) {
  if (id < 0 || id > 586) throw std::invalid_argument("AprilTag 36h11 id " + std::to_string(id) + " outside [0, 586]");
  if (px_per_cell < 1) throw std::invalid_argument("px_per_cell must be >= 1");
  static const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  cv::Mat tag;
  cv::aruco::drawMarker(dictionary, id, kTagBorderCells * px_per_cell, tag, 1);
  cv::Mat printed;
  cv::copyMakeBorder(tag, printed, px_per_cell, px_per_cell, px_per_cell, px_per_cell, cv::BORDER_CONSTANT,
                     cv::Scalar(255));
  return printed;
}

}  // namespace femservo::perception
