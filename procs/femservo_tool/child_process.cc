#include "procs/femservo_tool/child_process.h"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "procs/runtime/clock.h"

namespace femservo::tool {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
void OnSignal(int) { g_interrupted = 1; }
}  // namespace

bool InterruptRequested() { return g_interrupted != 0; }

std::string FindOnPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= p.size()) {
    size_t colon = p.find(':', start);
    if (colon == std::string::npos) colon = p.size();
    const std::string candidate = p.substr(start, colon - start) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = colon + 1;
  }
  return "";
}

int Spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env, bool own_group,
          const std::string& output) {
  const std::string exe = FindOnPath(argv.at(0));
  if (exe.empty()) throw std::runtime_error(argv[0] + " not found on PATH (install: scripts/install-deps)");
  int out_fd = -1;
  if (!output.empty()) {
    out_fd = open(output.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (out_fd < 0) throw std::runtime_error("cannot open " + output + ": " + std::strerror(errno));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    if (out_fd >= 0) close(out_fd);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    if (own_group) setpgid(0, 0);
    // Should this process die without stopping its children (SIGKILL, a
    // crash), each child is asked to stop cleanly (the bridge: robot to rest).
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);  // it died before the line above
    signal(SIGPIPE, SIG_DFL);  // the launcher ignores it; its children must not inherit that
    if (out_fd >= 0) {
      const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
      if (null_fd >= 0) dup2(null_fd, 0);
      dup2(out_fd, 1);
      dup2(out_fd, 2);
    }
    // Nothing of this process (its log, its LCM sockets) leaks into the child.
    close_range(3, ~0U, 0);
    for (const std::string& kv : env) putenv(const_cast<char*>(kv.c_str()));
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(exe.c_str(), args.data());
    _exit(127);
  }
  if (out_fd >= 0) close(out_fd);
  return pid;
}

int WaitForChildren(const std::vector<int>& pids, double duration) {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const double end = duration > 0 ? MonotonicSeconds() + duration : 0.0;
  std::vector<int> running = pids;
  bool signalled = false;
  int result = 0;
  while (!running.empty()) {
    if (!signalled && (g_interrupted || (duration > 0 && MonotonicSeconds() >= end))) {
      for (int pid : running) kill(pid, SIGINT);
      signalled = true;
    }
    for (size_t i = 0; i < running.size();) {
      int status = 0;
      const pid_t r = waitpid(running[i], &status, WNOHANG);
      if (r == running[i]) {
        int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (signalled && WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) code = 0;
        if (result == 0) result = code;
        running.erase(running.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
    }
    usleep(10000);
  }
  return result;
}

}  // namespace femservo::tool
