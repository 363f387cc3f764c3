#include "procs/viewer/foxglove_server.h"

#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace femservo::viewer {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using nlohmann::json;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr uint8_t kMessageData = 0x01;
constexpr long kFlushPeriodMs = 10;  // retries frames held back by a full socket

struct Channel {
  std::string topic;
  std::string schema_name;
  std::string schema;
  bool latched = false;
  bool has_last = false;
  uint64_t last_timestamp = 0;
  std::string last_payload;
};

struct Client {
  WsServer::connection_ptr con;
  std::map<uint32_t, uint32_t> subscriptions;     // subscription id -> channel id
  std::map<uint32_t, std::string> client_topics;  // client channel id -> topic
  std::deque<std::string> queue;                  // binary frames not yet handed to the socket
};

void PutLe(std::string* s, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

std::string Frame(uint32_t subscription, uint64_t timestamp_ns, const std::string& payload) {
  std::string f;
  f.reserve(13 + payload.size());
  f.push_back(static_cast<char>(kMessageData));
  PutLe(&f, subscription, 4);
  PutLe(&f, timestamp_ns, 8);
  f += payload;
  return f;
}

json ChannelJson(uint32_t id, const Channel& c) {
  return {{"id", id},           {"topic", c.topic},
          {"encoding", "json"}, {"schemaName", c.schema_name},
          {"schema", c.schema}, {"schemaEncoding", "jsonschema"}};
}

}  // namespace

class FoxgloveServer::Impl {
 public:
  Impl(const ServerOptions& options, HttpHandler http, ClientMessageHandler on_client_message)
      : options_(options), http_(std::move(http)), on_client_message_(std::move(on_client_message)) {
    server_.clear_access_channels(websocketpp::log::alevel::all);
    server_.clear_error_channels(websocketpp::log::elevel::all);
    server_.init_asio();
    server_.set_reuse_addr(true);
    server_.set_max_message_size(1 << 16);  // a client sends small JSON; anything larger is closed
    server_.set_max_http_body_size(4096);
    server_.set_validate_handler([this](Hdl h) { return Validate(h); });
    server_.set_http_handler([this](Hdl h) { ServeHttp(h); });
    server_.set_open_handler([this](Hdl h) { OnOpen(h); });
    server_.set_close_handler([this](Hdl h) { OnClose(h); });
    server_.set_fail_handler([this](Hdl h) { OnClose(h); });
    server_.set_message_handler([this](Hdl h, WsServer::message_ptr m) { OnMessage(h, m); });
    websocketpp::lib::asio::error_code bad_address;
    const auto address = websocketpp::lib::asio::ip::make_address(options_.bind_address, bad_address);
    websocketpp::lib::error_code ec;
    if (bad_address) {
      throw std::runtime_error("bind_address '" + options_.bind_address + "': " + bad_address.message());
    }
    server_.listen(websocketpp::lib::asio::ip::tcp::endpoint(address, static_cast<uint16_t>(options_.port)), ec);
    if (!ec) server_.start_accept(ec);
    if (ec) {
      throw std::runtime_error("cannot listen on " + options_.bind_address + ":" + std::to_string(options_.port) +
                               ": " + ec.message());
    }
    ArmTimer();
    thread_ = std::thread([this] { server_.run(); });
  }

  ~Impl() {
    server_.get_io_service().post([this] {
      websocketpp::lib::error_code ec;
      server_.stop_listening(ec);
      server_.stop();
    });
    thread_.join();
  }

  uint32_t AddChannel(const std::string& topic, const std::string& schema_name, const std::string& schema,
                      bool latched) {
    std::lock_guard<std::mutex> lock(mutex_);
    const uint32_t id = next_channel_++;
    Channel c;
    c.topic = topic;
    c.schema_name = schema_name;
    c.schema = schema;
    c.latched = latched;
    channels_[id] = c;
    const std::string advertise = json{{"op", "advertise"}, {"channels", json::array({ChannelJson(id, c)})}}.dump();
    for (auto& kv : clients_) SendText(kv.second, advertise);
    return id;
  }

