#include "tests/harness/netns.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

namespace femservo::testing {
namespace {

const std::string kSwitchPort = "p";  // switch side of host k's veth: p<k>

/// iproute2's ip by path: ctest's PATH may lack the sbin folders.
const std::string& Ip() {
  static const std::string path = [] {
    for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
      if (access(p, X_OK) == 0) return std::string(p);
    }
    return std::string();
  }();
  return path;
}

struct CommandResult {
  int rc = -1;
  std::string output;  // stdout and stderr
};

/// Runs argv (no shell), waits, returns the exit code and what it printed.
CommandResult Run(const std::vector<std::string>& argv) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(pipe_fd[1], STDOUT_FILENO);
    dup2(pipe_fd[1], STDERR_FILENO);
    close(pipe_fd[0]);
    close(pipe_fd[1]);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(pipe_fd[1]);
  CommandResult r;
  char buf[512];
  for (ssize_t n; (n = read(pipe_fd[0], buf, sizeof(buf))) > 0;) r.output.append(buf, static_cast<size_t>(n));
  close(pipe_fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

std::string Join(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

/// Runs argv and throws, naming the command and its output, unless it exits 0.
void MustRun(const std::vector<std::string>& argv) {
  const CommandResult r = Run(argv);
  if (r.rc != 0) throw std::runtime_error("'" + Join(argv) + "' failed (exit " + std::to_string(r.rc) + "): " + r.output);
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

void KillProcessesIn(const std::string& ns) {
  for (const std::string& p : Split(Run({Ip(), "netns", "pids", ns}).output)) {
    const long pid = std::strtol(p.c_str(), nullptr, 10);
    if (pid > 1) kill(static_cast<pid_t>(pid), SIGKILL);
  }
}

void DeleteNamespace(const std::string& ns) {
  KillProcessesIn(ns);
  Run({Ip(), "netns", "del", ns});
}

/// Removes the LANs of tests that died without their destructor ("fsv<pid>_*"
/// whose pid is gone).
void RemoveStaleLans() {
  for (const std::string& line : Split(Run({Ip(), "netns", "list"}).output)) {
    if (line.rfind("fsv", 0) != 0) continue;
    const long pid = std::strtol(line.c_str() + 3, nullptr, 10);
    if (pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) DeleteNamespace(line);
  }
}

}  // namespace

std::optional<std::string> NamespaceLan::Unavailable() {
  if (geteuid() != 0) return "network namespaces need root (euid " + std::to_string(geteuid()) + ")";
  if (Ip().empty()) return "iproute2's ip is not installed";
  return std::nullopt;
}

NamespaceLan::NamespaceLan(const std::vector<std::string>& hosts)
    : prefix_("fsv" + std::to_string(getpid()) + "_"), hosts_(hosts) {
  RemoveStaleLans();
  const std::string sw = prefix_ + "sw";
  try {
    MustRun({Ip(), "netns", "add", sw});
    created_.push_back(sw);
    MustRun({Ip(), "-n", sw, "link", "add", "br0", "type", "bridge", "mcast_snooping", "0"});
    MustRun({Ip(), "-n", sw, "link", "set", "br0", "up"});
    for (size_t k = 0; k < hosts_.size(); ++k) {
      const std::string ns = Namespace(hosts_[k]);
      const std::string port = kSwitchPort + std::to_string(k);
      MustRun({Ip(), "netns", "add", ns});
      created_.insert(created_.begin(), ns);
      MustRun({Ip(), "-n", ns, "link", "set", "lo", "up"});
      MustRun({Ip(), "-n", ns, "link", "add", "eth0", "type", "veth", "peer", "name", port, "netns", sw});
      MustRun({Ip(), "-n", ns, "addr", "add", "10.199.0." + std::to_string(k + 1) + "/24", "dev", "eth0"});
      MustRun({Ip(), "-n", ns, "link", "set", "eth0", "up"});
      // LCM sends and joins its group on the interface the route names.
      MustRun({Ip(), "-n", ns, "route", "add", "224.0.0.0/4", "dev", "eth0"});
      MustRun({Ip(), "-n", sw, "link", "set", port, "master", "br0"});
      MustRun({Ip(), "-n", sw, "link", "set", port, "up"});
    }
    StartReaper();
  } catch (...) {
    RemoveAll();
    throw;
  }
}

NamespaceLan::~NamespaceLan() {
  RemoveAll();
  if (reaper_pipe_ >= 0) close(reaper_pipe_);  // the reaper wakes, finds nothing left, exits
  if (reaper_pid_ > 0) waitpid(reaper_pid_, nullptr, 0);
}

void NamespaceLan::StartReaper() {
  // A shell in its own session that blocks on a pipe only this process holds
  // (close-on-exec): when the test dies, even by SIGKILL or a ctest timeout,
  // the pipe closes and the shell kills what runs in the namespaces and
  // deletes them. Everything is prepared before fork(): the child only execs.
  std::string script = "read _; for ns in";
  const std::string ip = Ip();
  for (const std::string& ns : created_) script += " " + ns;
  script += "; do for p in $(" + ip + " netns pids $ns 2>/dev/null); do kill -9 $p; done; " + ip +
            " netns del $ns 2>/dev/null; done";
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
  const char* argv[] = {"/bin/sh", "-c", script.c_str(), nullptr};
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    setsid();
    dup2(fds[0], STDIN_FILENO);  // dup2 clears close-on-exec on the copy
    execv(argv[0], const_cast<char* const*>(argv));
    _exit(127);
  }
  close(fds[0]);
  reaper_pipe_ = fds[1];
  reaper_pid_ = pid;
}

void NamespaceLan::RemoveAll() noexcept {
  try {
    for (const std::string& ns : created_) DeleteNamespace(ns);
  } catch (...) {
  }
  created_.clear();
}

size_t NamespaceLan::Index(const std::string& host) const {
  for (size_t k = 0; k < hosts_.size(); ++k) {
    if (hosts_[k] == host) return k;
  }
  throw std::invalid_argument("NamespaceLan: no host '" + host + "'");
}

std::string NamespaceLan::Namespace(const std::string& host) const {
  Index(host);
  return prefix_ + host;
}

std::vector<std::string> NamespaceLan::Exec(const std::string& host, const std::vector<std::string>& argv) const {
  std::vector<std::string> out = {Ip(), "netns", "exec", Namespace(host)};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

void NamespaceLan::SetLink(const std::string& host, bool up) {
  MustRun({Ip(), "-n", prefix_ + "sw", "link", "set", kSwitchPort + std::to_string(Index(host)), up ? "up" : "down"});
}

NamespaceLan::Enter::Enter(const NamespaceLan& lan, const std::string& host) {
  const std::string path = "/var/run/netns/" + lan.Namespace(host);
  previous_fd_ = open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (previous_fd_ < 0 || fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
    const int err = errno;
    if (fd >= 0) close(fd);
    if (previous_fd_ >= 0) close(previous_fd_);
    throw std::runtime_error("cannot enter network namespace " + path + ": " + std::strerror(err));
  }
  close(fd);
}

NamespaceLan::Enter::~Enter() {
  setns(previous_fd_, CLONE_NEWNET);
  close(previous_fd_);
}

}  // namespace femservo::testing
