#include "procs/femservo_tool/doctor_checks.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "femservo/heartbeat_t.hpp"
#include "procs/runtime/channels.h"
#include "procs/runtime/clock.h"
#include "procs/runtime/command_authority.h"
#include "procs/runtime/command_key.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/version.h"

namespace femservo::tool {
namespace {

Finding Ok(const std::string& name, const std::string& detail) { return {name, Verdict::kOk, detail, ""}; }
Finding Bad(Verdict v, const std::string& name, const std::string& detail, const std::string& fix) {
  return {name, v, detail, fix};
}

std::string ReadLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

const char* VerdictName(Verdict v) { return v == Verdict::kOk ? "ok" : v == Verdict::kWarn ? "warn" : "FAIL"; }

Finding CheckLcm(const std::string& url) {
  lcm::LCM lcm(url);  // udpm: joins the group and runs LCM's self-test
  if (lcm.good()) return Ok("LCM", url + " opens and hears itself");
  return Bad(Verdict::kFail, "LCM", url + " does not work on this host",
             "a multicast route (ip route add 224.0.0.0/4 dev <lab interface>), loopback up, and the firewall "
             "letting UDP to the group's port and port + 1 in");
}

Finding CheckLoopback() {
  const std::string flags = ReadLine("/sys/class/net/lo/flags");
  if (flags.empty()) return Ok("loopback", "no /sys/class/net/lo (not Linux?): not checked");
  const unsigned long f = std::stoul(flags, nullptr, 16);
  if (f & 0x1) return Ok("loopback", "lo is up");
  return Bad(Verdict::kFail, "loopback", "lo is down: processes on this host cannot hear each other",
             "ip link set lo up");
}

Finding CheckKeyFile(const std::string& key_file) {
  const std::string path = key_file.empty() ? HostKeyPath() : key_file;
  const std::string name = "command key";
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    if (key_file.empty()) return Ok(name, path + " is made at the first femservo launch (host key)");
    return Bad(Verdict::kFail, name, path + " does not exist",
               "femservo keygen " + path + " (and copy the same file to every host)");
  }
  if (!S_ISREG(st.st_mode))
    return Bad(Verdict::kFail, name, path + " is not a regular file", "point key_file at the key");
  if ((st.st_mode & 077) != 0) {
    return Bad(Verdict::kFail, name, path + " can be read by others (mode " + std::to_string(st.st_mode & 0777) + ")",
               "chmod 600 " + path);
  }
  if (st.st_uid != geteuid()) {
    return Bad(Verdict::kFail, name, path + " belongs to uid " + std::to_string(st.st_uid) + ", not to this user",
               "chown $(id -un) " + path + ", or run femservo as its owner");
  }
  try {
    CommandKey::LoadFile(path);
  } catch (const std::exception& e) {
    return Bad(Verdict::kFail, name, e.what(), "femservo keygen a new one and copy it to every host");
  }
  return Ok(name, path + " (mode 0600, yours)");
}

Finding CheckRealtimeLimits() {
  const std::string name = "real-time limits";
  rlimit prio{}, mem{};
  getrlimit(RLIMIT_RTPRIO, &prio);
  getrlimit(RLIMIT_MEMLOCK, &mem);
  const bool root = geteuid() == 0;
  const bool prio_ok = root || prio.rlim_cur == RLIM_INFINITY || prio.rlim_cur >= 95;
  const bool mem_ok = root || mem.rlim_cur == RLIM_INFINITY;
  if (prio_ok && mem_ok)
    return Ok(name, root ? "root: SCHED_FIFO and mlockall allowed" : "rtprio >= 95, memlock unlimited");
  return Bad(Verdict::kWarn, name,
             "rtprio " + std::to_string(prio.rlim_cur) + ", memlock " +
                 (mem.rlim_cur == RLIM_INFINITY ? std::string("unlimited") : std::to_string(mem.rlim_cur)) +
                 ": robot_bridge runs without SCHED_FIFO (HEARTBEAT says so) and its 1 kHz loop is late under load",
             "in /etc/security/limits.d/femservo.conf: '<user> - rtprio 95' and '<user> - memlock unlimited', "
             "then log in again");
}

Finding CheckGovernor() {
  const std::string governor = ReadLine("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor");
  if (governor.empty()) return Ok("CPU governor", "no cpufreq on this host (a VM?): not checked");
  if (governor == "performance") return Ok("CPU governor", "performance");
  return Bad(Verdict::kWarn, "CPU governor", "'" + governor + "': the clock drops between ticks and the loop jitters",
             "cpupower frequency-set -g performance");
}

std::vector<Finding> CheckBackends(const std::vector<const ProcessSpec*>& local) {
  std::vector<Finding> out;
  const std::string version = VersionString();
  for (const ProcessSpec* p : local) {
    if (!IsKind(*p, "robot_bridge") && !IsKind(*p, "camera_capture")) continue;
    const std::string backend = ConfiguredBackend(*p);
    const std::string lib = backend == "franka" ? "libfranka" : backend == "realsense" ? "librealsense2" : "";
    if (lib.empty()) {
      out.push_back(Ok(p->name + " backend", backend));
    } else if (version.find(lib + " not found") != std::string::npos) {
      out.push_back(Bad(Verdict::kFail, p->name + " backend",
                        "'" + backend + "' needs " + lib + ", which this build did not find (" + version + ")",
                        "install " + lib + " and rebuild femservo on this host"));
    } else {
      out.push_back(Ok(p->name + " backend", backend + " (" + lib + " found)"));
    }
  }
  return out;
}

Finding CheckDisk(const std::string& dir) {
  struct statvfs s {};
  if (statvfs(dir.c_str(), &s) != 0) return Ok("disk", dir + " does not exist yet: not checked");
  const double free_gb = static_cast<double>(s.f_bavail) * static_cast<double>(s.f_frsize) / 1e9;
  char text[128];
  std::snprintf(text, sizeof(text), "%.1f GB free in %s", free_gb, dir.c_str());
  if (free_gb >= 10.0) return Ok("disk", text);
  return Bad(free_gb < 1.0 ? Verdict::kFail : Verdict::kWarn, "disk", text,
             "a session with images takes ~40 MB/s: free space, or record elsewhere (femservo record --dir)");
}

std::vector<Finding> CheckClocks(const std::string& url, const std::vector<std::string>& other_hosts, double seconds) {
  std::vector<Finding> out;
  if (other_hosts.empty()) return out;
  ProcessHealth health;
  LcmNode node(url, health);
  std::mutex mutex;
  std::map<std::string, std::vector<double>> offsets_ms;  // host -> (its stamp - our receipt), ms
  node.Subscribe<heartbeat_t>(channels::kHeartbeat, [&](const heartbeat_t& hb, const RxInfo&) {
    const double ms = 1e-3 * static_cast<double>(hb.header.utime - WallClock().NowUtime());
    std::lock_guard<std::mutex> lock(mutex);
    offsets_ms[hb.host].push_back(ms);
  });
  node.Start();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  node.Stop();
  std::lock_guard<std::mutex> lock(mutex);
  for (const std::string& host : other_hosts) {
    std::vector<double>& v = offsets_ms[host];
    if (v.empty()) {
      char heard[64];
      std::snprintf(heard, sizeof(heard), "no HEARTBEAT from it in %g s", seconds);
      out.push_back(Bad(Verdict::kWarn, "clock of " + host, heard,
                        "start its part (femservo launch --host " + host + "), then run doctor again"));
      continue;
    }
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    const double median = v[v.size() / 2];
    char text[128];
    std::snprintf(text, sizeof(text), "%+.1f ms from this host's (median of %zu, includes the network delay)", median,
                  v.size());
    const double a = std::abs(median);
    if (a <= 5.0) {
      out.push_back(Ok("clock of " + host, text));
    } else {
      out.push_back(Bad(a > 50.0 ? Verdict::kFail : Verdict::kWarn, "clock of " + host, text,
                        "synchronise the hosts (chrony, or PTP on the lab network): ages of clouds and commands are "
                        "judged on their senders' stamps"));
    }
  }
  return out;
}

}  // namespace femservo::tool
