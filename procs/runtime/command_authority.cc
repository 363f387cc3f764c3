#include "procs/runtime/command_authority.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include "procs/runtime/config.h"

namespace femservo {
namespace {

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

// mkdir -p with mode 0700 for what it creates.
void MakePrivateDirs(const std::filesystem::path& dir) {
  std::filesystem::path built;
  for (const std::filesystem::path& part : dir) {
    built /= part;
    if (mkdir(built.c_str(), 0700) != 0 && errno != EEXIST) {
      throw std::runtime_error("cannot create " + built.string() + ": " + std::strerror(errno));
    }
  }
}

}  // namespace

std::string StateDir() {
  const std::string xdg = Env("XDG_STATE_HOME");
  if (!xdg.empty()) return xdg + "/femservo";
  const std::string home = Env("HOME");
  if (!home.empty()) return home + "/.local/state/femservo";
  throw std::runtime_error("neither XDG_STATE_HOME nor HOME is set: name a key file (key_file, --key-file)");
}

std::string HostKeyPath() { return StateDir() + "/command.key"; }

std::string EnsureHostKey() {
  const std::string path = HostKeyPath();
  if (access(path.c_str(), F_OK) == 0) return path;
  MakePrivateDirs(std::filesystem::path(path).parent_path());
  // A complete key under a private name, then linked into place: a process
  // that races us either links first (we use its key) or finds ours whole.
  static std::atomic<int> serial{0};
  const std::string tmp = path + ".new." + std::to_string(getpid()) + "." + std::to_string(serial.fetch_add(1));
  CommandKey::Generate().SaveNew(tmp);
  const int linked = link(tmp.c_str(), path.c_str());
  const int err = errno;
  unlink(tmp.c_str());
  if (linked != 0 && err != EEXIST) {
    throw std::runtime_error("cannot create the host command key " + path + ": " + std::strerror(err));
  }
  if (linked == 0) spdlog::info("created the host command key {} (mode 0600)", path);
  return path;
}

std::string FindToolKeyFile(const std::string& cli_key_file) {
  if (!cli_key_file.empty()) return cli_key_file;
  const std::string env = Env("FEMSERVO_KEY_FILE");
  if (!env.empty()) return env;
  try {
    const std::string host = HostKeyPath();
    return access(host.c_str(), F_OK) == 0 ? host : "";
  } catch (const std::runtime_error&) {
    return "";
  }
}

std::string ResolveKeyFile(const std::string& cli_key_file, const std::string& config_key_file) {
  if (!cli_key_file.empty()) return cli_key_file;
  if (!config_key_file.empty()) return config_key_file;
  const std::string env = Env("FEMSERVO_KEY_FILE");
  if (!env.empty()) return env;
  return EnsureHostKey();
}

std::string CommandAuthority::Describe() const {
  if (!key) return "UNAUTHENTICATED: commands are not checked (unauthenticated: true); any process on the network can move the robot";
  return "commands authenticated with " + key_file;
}

CommandAuthority LoadCommandAuthority(const std::string& cli_key_file, const std::string& config_key_file,
                                      bool unauthenticated) {
  CommandAuthority a;
  if (unauthenticated) {
    spdlog::warn("{}", a.Describe());
    return a;
  }
  try {
    a.key_file = ResolveKeyFile(cli_key_file, config_key_file);
  } catch (const std::runtime_error& e) {
    throw ConfigError("key_file", e.what());
  }
  a.key = CommandKey::LoadFile(a.key_file);
  return a;
}

}  // namespace femservo
