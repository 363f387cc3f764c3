#include "procs/runtime/data_files.h"

#include <filesystem>

namespace femservo {

std::string InstalledDataDir() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  return (self.parent_path().parent_path() / "share" / "femservo").string();
}

std::string FindDataFile(const std::string& path) {
  std::error_code ec;  // exists() without exceptions: a name too long is "not there"
  if (path.empty()) return "";
  if (std::filesystem::exists(path, ec)) return path;
  if (std::filesystem::path(path).is_absolute()) return "";
  const std::string installed = InstalledDataDir();
  if (!installed.empty()) {
    const std::filesystem::path p = std::filesystem::path(installed) / path;
    if (std::filesystem::exists(p, ec)) return p.string();
  }
  const std::filesystem::path in_source = std::filesystem::path(FEMSERVO_SOURCE_DIR) / path;
  if (std::filesystem::exists(in_source, ec)) return in_source.string();
  return "";
}

}  // namespace femservo
