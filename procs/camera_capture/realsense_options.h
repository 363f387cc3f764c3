#pragma once
/// @file
/// The options of camera_capture's `realsense` backend (no librealsense
/// here: the config reads them in every build).

#include <string>

#include "common/name_value.h"

namespace femservo {

struct RealsenseOptions {
  std::string serial;             ///< "" = the first device found
  double frame_timeout = 0.1;     ///< s, one wait for a frame set
  double device_timeout = 1.0;    ///< s without a frame set: the device is lost, restart it
  double reconnect_period = 1.0;  ///< s between two restarts of a lost device

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(serial).Doc("the device's serial number (\"\": the first found)"));
    a->Visit(FEMSERVO_NVP(frame_timeout)
                 .Doc("s, one wait for a frame set (a timeout is a dropped frame)")
                 .Range(0.001, 5.0));
    a->Visit(FEMSERVO_NVP(device_timeout).Doc("s without a frame set: the device is taken as lost").Range(0.05, 60.0));
    a->Visit(FEMSERVO_NVP(reconnect_period).Doc("s between restarts of a lost device").Range(0.05, 60.0));
  }
};

}  // namespace femservo
