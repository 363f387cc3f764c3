#include "perception/camera_intrinsics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace femservo::perception {

void CameraIntrinsics::Validate() const {
  if (width_px < 1 || width_px > 8192 || height_px < 1 || height_px > 8192) {
    throw std::invalid_argument("image size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                                " px is outside [1, 8192]");
  }
  if (!(std::isfinite(fx_px) && fx_px > 0.0) || !(std::isfinite(fy_px) && fy_px > 0.0)) {
    throw std::invalid_argument("focal lengths fx " + std::to_string(fx_px) + ", fy " + std::to_string(fy_px) +
                                " px must be finite and > 0");
  }
  if (!std::isfinite(cx_px) || !std::isfinite(cy_px)) {
    throw std::invalid_argument("principal point must be finite");
  }
}

CameraIntrinsics D435Intrinsics() { return CameraIntrinsics{}; }

}  // namespace femservo::perception
