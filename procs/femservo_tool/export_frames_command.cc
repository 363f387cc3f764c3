// femservo export-frames: the CAMERA_RGBD frames of a recorded session as a
// sequence in the TUM RGB-D layout (procs/camera_capture/tum_sequence.h),
// which camera_capture's files backend plays.
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <map>

#include <lcm/lcm-cpp.hpp>

#include "femservo/rgbd_frame_t.hpp"
#include "procs/camera_capture/tum_sequence_writer.h"
#include "procs/femservo_tool/commands.h"
#include "procs/runtime/wire_schema.h"
#include "procs/translators/rgbd_frame_translator.h"

namespace femservo::tool {
namespace {

// `femservo record --images` puts CAMERA_RGBD into <log>.images.lcmlog.
std::string FramesLogOf(const std::string& log) {
  const std::string suffix = ".lcmlog";
  if (log.size() <= suffix.size() || log.compare(log.size() - suffix.size(), suffix.size(), suffix) != 0) return log;
  if (log.find(".images.lcmlog") != std::string::npos) return log;
  const std::string images = log.substr(0, log.size() - suffix.size()) + ".images.lcmlog";
  std::error_code ec;
  return std::filesystem::exists(images, ec) ? images : log;
}

int Run(const std::string& log_path, const std::string& dir, const std::string& channel) {
  const std::string path = FramesLogOf(log_path);
  lcm::LogFile log(path, "r");
  if (!log.good()) {
    std::fprintf(stderr, "femservo export-frames: cannot read %s\n", path.c_str());
    return 2;
  }
  const wire::TypeSchema* schema = wire::FindTypeByFingerprint(static_cast<uint64_t>(rgbd_frame_t::getHash()));
  std::map<std::string, int64_t> skipped;  // why -> how many
  int64_t written = 0;
  try {
    TumSequenceWriter writer(dir);
    for (const lcm::LogEvent* ev = log.readNextEvent(); ev != nullptr; ev = log.readNextEvent()) {
      if (ev->channel != channel) continue;
      const std::optional<std::string> bad =
          schema == nullptr ? std::optional<std::string>("no wire layout of rgbd_frame_t")
                            : wire::CheckEncoded(*schema, ev->data, static_cast<size_t>(ev->datalen));
      rgbd_frame_t msg;
      std::string why;
      if (bad) {
        why = "not an rgbd_frame_t: " + *bad;
      } else if (msg.decode(ev->data, 0, ev->datalen) != ev->datalen) {
        why = "does not decode";
      } else {
        try {
          writer.Write(RgbdImageFromMessage(msg));
          ++written;
          continue;
        } catch (const std::exception& e) {  // ImageDecodeError, SequenceError
          why = e.what();
        }
      }
      if (skipped[why]++ == 0) {
        std::fprintf(stderr, "femservo export-frames: skipped a message at %" PRId64 ": %s\n", ev->timestamp,
                     why.c_str());
      }
    }
    writer.Finish();
  } catch (const SequenceError& e) {
    std::fprintf(stderr, "femservo export-frames: %s\n", e.what());
    return 2;
  }
  int64_t n_skipped = 0;
  for (const auto& [why, n] : skipped) n_skipped += n;
  std::printf("export-frames: %" PRId64 " frames of %s from %s written to %s (TUM RGB-D layout, camera.yaml)%s\n",
              written, channel.c_str(), path.c_str(), dir.c_str(),
              n_skipped > 0 ? (", " + std::to_string(n_skipped) + " skipped").c_str() : "");
  if (written == 0) {
    std::fprintf(stderr, "femservo export-frames: no %s frame in %s (record with femservo record --images)\n",
                 channel.c_str(), path.c_str());
    return 1;
  }
  return n_skipped > 0 ? 1 : 0;
}

}  // namespace

void AddExportFramesCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand(
      "export-frames", "write a log's CAMERA_RGBD frames as a TUM RGB-D sequence (camera_capture backend files)");
  auto log = std::make_shared<std::string>();
  auto dir = std::make_shared<std::string>();
  auto channel = std::make_shared<std::string>("CAMERA_RGBD");
  cmd->add_option("LOG", *log, "the .lcmlog (its .images.lcmlog is read when it exists)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("DIR", *dir, "the sequence's folder (created; must not hold a sequence)")->required();
  cmd->add_option("--channel", *channel, "the frames' channel (default CAMERA_RGBD)");
  cmd->callback([=] { *rc = Run(*log, *dir, *channel); });
}

}  // namespace femservo::tool
