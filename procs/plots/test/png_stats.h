#pragma once
/// @file
/// Test support: what a PNG figure holds, read back with OpenCV.

#include <string>

#include "procs/plots/figure.h"

namespace femservo::plots::testing {

struct PngStats {
  int width = 0;  ///< 0: could not be read
  int height = 0;
  double non_white_fraction = 0.0;  ///< of pixels with any channel below 250
};

PngStats ReadPngStats(const std::string& path);
/// Pixels within `tolerance` (per channel) of `colour`.
int CountPixelsNear(const std::string& path, Rgb colour, int tolerance);

}  // namespace femservo::plots::testing
