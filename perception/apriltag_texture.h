#pragma once
/// @file
/// AprilTag 36h11 images for the simulated camera (OpenCV aruco's
/// DICT_APRILTAG_36h11, which ViSP's detector decodes with the same ids).

#include <opencv2/core.hpp>

namespace femservo::perception {

/// Cells across the black border of a 36h11 tag (6 data + 2 border).
inline constexpr int kTagBorderCells = 8;
/// Cells across the printed tag with its one-cell white margin.
inline constexpr int kTagPrintedCells = 10;

/// The tag image with a one-cell white margin: CV_8UC1, kTagPrintedCells *
/// px_per_cell square, 0 black, 255 white. Throws std::invalid_argument for
/// an id outside [0, 586] or px_per_cell < 1.
cv::Mat MakeAprilTagTexture(int id, int px_per_cell = 10);

}  // namespace femservo::perception
