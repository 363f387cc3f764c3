// Stand-in of librealsense2 <librealsense2/h/rs_types.h> (and the enums of
// rs_sensor.h, rs_frame.h, rs_option.h, rs_config.h) for the subset femservo
// uses; see ../../README.md. Same names, values and order as librealsense 2.5x.
#pragma once

#define RS2_DEFAULT_TIMEOUT 15000

typedef enum rs2_stream {
  RS2_STREAM_ANY,
  RS2_STREAM_DEPTH,
  RS2_STREAM_COLOR,
  RS2_STREAM_INFRARED,
  RS2_STREAM_FISHEYE,
  RS2_STREAM_GYRO,
  RS2_STREAM_ACCEL,
  RS2_STREAM_GPIO,
  RS2_STREAM_POSE,
  RS2_STREAM_CONFIDENCE,
  RS2_STREAM_COUNT
} rs2_stream;

typedef enum rs2_format {
  RS2_FORMAT_ANY,
  RS2_FORMAT_Z16,
  RS2_FORMAT_DISPARITY16,
  RS2_FORMAT_XYZ32F,
  RS2_FORMAT_YUYV,
  RS2_FORMAT_RGB8,
  RS2_FORMAT_BGR8,
  RS2_FORMAT_RGBA8,
  RS2_FORMAT_BGRA8,
  RS2_FORMAT_Y8,
  RS2_FORMAT_Y16,
  RS2_FORMAT_COUNT
} rs2_format;

typedef enum rs2_timestamp_domain {
  RS2_TIMESTAMP_DOMAIN_HARDWARE_CLOCK,
  RS2_TIMESTAMP_DOMAIN_SYSTEM_TIME,
  RS2_TIMESTAMP_DOMAIN_GLOBAL_TIME,
  RS2_TIMESTAMP_DOMAIN_COUNT
} rs2_timestamp_domain;

typedef enum rs2_distortion {
  RS2_DISTORTION_NONE,
  RS2_DISTORTION_MODIFIED_BROWN_CONRADY,
  RS2_DISTORTION_INVERSE_BROWN_CONRADY,
  RS2_DISTORTION_FTHETA,
  RS2_DISTORTION_BROWN_CONRADY,
  RS2_DISTORTION_KANNALA_BRANDT4,
  RS2_DISTORTION_COUNT
} rs2_distortion;

const char* rs2_distortion_to_string(rs2_distortion distortion);

typedef struct rs2_intrinsics {
  int width;
  int height;
  float ppx;
  float ppy;
  float fx;
  float fy;
  rs2_distortion model;
  float coeffs[5];
} rs2_intrinsics;

typedef enum rs2_option {
  RS2_OPTION_BACKLIGHT_COMPENSATION,
  RS2_OPTION_BRIGHTNESS,
  RS2_OPTION_CONTRAST,
  RS2_OPTION_EXPOSURE,
  RS2_OPTION_GAIN,
  RS2_OPTION_GAMMA,
  RS2_OPTION_HUE,
  RS2_OPTION_SATURATION,
  RS2_OPTION_SHARPNESS,
  RS2_OPTION_WHITE_BALANCE,
  RS2_OPTION_ENABLE_AUTO_EXPOSURE,
  RS2_OPTION_ENABLE_AUTO_WHITE_BALANCE,
  RS2_OPTION_VISUAL_PRESET,
  RS2_OPTION_LASER_POWER,
  RS2_OPTION_ACCURACY,
  RS2_OPTION_MOTION_RANGE,
  RS2_OPTION_FILTER_OPTION,
  RS2_OPTION_CONFIDENCE_THRESHOLD,
  RS2_OPTION_EMITTER_ENABLED,
  RS2_OPTION_FRAMES_QUEUE_SIZE,
  RS2_OPTION_TOTAL_FRAME_DROPS,
  RS2_OPTION_AUTO_EXPOSURE_MODE,
  RS2_OPTION_POWER_LINE_FREQUENCY,
  RS2_OPTION_ASIC_TEMPERATURE,
  RS2_OPTION_ERROR_POLLING_ENABLED,
  RS2_OPTION_PROJECTOR_TEMPERATURE,
  RS2_OPTION_OUTPUT_TRIGGER_ENABLED,
  RS2_OPTION_MOTION_MODULE_TEMPERATURE,
  RS2_OPTION_DEPTH_UNITS,
  RS2_OPTION_COUNT
} rs2_option;

typedef enum rs2_camera_info {
  RS2_CAMERA_INFO_NAME,
  RS2_CAMERA_INFO_SERIAL_NUMBER,
  RS2_CAMERA_INFO_FIRMWARE_VERSION,
  RS2_CAMERA_INFO_COUNT
} rs2_camera_info;

typedef enum rs2_exception_type {
  RS2_EXCEPTION_TYPE_UNKNOWN,
  RS2_EXCEPTION_TYPE_CAMERA_DISCONNECTED,
  RS2_EXCEPTION_TYPE_BACKEND,
  RS2_EXCEPTION_TYPE_INVALID_VALUE,
  RS2_EXCEPTION_TYPE_WRONG_API_CALL_SEQUENCE,
  RS2_EXCEPTION_TYPE_NOT_IMPLEMENTED,
  RS2_EXCEPTION_TYPE_DEVICE_IN_RECOVERY_MODE,
  RS2_EXCEPTION_TYPE_IO,
  RS2_EXCEPTION_TYPE_COUNT
} rs2_exception_type;

typedef struct rs2_error rs2_error;

rs2_error* rs2_create_error(const char* what, const char* name, const char* args, rs2_exception_type type);
rs2_exception_type rs2_get_librealsense_exception_type(const rs2_error* error);
const char* rs2_get_failed_function(const rs2_error* error);
const char* rs2_get_failed_args(const rs2_error* error);
const char* rs2_get_error_message(const rs2_error* error);
void rs2_free_error(rs2_error* error);
