#pragma once
/// @file
/// The preflight checks of `femservo doctor`: what a host needs to run its
/// part of a deployment, each found ok, a warning or a failure, with the fix.

#include <map>
#include <string>
#include <vector>

#include "procs/femservo_tool/deployment.h"

namespace femservo::tool {

enum class Verdict { kOk, kWarn, kFail };

struct Finding {
  std::string name;
  Verdict verdict = Verdict::kOk;
  std::string detail;
  std::string fix;  ///< what to do; "" when ok
};

/// LCM on `url` opens and passes its self-test (multicast route, loopback, a
/// firewall that lets the group in).
Finding CheckLcm(const std::string& url);

/// The loopback interface is up (processes of one host hear each other through it).
Finding CheckLoopback();

/// The command key the processes will use: present, a regular file, mode
/// 0600 or stricter, owned by this user, and a valid key. "" = the host key.
Finding CheckKeyFile(const std::string& key_file);

/// Real-time scheduling and locked memory, for a host that runs robot_bridge
/// or the controller with `realtime: true`.
Finding CheckRealtimeLimits();

/// The CPU frequency governor (performance keeps the 1 kHz loop's timing).
Finding CheckGovernor();

/// The hardware library each local backend needs was found at build time.
std::vector<Finding> CheckBackends(const std::vector<const ProcessSpec*>& local);

/// Free space where sessions are recorded.
Finding CheckDisk(const std::string& dir);

/// The offset of each other host's clock, from its HEARTBEATs' stamps
/// against their receipt here (median, ms), listening `seconds` on `url`.
std::vector<Finding> CheckClocks(const std::string& url, const std::vector<std::string>& other_hosts, double seconds);

/// "ok", "warn" or "FAIL".
const char* VerdictName(Verdict v);

}  // namespace femservo::tool
