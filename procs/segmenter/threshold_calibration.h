#pragma once
/// @file
/// `femservo_segmenter --calibrate FRAME --roi x,y,w,h [--write CFG]`:
/// proposes HSV thresholds from a sample frame and a region on the object.

#include <string>

namespace femservo {

/// Reads the colour image `frame_path` (PNG/JPEG, as saved by any viewer or
/// femservo dump), proposes thresholds from `roi` ("x,y,w,h" in px), prints
/// them with the fraction of the image they select, and writes them to
/// `write_path` (key hsv) when not empty. Returns the exit code: 0, or 2 for
/// an unreadable frame or a bad roi (the reason on stderr).
int RunThresholdCalibration(const std::string& frame_path, const std::string& roi, const std::string& write_path);

}  // namespace femservo
