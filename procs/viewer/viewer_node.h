#pragma once
/// @file
/// femservo_viewer's parts: the inputs (live LCM, or a log being played),
/// the Foxglove WebSocket server with the page, and the loop that publishes
/// the newest state at `rate`. It only subscribes: the real-time processes
/// never wait for it.

#include <memory>
#include <optional>
#include <string>

#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/process_main.h"
#include "procs/viewer/foxglove_server.h"
#include "procs/viewer/log_player.h"
#include "procs/viewer/scene_publisher.h"
#include "procs/viewer/static_files.h"
#include "procs/viewer/viewer_config.h"
#include "procs/viewer/viewer_inputs.h"

namespace femservo::viewer {

/// Command-line choices beside the config: --port (overrides `port` when
/// > 0) and --log (play this log instead of listening to LCM).
struct ViewerArgs {
  int port = 0;
  std::string log;
};

class ViewerProcess : public ProcessParts {
 public:
  ViewerProcess(const ViewerConfig& config, const ViewerArgs& args, ProcessContext& ctx);
  void Subscribe() override;
  LoopStats* Stats() override { return &loop_.stats(); }
  int Run() override;

 private:
  void Reject(const std::string& channel, const std::string& why);
  void OnClientMessage(const std::string& topic, const std::string& payload);

  const ViewerConfig config_;
  ProcessContext& ctx_;
  ViewerInputs inputs_;
  StaticFiles files_;
  std::unique_ptr<LogPlayer> player_;
  FoxgloveServer server_;
  ScenePublisher publisher_;
  uint32_t playback_channel_ = 0;
  log::RateLimiter reject_log_{1.0};
  FixedRateLoop loop_;
};

}  // namespace femservo::viewer
