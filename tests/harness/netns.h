#pragma once
/// @file
/// A small lab network made of Linux network namespaces, for tests that run
/// processes "on several machines" on one host: each host is a namespace
/// whose `eth0` (10.199.0.k/24, `lo` up, a multicast route 224.0.0.0/4 on
/// eth0) is one end of a veth pair; the other ends are ports of one Linux
/// bridge (IGMP snooping off, so multicast floods like on a plain switch) in
/// a switch namespace of its own. The host's root namespace is not touched.
///
/// Needs root (CAP_NET_ADMIN, CAP_SYS_ADMIN) and iproute2's `ip`.
/// Namespace names carry the test's pid. A reaper process removes them, with
/// every process inside, when the test exits however it exits (SIGKILL,
/// ctest's timeout); a LAN left behind anyway (its pid gone) is removed when
/// the next one is made.

#include <optional>
#include <string>
#include <vector>

namespace femservo::testing {

class NamespaceLan {
 public:
  /// Why namespaces cannot be made here (not root, no `ip`), or nullopt.
  static std::optional<std::string> Unavailable();

  /// Creates one namespace per name in `hosts` and the switch joining them.
  /// Throws std::runtime_error with the failing command and its output
  /// (everything made so far is removed first).
  explicit NamespaceLan(const std::vector<std::string>& hosts);
  /// Kills every process still in the namespaces and deletes them.
  ~NamespaceLan();
  NamespaceLan(const NamespaceLan&) = delete;
  NamespaceLan& operator=(const NamespaceLan&) = delete;

  /// The namespace name of `host` (for `ip netns exec`).
  std::string Namespace(const std::string& host) const;
  /// `argv` prefixed to run inside `host`'s namespace (`ip netns exec NS ...`).
  std::vector<std::string> Exec(const std::string& host, const std::vector<std::string>& argv) const;

  /// Pulls (`up` false) or plugs back the cable of `host`: its switch port
  /// goes down, so its eth0 loses carrier and nothing crosses either way.
  /// (This kernel has no sch_netem; loss and delay come from femservo_relay.)
  void SetLink(const std::string& host, bool up);

  /// Makes this thread's new sockets (and threads) live in a host's namespace
  /// while in scope, e.g. to build a test's LcmNode there; restores the
  /// thread's namespace on destruction. Throws if setns fails.
  class Enter {
   public:
    Enter(const NamespaceLan& lan, const std::string& host);
    ~Enter();
    Enter(const Enter&) = delete;
    Enter& operator=(const Enter&) = delete;

   private:
    int previous_fd_ = -1;
  };

 private:
  size_t Index(const std::string& host) const;
  void RemoveAll() noexcept;
  void StartReaper();

  std::string prefix_;  // "fsv<pid>_"
  std::vector<std::string> hosts_;
  std::vector<std::string> created_;  // namespaces made, switch last
  int reaper_pipe_ = -1;               // write end; its closing wakes the reaper
  int reaper_pid_ = -1;
};

}  // namespace femservo::testing
