#include "procs/viewer/viewer_node.h"

#include "femservo/heartbeat_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/data_files.h"
#include "procs/runtime/wire_schema.h"
#include "procs/viewer/foxglove_messages.h"

namespace femservo::viewer {
namespace {

// A folder of the installed tree (share/femservo/...) or of the source tree.
std::string OrDefault(const std::string& value, const char* relative) {
  if (!value.empty()) return value;
  const std::string found = FindDataFile(relative);
  return found.empty() ? std::string(FEMSERVO_SOURCE_DIR) + "/" + relative : found;
}

ServerOptions Options(const ViewerConfig& c, const ViewerArgs& args, const std::string& name) {
  ServerOptions o;
  o.bind_address = c.bind_address;
  o.port = args.port > 0 ? args.port : c.port;
  o.name = name;
  o.queue_frames = c.client_queue_frames;
  o.buffered_bytes = static_cast<size_t>(c.client_buffered_bytes);
  o.client_publish = !args.log.empty();  // the page's timeline commands
  return o;
}

}  // namespace

ViewerProcess::ViewerProcess(const ViewerConfig& config, const ViewerArgs& args, ProcessContext& ctx)
    : config_(config),
      ctx_(ctx),
      files_(OrDefault(config.web_root, "procs/viewer/web"),
             OrDefault(config.modules_dir, "third_party/npm/node_modules")),
      player_(args.log.empty() ? nullptr : std::make_unique<LogPlayer>(args.log, inputs_)),
      server_(
          Options(config, args, ctx.args.name),
          [this](const std::string& path, HttpFile* out) { return files_.Get(path, out); },
          [this](const std::string& topic, const std::string& payload) { OnClientMessage(topic, payload); }),
      publisher_(config, server_),
      loop_(ctx.clock, 1.0 / config.rate, ctx.stop) {
  if (player_) {
    playback_channel_ =
        server_.AddChannel("/femservo/playback", "femservo.PlaybackState", JsonSchema("femservo.PlaybackState"));
  }
  spdlog::info("viewer: http://{}:{}/ ({}; Foxglove WebSocket protocol on the same port)",
               config.bind_address == "0.0.0.0" ? "localhost" : config.bind_address, server_.port(),
               player_ ? "playing " + player_->path() : "live, on " + ctx.node.url());
}

void ViewerProcess::Reject(const std::string& channel, const std::string& why) {
  ctx_.health.rejected.fetch_add(1);
  int64_t suppressed = 0;
  if (reject_log_.Allow(&suppressed)) {
    spdlog::warn("rejected a {} message: {} ({} more suppressed)", channel, why, suppressed);
  }
}

void ViewerProcess::Subscribe() {
  if (player_) return;  // a log, not the network
  for (const std::string& name : ViewedChannels()) {
    const wire::TypeSchema* type = wire::FindType(channels::FindChannel(name)->type);
    ctx_.node.SubscribeChecked(name, *type, [this](const lcm::ReceiveBuffer& rbuf, const std::string& channel) {
      const std::string err = inputs_.Ingest(channel, rbuf.data, rbuf.data_size);
      if (err.empty()) {
        ctx_.health.received.fetch_add(1);
      } else {
        Reject(channel, err);
      }
    });
  }
}

void ViewerProcess::OnClientMessage(const std::string& topic, const std::string& payload) {
  if (topic != "/femservo/playback/control" || !player_) return;
  const std::string err = player_->Command(payload);
  if (!err.empty()) spdlog::warn("viewer: {}", err);
}

int ViewerProcess::Run() {
  ctx_.health.state.store(heartbeat_t::STATE_RUNNING);
  int64_t last_dropped = 0;
  loop_.Run([&](int64_t, double) {
    if (player_) {
      bool rewound = false;
      const int64_t bad = player_->Advance(MonotonicSeconds(), &rewound);
      if (bad > 0) ctx_.health.rejected.fetch_add(bad);
      if (rewound) publisher_.Reset();
      const PlaybackState p = player_->state();
      server_.Publish(playback_channel_, static_cast<uint64_t>(p.t * 1e9),
                      json{{"t", p.t},
                           {"start", p.start},
                           {"end", p.end},
                           {"playing", p.playing},
                           {"speed", p.speed},
                           {"log", player_->path()}}
                          .dump());
    }
    const ServerStats st = server_.stats();
    ctx_.health.dropped.fetch_add(st.frames_dropped - last_dropped);
    last_dropped = st.frames_dropped;
    const int n = publisher_.Publish(inputs_.Take(), ctx_.health.rejected.load(), st.frames_dropped);
    ctx_.health.published.fetch_add(n);
    ctx_.health.SetDetail("port " + std::to_string(server_.port()) + ", " + std::to_string(st.clients) + " clients, " +
                          std::to_string(st.frames_dropped) + " frames dropped, " +
                          std::to_string(st.bad_client_messages) + " bad client messages");
  });
  return 0;
}

}  // namespace femservo::viewer
