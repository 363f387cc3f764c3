// femservo doctor [--deploy FILE] [--host H]: the preflight of a host. Each
// check says ok, warn or FAIL, and what to do; exit 0 only when nothing
// failed (the deployment's part on this host can run), 1 otherwise.
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "procs/femservo_tool/commands.h"
#include "procs/femservo_tool/doctor_checks.h"
#include "procs/runtime/command_authority.h"
#include "procs/runtime/lcm_url.h"

namespace femservo::tool {
namespace {

struct DoctorArgs {
  std::string deploy;
  std::string host;
  std::string lcm_url;
  std::string log_dir;
  double listen = 2.0;
};

std::string Hostname() {
  char name[256] = {0};
  gethostname(name, sizeof(name) - 1);
  return name;
}

int Run(const DoctorArgs& a) {
  Deployment d;
  if (!a.deploy.empty()) d = LoadDeployment(a.deploy);
  const std::string url = !a.lcm_url.empty() ? a.lcm_url : !a.deploy.empty() ? d.lcm_url : Url("");
  std::string host = a.host;
  if (host.empty()) host = d.Hosts().size() == 1 ? d.Hosts().front() : Hostname();
  const std::vector<const ProcessSpec*> local = a.deploy.empty() ? std::vector<const ProcessSpec*>{} : d.ForHost(host);
  if (!a.deploy.empty() && local.empty()) {
    std::fprintf(stderr, "femservo doctor: %s has no process on host '%s' (--host names one of its hosts)\n",
                 a.deploy.c_str(), host.c_str());
    return 2;
  }
  std::vector<Finding> findings = {CheckLcm(ProcessLcmUrl(url)), CheckLcm(ImageLcmUrl(url)), CheckLoopback(),
                                   CheckKeyFile(d.unauthenticated ? "" : d.key_file)};
  bool realtime = a.deploy.empty();
  for (const ProcessSpec* p : local) realtime = realtime || IsKind(*p, "robot_bridge") || IsKind(*p, "controller");
  if (realtime) {
    findings.push_back(CheckRealtimeLimits());
    findings.push_back(CheckGovernor());
  }
  for (Finding& f : CheckBackends(local)) findings.push_back(std::move(f));
  std::string sessions = a.log_dir;
  if (sessions.empty()) {
    try {
      sessions = StateDir();
    } catch (const std::runtime_error&) {
      sessions = ".";
    }
  }
  findings.push_back(CheckDisk(sessions));
  std::vector<std::string> others;
  for (const std::string& h : d.Hosts()) {
    if (h != host) others.push_back(h);
  }
  for (Finding& f : CheckClocks(ProcessLcmUrl(url), others, a.listen)) findings.push_back(std::move(f));

  int failed = 0, warned = 0;
  std::printf("femservo doctor: host %s%s\n", host.c_str(), a.deploy.empty() ? "" : (", " + a.deploy).c_str());
  for (const Finding& f : findings) {
    std::printf("  %-4s  %-24s %s\n", VerdictName(f.verdict), f.name.c_str(), f.detail.c_str());
    if (!f.fix.empty()) std::printf("        %-24s fix: %s\n", "", f.fix.c_str());
    failed += f.verdict == Verdict::kFail ? 1 : 0;
    warned += f.verdict == Verdict::kWarn ? 1 : 0;
  }
  std::printf("%s: %d failed, %d warnings\n", failed == 0 ? "ready" : "NOT ready", failed, warned);
  return failed == 0 ? 0 : 1;
}

}  // namespace

void AddDoctorCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("doctor",
                                 "preflight of this host: LCM, loopback, key, real-time limits, governor, "
                                 "hardware libraries, disk, other hosts' clocks; exit 0 when ready");
  auto a = std::make_shared<DoctorArgs>();
  cmd->add_option("--deploy", a->deploy, "the deployment this host runs a part of")->check(CLI::ExistingFile);
  cmd->add_option("--host", a->host, "which of its hosts this is (default: the hostname)");
  cmd->add_option("--lcm-url", a->lcm_url, "LCM URL (default: the deployment's, else $LCM_DEFAULT_URL)");
  cmd->add_option("--log-dir", a->log_dir, "where sessions are recorded (default ~/.local/state/femservo)");
  cmd->add_option("--listen", a->listen, "s to listen to the other hosts' HEARTBEAT (default 2)")
      ->check(CLI::Range(0.1, 60.0));
  cmd->callback([a, rc] {
    try {
      *rc = Run(*a);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "femservo doctor: %s\n", e.what());
      *rc = 1;
    }
  });
}

}  // namespace femservo::tool
