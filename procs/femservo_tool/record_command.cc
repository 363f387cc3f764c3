// femservo record: lcm-logger on the main URL and on the image URL.
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "procs/femservo_tool/child_process.h"
#include "procs/femservo_tool/commands.h"
#include "procs/runtime/lcm_url.h"

namespace femservo::tool {
namespace {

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
  // `lcm-logger -l` is broken in 1.3.1: the URL goes through LCM_DEFAULT_URL.
  // Both loggers get a large receive buffer so bursts are not lost.
  auto logger = [&](const std::string& lcm_url, const std::string& file) {
    std::vector<std::string> argv = {"lcm-logger", "--quiet", "--flush-interval=50", "-c", channels, file};
    return Spawn(argv, {"LCM_DEFAULT_URL=" + lcm_url});
  };
  std::vector<int> pids;
  std::vector<std::string> files;
  const std::string main_file = base + ".lcmlog";
  files.push_back(main_file);
  pids.push_back(logger(WithUrlOption(url, "recv_buf_size", std::to_string(kImageRecvBufSize)), main_file));
  std::printf("recording %s -> %s\n", url.c_str(), main_file.c_str());
  const std::string image_url = ImageLcmUrl(url);
  if (images && image_url != url) {
    const std::string image_file = base + ".images.lcmlog";
    pids.push_back(logger(image_url, image_file));
    files.push_back(image_file);
    std::printf("recording %s -> %s\n", image_url.c_str(), image_file.c_str());
  }
  std::fflush(stdout);
  const int rc = WaitForChildren(pids, duration);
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
  auto* cmd = app.add_subcommand("record", "record a session with lcm-logger into logs/YYYYmmdd_HHMMSS_<tag>.lcmlog");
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
