// femservo record: a SessionLogger on the main URL (and, with --images, one on
// the image URL). It says what it records and at what rate, and stops with an
// error, never silently, when the disk will not take more.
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

double FreeBytes(const std::string& dir) {
  std::error_code ec;
  const std::filesystem::space_info s = std::filesystem::space(dir, ec);
  return ec ? -1.0 : static_cast<double>(s.available);
}

// "12.3 MB/s; 40.1 GB free in logs: about 54 min at this rate"
void PrintRate(const std::vector<std::unique_ptr<SessionLogger>>& loggers, double seconds, const std::string& dir) {
  int64_t messages = 0, bytes = 0;
  for (const auto& l : loggers) {
    messages += l->received();
    bytes += l->received_bytes();
  }
  const double rate = static_cast<double>(bytes) / std::max(seconds, 1e-3);
  const double free = FreeBytes(dir);
  std::printf("record: %.0f messages/s, %.2f MB/s", static_cast<double>(messages) / std::max(seconds, 1e-3),
              rate / 1e6);
  if (free >= 0.0) {
    std::printf("; %.1f GB free in %s", free / 1e9, dir.c_str());
    if (rate > 0.0) std::printf(": about %.0f min at this rate", free / rate / 60.0);
  }
  std::printf("\n");
  std::fflush(stdout);
}

int Run(const std::string& url, const std::string& dir, const std::string& tag, const std::string& channels,
        bool images, double duration) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "femservo record: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    return 1;
  }
  const std::string base = dir + "/" + Stamp() + (tag.empty() ? "" : "_" + tag);
  std::vector<std::unique_ptr<SessionLogger>> loggers;
  const std::string main_file = base + ".lcmlog";
  try {
    // A large receive buffer, so that bursts are not lost.
    loggers.push_back(std::make_unique<SessionLogger>(
        WithUrlOption(url, "recv_buf_size", std::to_string(kImageRecvBufSize)), channels, main_file));
    std::printf("record: channels '%s' on %s -> %s\n", channels.c_str(), url.c_str(), main_file.c_str());
    const std::string image_url = ImageLcmUrl(url);
    if (images && image_url != url) {
      const std::string image_file = base + ".images.lcmlog";
      loggers.push_back(std::make_unique<SessionLogger>(image_url, channels, image_file));
      const double free = FreeBytes(dir);
      std::printf("record: IMAGES ON: CAMERA_RGBD on %s -> %s; raw RGB-D is about 30-50 MB/s at 30 Hz, "
                  "%.1f GB free in %s\n",
                  image_url.c_str(), image_file.c_str(), free / 1e9, dir.c_str());
    } else {
      std::printf("record: images off (CAMERA_RGBD is not recorded; --images records it, about 30-50 MB/s)\n");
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
  const double start = MonotonicSeconds();
  const double end = start + duration;
  double next_report = start + 2.0;
  StopToken sleeper;
  std::string failure;
  while (!g_stop && (duration <= 0 || MonotonicSeconds() < end)) {
    sleeper.SleepFor(0.05);
    for (const auto& l : loggers) {
      if (l->failed() && failure.empty()) failure = l->error();
    }
    if (!failure.empty()) break;
    if (MonotonicSeconds() >= next_report) {
      PrintRate(loggers, MonotonicSeconds() - start, dir);
      next_report += next_report - start < 5.0 ? 8.0 : 60.0;  // at 2 s, 10 s, then every minute
    }
  }
  // The last writes happen here: a failure among them counts as well.
  for (const auto& l : loggers) {
    l->Stop();
    if (l->failed() && failure.empty()) failure = l->error();
  }
  int rc = 0;
  if (!failure.empty()) {
    std::fprintf(stderr, "femservo record: recording STOPPED: %s\n", failure.c_str());
    rc = 1;
  }
  std::vector<std::pair<std::string, int64_t>> written;
  for (const auto& l : loggers) written.emplace_back(l->path(), l->received());
  loggers.clear();  // closes the files
  for (const auto& [file, received] : written) {
    const uintmax_t size = std::filesystem::file_size(file, ec);
    if (!ec && size == 0 && rc == 0) {
      // No message (no images in this session): lcm-logplayer refuses an empty log.
      std::filesystem::remove(file, ec);
      std::printf("%s: no message, removed\n", file.c_str());
    } else {
      std::printf("%s %s (%.1f MB; %lld messages received)\n", rc == 0 ? "wrote" : "kept", file.c_str(),
                  ec ? 0.0 : static_cast<double>(size) / 1e6, static_cast<long long>(received));
    }
  }
  std::fflush(stdout);
  return rc;
}

}  // namespace

void AddRecordCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("record", "record a session (LCM log files, as lcm-logger writes) into logs/YYYYmmdd_HHMMSS_<tag>.lcmlog");
  auto url = std::make_shared<std::string>();
  auto tag = std::make_shared<std::string>();
  auto channels = std::make_shared<std::string>(".*");
  auto dir = std::make_shared<std::string>("logs");
  auto images = std::make_shared<bool>(false);
  auto duration = std::make_shared<double>(0.0);
  cmd->add_option("--lcm-url", *url, "LCM URL");
  cmd->add_option("--tag", *tag, "suffix of the file name");
  cmd->add_option("--channels", *channels, "regular expression of channels to record (default all)");
  cmd->add_option("--dir", *dir, "folder of the logs (default logs)");
  cmd->add_flag("--images", *images, "also record the image URL (CAMERA_RGBD, about 30-50 MB/s) into <log>.images.lcmlog");
  cmd->add_option("--duration", *duration, "stop after this many seconds (default: at Ctrl-C)");
  cmd->callback([=] { *rc = Run(Url(*url), *dir, *tag, *channels, *images, *duration); });
}

}  // namespace femservo::tool
