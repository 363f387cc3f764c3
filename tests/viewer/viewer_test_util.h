#pragma once
/// @file
/// What the viewer's process tests share: a free TCP port, running a Node
/// script for its one JSON line, a process's resident memory, a raw
/// WebSocket client that can stop reading, and a publisher of the synthetic
/// session on LCM.

#include <atomic>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "procs/runtime/lcm_node.h"
#include "tests/viewer/synthetic_session.h"

namespace femservo::testing {

int FreeTcpPort();
/// Runs `node SCRIPT ARGS` (tests/viewer/SCRIPT) and parses the last line it
/// prints as JSON; fails (throws) with its output when it does not.
nlohmann::json RunNodeScript(const std::string& script, const std::string& args);
/// VmRSS of `pid`, kB (-1 when unknown).
long RssKb(int pid);

/// A WebSocket client on a raw socket: the handshake with the Foxglove
/// subprotocol, masked text frames, and nothing read after the handshake.
class RawWsClient {
 public:
  explicit RawWsClient(int port);  ///< throws when the handshake fails
  ~RawWsClient();
  void SendText(const std::string& text);

 private:
  int fd_ = -1;
};

/// Publishes the synthetic session on `node` at `rate` Hz (FEM_STATE, cloud,
/// features, model, status, robot; TASK every 30th time) until destroyed.
class SessionPublisher {
 public:
  SessionPublisher(LcmNode& node, const SyntheticSession& session, double rate = 30.0);
  ~SessionPublisher();

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace femservo::testing