  bool HasSubscribers(uint32_t channel) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& kv : clients_) {
      for (const auto& s : kv.second.subscriptions) {
        if (s.second == channel) return true;
      }
    }
    return false;
  }

  void Publish(uint32_t channel, uint64_t timestamp_ns, const std::string& payload) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = channels_.find(channel);
      if (it == channels_.end()) return;
      if (it->second.latched) {
        it->second.has_last = true;
        it->second.last_timestamp = timestamp_ns;
        it->second.last_payload = payload;
      }
      for (auto& kv : clients_) {
        for (const auto& s : kv.second.subscriptions) {
          if (s.second == channel) Enqueue(kv.second, Frame(s.first, timestamp_ns, payload));
        }
      }
    }
    if (!flush_posted_.exchange(true)) {
      server_.get_io_service().post([this] {
        flush_posted_.store(false);
        Flush();
      });
    }
  }

  int port() const {
    websocketpp::lib::asio::error_code ec;
    auto endpoint = const_cast<WsServer&>(server_).get_local_endpoint(ec);
    return ec ? -1 : endpoint.port();
  }

  ServerStats stats() const {
    ServerStats s;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      s.clients = static_cast<int64_t>(clients_.size());
    }
    s.connections = connections_.load();
    s.frames_sent = frames_sent_.load();
    s.frames_dropped = frames_dropped_.load();
    s.bad_client_messages = bad_client_messages_.load();
    s.bytes_sent = bytes_sent_.load();
    return s;
  }

 private:
  bool Validate(Hdl h) {
    WsServer::connection_ptr con = server_.get_con_from_hdl(h);
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == kSubprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    }
    bad_client_messages_.fetch_add(1);
    return false;  // a WebSocket without the protocol's subprotocol: 400
  }

  void ServeHttp(Hdl h) {
    WsServer::connection_ptr con = server_.get_con_from_hdl(h);
    std::string path = con->get_resource();
    path = path.substr(0, path.find('?'));
    HttpFile file;
    if (http_ && http_(path, &file)) {
      con->set_status(websocketpp::http::status_code::ok);
      con->append_header("Content-Type", file.content_type);
      con->append_header("Cache-Control", "no-cache");
      con->set_body(file.body);
    } else {
      con->set_status(websocketpp::http::status_code::not_found);
      con->append_header("Content-Type", "text/plain");
      con->set_body("not found: " + path.substr(0, 200) + "\n");
    }
  }

  void OnOpen(Hdl h) {
    std::lock_guard<std::mutex> lock(mutex_);
    connections_.fetch_add(1);
    Client& c = clients_[h];
    c.con = server_.get_con_from_hdl(h);
    json caps = json::array();
    if (options_.client_publish) caps.push_back("clientPublish");
    SendText(c, json{{"op", "serverInfo"},
                     {"name", options_.name},
                     {"capabilities", caps},
                     {"supportedEncodings", json::array({"json"})},
                     {"metadata", json::object()},
                     {"sessionId", std::to_string(connections_.load())}}
                    .dump());
    json list = json::array();
    for (const auto& kv : channels_) list.push_back(ChannelJson(kv.first, kv.second));
    SendText(c, json{{"op", "advertise"}, {"channels", list}}.dump());
  }

  void OnClose(Hdl h) {
    std::lock_guard<std::mutex> lock(mutex_);
    clients_.erase(h);
  }

  void OnMessage(Hdl h, WsServer::message_ptr m) {
    std::string topic;
    std::string payload;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = clients_.find(h);
      if (it == clients_.end()) return;
      std::string error;
      if (m->get_opcode() == websocketpp::frame::opcode::text) {
        error = HandleJson(it->second, m->get_payload());
      } else {
        error = HandleBinary(it->second, m->get_payload(), &topic, &payload);
      }
      if (!error.empty()) {
        bad_client_messages_.fetch_add(1);
        SendText(it->second, json{{"op", "status"}, {"level", 2}, {"message", error.substr(0, 300)}}.dump());
        return;
      }
    }
    if (!topic.empty() && on_client_message_) on_client_message_(topic, payload);
  }

  // Returns "" or what was wrong with the message.
  std::string HandleJson(Client& c, const std::string& text) {
    const json msg = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (msg.is_discarded() || !msg.is_object()) return "not a JSON object";
    const auto op = msg.find("op");
    if (op == msg.end() || !op->is_string()) return "no op";
    try {
      if (*op == "subscribe") {
        for (const json& s : msg.at("subscriptions")) {
          const uint32_t id = s.at("id").get<uint32_t>();
          const uint32_t channel = s.at("channelId").get<uint32_t>();
          auto ch = channels_.find(channel);
          if (ch == channels_.end()) return "subscribe: no channel " + std::to_string(channel);
          c.subscriptions[id] = channel;
          if (ch->second.latched && ch->second.has_last) {
            Enqueue(c, Frame(id, ch->second.last_timestamp, ch->second.last_payload));
          }
        }
      } else if (*op == "unsubscribe") {
        for (const json& id : msg.at("subscriptionIds")) c.subscriptions.erase(id.get<uint32_t>());
      } else if (*op == "advertise") {
        if (!options_.client_publish) return "clientPublish is not a capability of this server";
        for (const json& ch : msg.at("channels")) {
          c.client_topics[ch.at("id").get<uint32_t>()] = ch.at("topic").get<std::string>();
        }
      } else if (*op == "unadvertise") {
        for (const json& id : msg.at("channelIds")) c.client_topics.erase(id.get<uint32_t>());
      } else {
        return "unsupported op '" + op->get<std::string>() + "'";
      }
    } catch (const json::exception& e) {
      return std::string(op->get<std::string>()) + ": " + e.what();
    }
    return "";
  }

  std::string HandleBinary(Client& c, const std::string& data, std::string* topic, std::string* payload) {
    if (data.size() < 5 || static_cast<uint8_t>(data[0]) != kMessageData) return "binary message: not MESSAGE_DATA";
    uint32_t id = 0;
    for (int i = 0; i < 4; ++i) id |= static_cast<uint32_t>(static_cast<uint8_t>(data[1 + i])) << (8 * i);
    auto it = c.client_topics.find(id);
    if (it == c.client_topics.end()) return "binary message on unadvertised client channel " + std::to_string(id);
    *topic = it->second;
    *payload = data.substr(5);
    return "";
  }

  void Enqueue(Client& c, std::string frame) {
    c.queue.push_back(std::move(frame));
    while (c.queue.size() > static_cast<size_t>(options_.queue_frames)) {
      c.queue.pop_front();
      frames_dropped_.fetch_add(1);
    }
  }

  void SendText(Client& c, const std::string& text) {
    c.con->send(text, websocketpp::frame::opcode::text);  // an error: the connection is closing
  }

  // On the server's thread: hands queued frames to sockets that have room.
  void Flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& kv : clients_) {
      Client& c = kv.second;
      while (!c.queue.empty() && c.con->get_buffered_amount() < options_.buffered_bytes) {
        if (c.con->send(c.queue.front().data(), c.queue.front().size(), websocketpp::frame::opcode::binary)) break;
        frames_sent_.fetch_add(1);
        bytes_sent_.fetch_add(static_cast<int64_t>(c.queue.front().size()));
        c.queue.pop_front();
      }
    }
  }

  void ArmTimer() {
    server_.set_timer(kFlushPeriodMs, [this](const websocketpp::lib::error_code& ec) {
      if (ec) return;
      Flush();
      ArmTimer();
    });
  }

  const ServerOptions options_;
  HttpHandler http_;
  ClientMessageHandler on_client_message_;
  WsServer server_;
  mutable std::mutex mutex_;
  std::map<uint32_t, Channel> channels_;
  uint32_t next_channel_ = 1;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients_;
  std::atomic<bool> flush_posted_{false};
  std::atomic<int64_t> connections_{0};
  std::atomic<int64_t> frames_sent_{0};
  std::atomic<int64_t> frames_dropped_{0};
  std::atomic<int64_t> bad_client_messages_{0};
  std::atomic<int64_t> bytes_sent_{0};
  std::thread thread_;
};

FoxgloveServer::FoxgloveServer(const ServerOptions& options, HttpHandler http, ClientMessageHandler on_client_message)
    : impl_(std::make_unique<Impl>(options, std::move(http), std::move(on_client_message))) {}
FoxgloveServer::~FoxgloveServer() = default;
uint32_t FoxgloveServer::AddChannel(const std::string& topic, const std::string& schema_name,
                                    const std::string& json_schema, bool latched) {
  return impl_->AddChannel(topic, schema_name, json_schema, latched);
}
bool FoxgloveServer::HasSubscribers(uint32_t channel) const { return impl_->HasSubscribers(channel); }
void FoxgloveServer::Publish(uint32_t channel, uint64_t timestamp_ns, const std::string& payload) {
  impl_->Publish(channel, timestamp_ns, payload);
}
int FoxgloveServer::port() const { return impl_->port(); }
ServerStats FoxgloveServer::stats() const { return impl_->stats(); }

}  // namespace femservo::viewer
