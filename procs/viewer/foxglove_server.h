#pragma once
/// @file
/// A server of the Foxglove WebSocket protocol (foxglove.websocket.v1) that
/// also serves static files over HTTP on the same port.
///
/// Protocol (https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md):
/// on connect the server sends `serverInfo` and `advertise` (JSON text); a
/// client sends `subscribe` / `unsubscribe` (JSON) and may, with the
/// clientPublish capability, `advertise` its own channels and send binary
/// MESSAGE_DATA frames on them. The server sends each message of a
/// subscribed channel as a binary frame: opcode 0x01, uint32 LE subscription
/// id, uint64 LE timestamp (ns), payload (here JSON, schemas in JSON Schema).
///
/// Bounded: each client has a queue of at most `queue_frames` frames; a frame
/// is handed to its socket only while the socket holds fewer than
/// `buffered_bytes` unsent bytes, and a full queue drops its oldest frame
/// (counted). A client that never reads therefore costs at most
/// queue_frames frames plus buffered_bytes, and never blocks Publish or the
/// other clients. A malformed client message is counted and answered with a
/// status message, never fatal.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace femservo::viewer {

struct ServerOptions {
  std::string bind_address = "0.0.0.0";
  int port = 8765;  ///< 0: any free port (see port())
  std::string name = "femservo_viewer";
  int queue_frames = 64;
  size_t buffered_bytes = 2000000;
  bool client_publish = false;  ///< advertise the clientPublish capability (JSON)
};

/// An HTTP response: status 200 with a body, or 404 when nullopt.
struct HttpFile {
  std::string content_type;
  std::string body;
};
using HttpHandler = std::function<bool(const std::string& path, HttpFile* out)>;

/// A message a client published on one of its advertised channels.
using ClientMessageHandler = std::function<void(const std::string& topic, const std::string& payload)>;

struct ServerStats {
  int64_t clients = 0;         ///< connected now
  int64_t connections = 0;     ///< ever opened
  int64_t frames_sent = 0;     ///< handed to sockets
  int64_t frames_dropped = 0;  ///< oldest frames dropped from full queues
  int64_t bad_client_messages = 0;
  int64_t bytes_sent = 0;
};

class FoxgloveServer {
 public:
  /// Listens at once; throws std::runtime_error naming the address and port
  /// when it cannot.
  FoxgloveServer(const ServerOptions& options, HttpHandler http, ClientMessageHandler on_client_message);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  /// Adds a channel, advertised to clients connected now and later; its id.
  /// `latched`: the last message is kept and sent to each new subscriber.
  uint32_t AddChannel(const std::string& topic, const std::string& schema_name, const std::string& json_schema,
                      bool latched = false);
  /// True when some client subscribes to `channel` (so it is worth encoding).
  bool HasSubscribers(uint32_t channel) const;
  /// Queues `payload` to every subscriber of `channel`; thread-safe, never blocks on a client.
  void Publish(uint32_t channel, uint64_t timestamp_ns, const std::string& payload);

  int port() const;
  ServerStats stats() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace femservo::viewer
