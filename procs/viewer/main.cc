/// femservo_viewer: the live (or recorded) session in a browser, served over
/// the Foxglove WebSocket protocol (docs/OPERATIONS.md, "Seeing the system").
#include "procs/viewer/viewer_node.h"

int main(int argc, char** argv) {
  femservo::viewer::ViewerArgs args;
  return femservo::RunProcess<femservo::ViewerConfig>(
      argc, argv, "viewer",
      [&args](CLI::App& app) {
        app.add_option("--port", args.port, "TCP port of the page and the WebSocket (overrides the config's port)")
            ->check(CLI::Range(1, 65535));
        app.add_option("--log", args.log, "play this recorded session (.lcmlog) instead of listening to LCM")
            ->check(CLI::ExistingFile);
      },
      [&args](const femservo::ViewerConfig& config, femservo::ProcessContext& ctx) {
        return std::make_unique<femservo::viewer::ViewerProcess>(config, args, ctx);
      });
}
