// Stand-in of librealsense2 <librealsense2/hpp/rs_types.hpp>: rs2::error and
// its hierarchy, as librealsense declares them.
#pragma once

#include <stdexcept>
#include <string>

#include "librealsense2/h/rs_types.h"

namespace rs2 {

class error : public std::runtime_error {
  std::string function, args;
  rs2_exception_type type;

 public:
  explicit error(rs2_error* err) : std::runtime_error(rs2_get_error_message(err)) {
    function = rs2_get_failed_function(err) != nullptr ? rs2_get_failed_function(err) : std::string();
    args = rs2_get_failed_args(err) != nullptr ? rs2_get_failed_args(err) : std::string();
    type = rs2_get_librealsense_exception_type(err);
    rs2_free_error(err);
  }
  explicit error(const std::string& message) : std::runtime_error(message.c_str()) {
    function = "";
    args = "";
    type = RS2_EXCEPTION_TYPE_UNKNOWN;
  }
  const std::string& get_failed_function() const { return function; }
  const std::string& get_failed_args() const { return args; }
  rs2_exception_type get_type() const { return type; }

  static void handle(rs2_error* e);
};

#define RS2_ERROR_CLASS(name, base)                   \
  class name : public base {                          \
   public:                                            \
    explicit name(rs2_error* e) noexcept : base(e) {} \
  }

RS2_ERROR_CLASS(recoverable_error, error);
RS2_ERROR_CLASS(unrecoverable_error, error);
RS2_ERROR_CLASS(camera_disconnected_error, unrecoverable_error);
RS2_ERROR_CLASS(backend_error, unrecoverable_error);
RS2_ERROR_CLASS(device_in_recovery_mode_error, unrecoverable_error);
RS2_ERROR_CLASS(invalid_value_error, recoverable_error);
RS2_ERROR_CLASS(wrong_api_call_sequence_error, recoverable_error);
RS2_ERROR_CLASS(not_implemented_error, recoverable_error);
#undef RS2_ERROR_CLASS

inline void error::handle(rs2_error* e) {
  if (e) {
    switch (rs2_get_librealsense_exception_type(e)) {
      case RS2_EXCEPTION_TYPE_CAMERA_DISCONNECTED: throw camera_disconnected_error(e);
      case RS2_EXCEPTION_TYPE_BACKEND: throw backend_error(e);
      case RS2_EXCEPTION_TYPE_INVALID_VALUE: throw invalid_value_error(e);
      case RS2_EXCEPTION_TYPE_WRONG_API_CALL_SEQUENCE: throw wrong_api_call_sequence_error(e);
      case RS2_EXCEPTION_TYPE_NOT_IMPLEMENTED: throw not_implemented_error(e);
      case RS2_EXCEPTION_TYPE_DEVICE_IN_RECOVERY_MODE: throw device_in_recovery_mode_error(e);
      default: throw error(e);
    }
  }
}

}  // namespace rs2
