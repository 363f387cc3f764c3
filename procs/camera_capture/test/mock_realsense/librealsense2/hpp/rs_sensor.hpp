// Stand-in of librealsense2 <librealsense2/hpp/rs_sensor.hpp> and
// rs_options.hpp: rs2::sensor (its options) and rs2::depth_sensor.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "librealsense2/hpp/rs_types.hpp"

namespace rs2_mock {

/// A sensor of the mock device (stand-in for rs2_sensor).
struct SensorData {
  bool depth = false;
  std::map<rs2_option, float> options;
};

}  // namespace rs2_mock

namespace rs2 {

class sensor {
 public:
  sensor() = default;
  bool supports(rs2_option option) const { return s_ && s_->options.count(option) > 0; }
  float get_option(rs2_option option) const {
    if (!supports(option)) {
      throw invalid_value_error(
          rs2_create_error("object doesn't support option", "rs2_get_option", "", RS2_EXCEPTION_TYPE_INVALID_VALUE));
    }
    return s_->options.at(option);
  }
  operator bool() const { return s_ != nullptr; }
  template <class T>
  bool is() const {
    T extension(*this);
    return extension;
  }
  template <class T>
  T as() const {
    T extension(*this);
    return extension;
  }

  /// stand-in
  explicit sensor(std::shared_ptr<const rs2_mock::SensorData> s) : s_(std::move(s)) {}

 protected:
  std::shared_ptr<const rs2_mock::SensorData> s_;
};

class depth_sensor : public sensor {
 public:
  depth_sensor(sensor s) : sensor(s) {
    if (s_ && !s_->depth) s_.reset();
  }
  /// Depth in m of one depth unit (the sensor's RS2_OPTION_DEPTH_UNITS).
  float get_depth_scale() const { return get_option(RS2_OPTION_DEPTH_UNITS); }
  operator bool() const { return s_ != nullptr; }
};

}  // namespace rs2
