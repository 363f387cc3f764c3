#pragma once
/// @file
/// Config of femservo_viewer: where it serves the page and the Foxglove
/// WebSocket protocol, how much it sends, and where the page's files are.

#include <string>

#include "common/name_value.h"
#include "procs/runtime/config_archive.h"

namespace femservo {

struct ViewerConfig {
  /// TCP port of the page (http://host:port/) and of the Foxglove WebSocket
  /// protocol (ws://host:port/), one port for both.
  int port = 8765;
  /// Address to listen on ("0.0.0.0": every interface, so another host's
  /// browser can open it; "127.0.0.1": this host only).
  std::string bind_address = "0.0.0.0";
  /// Rate at which the newest state of each channel is sent, Hz.
  double rate = 30.0;
  /// OBJECT_CLOUD is decimated to at most this many points (every k-th point,
  /// k = ceil(n / cloud_max_points)).
  int cloud_max_points = 5000;
  /// A client's queue of frames not yet handed to its socket; when full the
  /// oldest is dropped (and counted), so a slow or stalled browser costs a
  /// bounded amount of memory and never slows the others.
  int client_queue_frames = 64;
  /// Bytes a client's socket may hold unsent before frames wait in its queue.
  int client_buffered_bytes = 2000000;
  /// Folder of the page (index.html, *.js); "" = procs/viewer/web of the source tree.
  std::string web_root;
  /// Folder of the npm packages the page loads (three, @foxglove/ws-protocol,
  /// eventemitter3), installed by scripts/install-deps; "" = third_party/npm/node_modules.
  std::string modules_dir;
  /// Depth of the drawn camera frustum, m, and its horizontal field of view, rad.
  double frustum_depth = 0.25;
  double frustum_hfov = 1.2;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(port).Doc("TCP port of the page and the Foxglove WebSocket protocol").Range(1, 65535));
    a->Visit(FEMSERVO_NVP(bind_address).Doc("address to listen on (0.0.0.0: every interface)").NonEmpty());
    a->Visit(FEMSERVO_NVP(rate).Doc("Hz, newest state of each channel sent at most this often").Range(1.0, 1000.0));
    a->Visit(FEMSERVO_NVP(cloud_max_points).Doc("OBJECT_CLOUD decimated to at most this many points").Range(1, 1e6));
    a->Visit(FEMSERVO_NVP(client_queue_frames)
                 .Doc("frames queued per client; the oldest dropped when full")
                 .Range(1, 10000));
    a->Visit(FEMSERVO_NVP(client_buffered_bytes).Doc("bytes a client's socket may hold unsent").Range(1e4, 1e9));
    a->Visit(FEMSERVO_NVP(web_root).Doc("folder of the page (\"\": procs/viewer/web of the source tree)"));
    a->Visit(FEMSERVO_NVP(modules_dir).Doc("npm packages of the page (\"\": third_party/npm/node_modules)"));
    a->Visit(FEMSERVO_NVP(frustum_depth).Doc("m, depth of the drawn camera frustum").Range(0.01, 10.0));
    a->Visit(FEMSERVO_NVP(frustum_hfov).Doc("rad, horizontal field of view of the drawn frustum").Range(0.1, 3.0));
  }
};

}  // namespace femservo
