// The test's handle on the librealsense2 stand-in: what the mock device does,
// and what the code under test did to it. Not part of librealsense.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include <librealsense2/rs.hpp>

namespace rs2_mock {

/// One frame set the device delivers.
struct DeviceFrame {
  std::vector<uint8_t> color;   ///< rows packed in the delivered colour format (the request's)
  std::vector<uint16_t> depth;  ///< Z16 in the depth stream's own geometry
  /// Z16 in the colour geometry: what rs2::align(RS2_STREAM_COLOR) returns
  /// (empty: align resamples `depth` to the colour size, nearest pixel).
  std::vector<uint16_t> depth_aligned;
  double timestamp_ms = -1.0;  ///< < 0: the host's wall clock at delivery
  rs2_timestamp_domain domain = RS2_TIMESTAMP_DOMAIN_GLOBAL_TIME;
};

struct Script {
  // What the mock device is.
  bool connected = true;  ///< false: unplugged (start throws, waits time out)
  std::string name = "Intel RealSense D435 (stand-in)";
  std::string serial = "012345678901";
  rs2_intrinsics color{640,
                       480,
                       321.25f,
                       242.75f,
                       615.5f,
                       615.75f,
                       RS2_DISTORTION_INVERSE_BROWN_CONRADY,
                       {0.01f, -0.02f, 0.001f, 0.002f, 0.003f}};
  /// The depth stream's own geometry (another camera than the colour one:
  /// a wider field of view), hence rs2::align.
  rs2_intrinsics depth{640, 480, 318.5f, 238.25f, 385.0f, 385.0f, RS2_DISTORTION_BROWN_CONRADY, {0, 0, 0, 0, 0}};
  float depth_units = 0.001f;      ///< the depth sensor's RS2_OPTION_DEPTH_UNITS, m
  std::deque<DeviceFrame> frames;  ///< delivered in order; when empty, MakeFrame()
  int drop_next = 0;               ///< the next n waits time out (frames the device lost)
  /// While unplugged, try_wait_for_frames throws camera_disconnected_error
  /// (as a USB backend error surfaces) instead of returning false, which is
  /// what librealsense's pipeline does after its own reconnect fails.
  bool disconnect_throws = false;
  /// For a process test: unplug once after this many frames were delivered
  /// (-1: never), for `unplug_seconds` of wall time.
  long unplug_after_frames = -1;
  double unplug_seconds = 0.0;

  // What the code under test did.
  std::vector<StreamRequest> requests;  ///< of the last start
  std::string requested_serial;
  int starts = 0;         ///< successful pipeline starts
  int failed_starts = 0;  ///< starts refused (unplugged, unresolvable request)
  int stops = 0;
  bool streaming = false;
  rs2_stream align_to = RS2_STREAM_ANY;  ///< of the last align::process
  int aligned = 0;                       ///< frame sets aligned
  unsigned int last_timeout_ms = 0;
  int waits = 0;
  int timeouts = 0;
  unsigned long long delivered = 0;
};

/// The global script (one mock device per process). On first use it applies
/// $FEMSERVO_RS2_MOCK, "key=value,..." with keys unplug_after_frames,
/// unplug_seconds, depth_units, disconnect_throws (0/1), so a process test
/// can script the device of a real binary.
Script& script();
/// Resets the script to its defaults (the environment is not read again).
void Reset();
/// The synthetic frame `number`: a colour gradient and a plane 0.5 m away.
DeviceFrame MakeFrame(const Script& s, unsigned long long number);

}  // namespace rs2_mock
