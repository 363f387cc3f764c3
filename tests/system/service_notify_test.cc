// A process run by a Type=notify systemd unit tells systemd what its
// HEARTBEAT says: READY=1 at its first RUNNING heartbeat, WATCHDOG=1 with
// every one, STATUS= its state, STOPPING=1 at the end. Here the test plays
// systemd: it owns the $NOTIFY_SOCKET datagram socket the process writes to.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "procs/runtime/clock.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {
namespace {

class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path.copy(addr.sun_path, sizeof(addr.sun_path) - 1);
    bound_ = fd_ >= 0 && bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
    timeval tv{0, 200000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  }
  ~NotifySocket() {
    if (fd_ >= 0) close(fd_);
    unlink(path_.c_str());
  }
  bool bound() const { return bound_; }
  /// Every datagram received within `seconds`, or until `done` says so.
  void ReadFor(double seconds, const std::function<bool()>& done) {
    const double end = MonotonicSeconds() + seconds;
    char buf[4096];
    while (MonotonicSeconds() < end && !done()) {
      const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
      if (n > 0) text += std::string(buf, static_cast<size_t>(n)) + "\n";
    }
  }
  std::string text;

 private:
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ServiceNotify, AProcessSaysReadyWhenRunningFeedsTheWatchdogAndSaysWhenItStops) {
  TempDir dir;
  NotifySocket systemd(dir.File("notify"));
  ASSERT_TRUE(systemd.bound());
  std::ofstream(dir.File("relay.yaml")) << "channels: [ROBOT_STATE]\noutput_url: \"" << UniqueLcmUrl() << "\"\n";
  TestProcess relay({BinaryPath("femservo_relay"), "--config", dir.File("relay.yaml"), "--lcm-url", UniqueLcmUrl()},
                    {"NOTIFY_SOCKET=" + dir.File("notify")});
  systemd.ReadFor(30.0, [&] { return Count(systemd.text, "WATCHDOG=1") >= 3 && Count(systemd.text, "READY=1") > 0; });
  EXPECT_EQ(Count(systemd.text, "READY=1"), 1u) << systemd.text << relay.output();
  EXPECT_GE(Count(systemd.text, "WATCHDOG=1"), 3u) << systemd.text;
  EXPECT_NE(systemd.text.find("STATUS=running"), std::string::npos) << systemd.text;
  // READY comes with the first RUNNING heartbeat: no "running" was said before it.
  EXPECT_GT(systemd.text.find("STATUS=running"), systemd.text.find("READY=1")) << systemd.text;
  EXPECT_EQ(relay.Stop(), 0) << relay.output();
  systemd.ReadFor(2.0, [&] { return systemd.text.find("STOPPING=1") != std::string::npos; });
  EXPECT_NE(systemd.text.find("STOPPING=1"), std::string::npos) << systemd.text;
}

}  // namespace
}  // namespace femservo::testing
