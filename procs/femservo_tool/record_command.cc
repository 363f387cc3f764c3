// femservo record: a SessionLogger on the main URL and one on the image URL.
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

#include "procs/femservo_tool/commands.h"
#include "procs/femservo_tool/session_logger.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/lcm_url.h"
#include "procs/runtime/stop_token.h"

namespace femservo::tool {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

std::string Stamp() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d_%H%M%S", std::localtime(&t));
  return buf;
}

int Run(const std::string& url, const std::string& dir, const std::string& tag, const std::string& channels,
        bool images, double duration) {
  std::filesystem::create_directories(dir);
  const std::string base = dir + "/" + Stamp() + (tag.empty() ? "" : "_" + tag);
  // Both get a large receive buffer so bursts are not lost.
  std::vector<std::unique_ptr<SessionLogger>> loggers;
  std::vector<std::string> files;
  const std::string main_file = base + ".lcmlog";
  try {
    loggers.push_back(std::make_unique<SessionLogger>(
        WithUrlOption(url, "recv_buf_size", std::to_string(kImageRecvBufSize)), channels, main_file));
    files.push_back(main_file);
    std::printf("recording %s -> %s\n", url.c_str(), main_file.c_str());
    const std::string image_url = ImageLcmUrl(url);
    if (images && image_url != url) {
      const std::string image_file = base + ".images.lcmlog";
      loggers.push_back(std::make_unique<SessionLogger>(image_url, channels, image_file));
      files.push_back(image_file);
      std::printf("recording %s -> %s\n", image_url.c_str(), image_file.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femservo record: %s\n", e.what());
    return 1;
  }
  std::fflush(stdout);
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const double end = MonotonicSeconds() + duration;
  StopToken sleeper;
  while (!g_stop && (duration <= 0 || MonotonicSeconds() < end)) sleeper.SleepFor(0.05);
  loggers.clear();  // writes what is queued, closes the files
  const int rc = 0;
  // A log with no message (no images in this session) is noise: lcm-logplayer refuses it.
  for (const std::string& f : files) {
    std::error_code ec;
    if (std::filesystem::exists(f, ec) && std::filesystem::file_size(f, ec) == 0) {
      std::filesystem::remove(f, ec);
      std::printf("%s: no message, removed\n", f.c_str());
    } else {
      std::printf("wrote %s\n", f.c_str());
    }
  }
  return rc;
}

}  // namespace

void AddRecordCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("record", "record a session (LCM log files, as lcm-logger writes) into logs/YYYYmmdd_HHMMSS_<tag>.lcmlog");
  auto url = std::make_shared<std::string>();
  auto tag = std::make_shared<std::string>();
  auto channels = std::make_shared<std::string>(".*");
  auto dir = std::make_shared<std::string>("logs");
  auto no_images = std::make_shared<bool>(false);
  auto duration = std::make_shared<double>(0.0);
  cmd->add_option("--lcm-url", *url, "LCM URL");
  cmd->add_option("--tag", *tag, "suffix of the file name");
  cmd->add_option("--channels", *channels, "regular expression of channels to record (default all)");
  cmd->add_option("--dir", *dir, "folder of the logs (default logs)");
  cmd->add_flag("--no-images", *no_images, "do not record the image URL (CAMERA_RGBD)");
  cmd->add_option("--duration", *duration, "stop after this many seconds (default: at Ctrl-C)");
  cmd->callback([=] { *rc = Run(Url(*url), *dir, *tag, *channels, !*no_images, *duration); });
}

}  // namespace femservo::tool
