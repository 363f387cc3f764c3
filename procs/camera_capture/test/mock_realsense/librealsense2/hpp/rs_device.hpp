// Stand-in of librealsense2 <librealsense2/hpp/rs_device.hpp>: rs2::device,
// its camera info and sensors.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "librealsense2/hpp/rs_sensor.hpp"

namespace rs2_mock {

/// The mock device's identity and sensors (stand-in for rs2_device).
struct DeviceData {
  std::map<rs2_camera_info, std::string> info;
  std::vector<std::shared_ptr<const SensorData>> sensors;
};

}  // namespace rs2_mock

namespace rs2 {

class device {
 public:
  device() = default;
  std::vector<sensor> query_sensors() const {
    std::vector<sensor> out;
    if (d_) {
      for (const auto& s : d_->sensors) out.emplace_back(s);
    }
    return out;
  }
  template <class T>
  T first() const {
    for (auto&& s : query_sensors()) {
      if (auto t = s.as<T>()) return t;
    }
    throw error("Could not find requested sensor type!");
  }
  bool supports(rs2_camera_info info) const { return d_ && d_->info.count(info) > 0; }
  const char* get_info(rs2_camera_info info) const {
    if (!supports(info)) {
      throw invalid_value_error(
          rs2_create_error("info not supported", "rs2_get_device_info", "", RS2_EXCEPTION_TYPE_INVALID_VALUE));
    }
    return d_->info.at(info).c_str();
  }
  operator bool() const { return d_ != nullptr; }

  /// stand-in
  explicit device(std::shared_ptr<const rs2_mock::DeviceData> d) : d_(std::move(d)) {}

 private:
  std::shared_ptr<const rs2_mock::DeviceData> d_;
};

}  // namespace rs2
