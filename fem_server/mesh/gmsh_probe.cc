#include "fem_server/mesh/gmsh_probe.h"

#include <gmsh.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace femservo::fem {

std::string ProbeGmshOpenInChild(const std::string& path, double timeout_s) {
  const pid_t child = fork();
  if (child < 0) return "";  // cannot probe: the caller's own open still runs
  if (child == 0) {
    // The child only parses; glibc's malloc is fork-safe, and nothing here logs.
    try {
      gmsh::initialize(0, nullptr, false);
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::open(path);
      gmsh::finalize();
    } catch (...) {
      _exit(1);  // gmsh's own error: reported by the caller's open
    }
    _exit(0);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0) return "";
    if (std::chrono::steady_clock::now() > deadline) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      return "gmsh did not finish reading it within " + std::to_string(static_cast<int>(timeout_s)) + " s";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFSIGNALED(status)) {
    return std::string("gmsh crashed reading it (") + strsignal(WTERMSIG(status)) + "): the file is malformed";
  }
  return "";
}

}  // namespace femservo::fem
