// BENCH viewer_update_hz: how often the viewer delivers a 450-node mesh and a
// 5,000-point cloud to a browser-side client (the npm @foxglove/ws-protocol
// client), fed faster than it sends: its configured rate raised to 200 Hz,
// the synthetic session published at 200 Hz. The lower of the two channels'
// rates is the figure. Needs node and the npm packages (scripts/install-deps).
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "tests/harness/process_harness.h"
#include "tests/viewer/synthetic_session.h"
#include "tests/viewer/viewer_test_util.h"

int main() {
  using namespace femservo::testing;
  const std::string url = UniqueLcmUrl();
  const int port = FreeTcpPort();
  TempDir dir;
  std::ofstream(dir.File("viewer.yaml")) << "rate: 200\n";
  TestNode test(url);
  Collector<femservo::heartbeat_t> heartbeats(test.node, "HEARTBEAT");
  auto rx = test.node.StartReceiving();
  TestProcess viewer({BinaryPath("femservo_viewer"), "--lcm-url", url, "--port", std::to_string(port), "--config",
                      dir.File("viewer.yaml")});
  if (!WaitForHeartbeat(heartbeats, "viewer", 20)) {
    std::fprintf(stderr, "viewer_bench: the viewer did not start\n%s\n", viewer.output().c_str());
    return 1;
  }
  SyntheticSession session;
  session.cloud_points = 5000;
  SessionPublisher publisher(test.node, session, 200.0);
  const nlohmann::json r = RunNodeScript("foxglove_client_check.js", "ws://127.0.0.1:" + std::to_string(port) + "/ 6");
  if (!r.contains("channels") || !r["errors"].empty()) {
    std::fprintf(stderr, "viewer_bench: client failed: %s\n", r.dump().c_str());
    return 1;
  }
  const double cloud_hz = r["channels"]["/femservo/cloud"]["rate_hz"];
  const double mesh_hz = r["channels"]["/femservo/mesh/nodes"]["rate_hz"];
  std::printf("BENCH viewer_update_hz %.1f Hz (450-node mesh %.1f Hz, 5000-point cloud %.1f Hz; fed at 200 Hz)\n",
              std::min(cloud_hz, mesh_hz), mesh_hz, cloud_hz);
  return 0;
}
