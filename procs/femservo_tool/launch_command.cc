// femservo launch: start this host's processes of a deployment and watch them.
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include <pwd.h>
#include <unistd.h>

#include "procs/femservo_tool/commands.h"
#include "procs/femservo_tool/launcher.h"
#include "procs/femservo_tool/systemd_units.h"
#include "procs/runtime/command_authority.h"
#include "procs/runtime/command_key.h"

namespace femservo::tool {
namespace {

struct LaunchArgs {
  std::string file;
  std::string host;
  bool all_hosts = false;
  std::string emit_systemd;
  UnitOptions units;  // --bin-dir, --user (for --emit-systemd)
  double duration = 0.0;
  bool quiet = false;
  std::string lcm_url;          // --lcm-url ("" = $LCM_DEFAULT_URL, else the deployment's)
  std::string log_dir;  // the session folder goes below it ("" = StateDir()/sessions)
  SimTime sim;
  bool sim_requested = false;  // --time-factor given (even 0, which is refused)
  bool print_config = false;   // print the deployment as loaded and exit
};

std::string ThisHost() {
  char name[256] = {0};
  gethostname(name, sizeof(name) - 1);
  return name;
}

// The one who asked: under sudo, the user behind it; root is no User= line.
std::string CurrentUser() {
  const char* sudo = std::getenv("SUDO_USER");
  if (sudo != nullptr && *sudo != '\0') return sudo;
  const passwd* pw = getpwuid(geteuid());
  if (pw == nullptr || std::string(pw->pw_name) == "root") return "";
  return pw->pw_name;
}

std::string Stamp() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d_%H%M%S", std::localtime(&t));
  return buf;
}

// The URL, as every other command takes it: --lcm-url, else $LCM_DEFAULT_URL,
// else the deployment's own. Checked again as the deployment's would be.
void ApplyUrl(const LaunchArgs& a, Deployment* d) {
  const char* env = std::getenv("LCM_DEFAULT_URL");
  const std::string url = !a.lcm_url.empty() ? a.lcm_url : (env != nullptr && *env != '\0') ? env : "";
  if (url.empty() || url == d->lcm_url) return;
  d->lcm_url = url;
  try {
    d->CheckConsistent();
  } catch (const ConfigError& e) {
    throw e.InFile(a.file + " with LCM URL " + url);
  }
  std::printf("launch: LCM URL %s (%s)\n", url.c_str(), a.lcm_url.empty() ? "$LCM_DEFAULT_URL" : "--lcm-url");
}

// Every deployment authenticates: its key_file, else $FEMSERVO_KEY_FILE, else
// the host key (made once, private, outside the checkout), unless it says
// unauthenticated: true.
void ApplyKey(Deployment* d) {
  if (d->unauthenticated) return;  // the launcher says so loudly
  // The order of docs/SECURITY.md, as the tools resolve it: the deployment's
  // key_file, else $FEMSERVO_KEY_FILE, else the host key (made once).
  try {
    d->key_file = ResolveKeyFile("", d->key_file);
  } catch (const std::runtime_error& e) {
    throw ConfigError("key_file", e.what());
  }
  // The key must be usable here before anything starts (each process would
  // refuse it anyway, one restart at a time).
  CommandKey::LoadFile(d->key_file);
}

int Run(const LaunchArgs& a) {
  Deployment d = LoadDeployment(a.file);
  if (a.print_config) {
    std::fputs(PrintConfig(d, "deployment " + a.file + " (paths resolved)").c_str(), stdout);
    return 0;
  }
  if (!a.emit_systemd.empty()) {
    const int n = WriteSystemdUnits(d, a.emit_systemd, a.units);
    std::printf("wrote %d unit files for %zu host(s) under %s\n", n, d.Hosts().size(), a.emit_systemd.c_str());
    return 0;
  }
  std::string host = a.host;
  if (a.all_hosts) {
    host = "";
  } else if (host.empty()) {
    // One-host deployments name "localhost"; otherwise this machine's hostname.
    host = d.Hosts().size() == 1 ? d.Hosts().front() : ThisHost();
  }
  if (a.sim_requested) {
    try {
      CheckSimTimeDeployment(d, host, a.sim);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "femservo launch: %s\n", e.what());
      return 2;
    }
    std::printf("launch: simulated time at %g of real time (SIM_CLOCK, %g ms ticks)\n", a.sim.time_factor,
                1e3 * a.sim.tick);
  }
  ApplyUrl(a, &d);
  ApplyKey(&d);
  std::fflush(stdout);
  // Beside the host key, not in whatever folder launch runs from (a
  // checkout, a test's source folder, / under systemd).
  std::string log_dir = a.log_dir;
  if (log_dir.empty()) {
    try {
      log_dir = StateDir() + "/sessions";
    } catch (const std::runtime_error& e) {
      throw ConfigError("--log-dir", e.what());
    }
  }
  Launcher launcher(d, host, !a.quiet, log_dir + "/" + Stamp() + "_" + d.name + ".launch", a.sim);
  launcher.StartAll();
  const int failed = launcher.Supervise(a.duration);  // an exception: ~Launcher brings the robot to rest first
  launcher.StopAll();
  return failed == 0 ? 0 : 1;
}

}  // namespace

void AddLaunchCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("launch", "start a deployment's processes on this host, watch and restart them");
  auto a = std::make_shared<LaunchArgs>();
  cmd->add_option("DEPLOYMENT", a->file, "deployment YAML (e.g. deploy/sim-one-host.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--host", a->host, "start the processes of this host (default: this machine's hostname; "
                                     "a one-host deployment starts everything)");
  cmd->add_flag("--all-hosts", a->all_hosts, "start every process here, whatever its host (tests, demos)");
  cmd->add_option("--emit-systemd", a->emit_systemd, "write systemd units for every host into this folder and exit");
  cmd->add_option("--bin-dir", a->units.bin_dir,
                  "where the binaries are on the hosts (for --emit-systemd; default: where this femservo finds them)");
  a->units.user = CurrentUser();
  cmd->add_option("--user", a->units.user,
                  "the account the units run as (for --emit-systemd; default: " +
                      (a->units.user.empty() ? std::string("root") : a->units.user) + ")");
  cmd->add_option("--duration", a->duration, "stop after this many seconds (default: at Ctrl-C)");
  cmd->add_flag("--quiet", a->quiet, "no live status table");
  cmd->add_flag("--print-config", a->print_config, "print the deployment as loaded (YAML, paths resolved) and exit");
  cmd->add_option("--lcm-url", a->lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else the deployment's lcm_url)");
  cmd->add_option("--log-dir", a->log_dir,
                  "folder of the session folders; each process writes <log-dir>/<time>_<deployment>.launch/<name>.log "
                  "(default ~/.local/state/femservo/sessions)");
  cmd->add_option("--time-factor", a->sim.time_factor,
                  "run the simulated system at this fraction of real time, in (0, 1]: starts `femservo simclock` "
                  "first and passes --sim-clock to every process (simulated backends only)");
  cmd->add_option("--tick", a->sim.tick, "with --time-factor: s of simulated time per SIM_CLOCK message (default 0.001)");
  cmd->callback([=] {
    a->sim_requested = cmd->count("--time-factor") > 0;
    *rc = Run(*a);
  });
}

}  // namespace femservo::tool
