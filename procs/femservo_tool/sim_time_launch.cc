#include "procs/femservo_tool/sim_time_launch.h"

#include <sstream>
#include <stdexcept>

namespace femservo::tool {
namespace {

std::string Format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void CheckSimTimeDeployment(const Deployment& d, const std::string& host, const SimTime& sim) {
  if (!(sim.time_factor > 0.0 && sim.time_factor <= 1.0)) {
    throw std::invalid_argument("--time-factor " + Format(sim.time_factor) +
                                " is outside (0, 1]: it is the fraction of real time the simulation runs at");
  }
  if (!(sim.tick >= 1e-4 && sim.tick <= 0.01)) {
    throw std::invalid_argument("--tick " + Format(sim.tick) + " s is outside [0.0001, 0.01]");
  }
  for (const ProcessSpec& p : d.processes) {
    if (!host.empty() && p.host != host) {
      throw std::invalid_argument("--time-factor: process " + p.name + " runs on host " + p.host + ", not on " +
                                  host + "; one SIM_CLOCK must drive the whole system: launch it on one host "
                                         "(--all-hosts)");
    }
    if (!IsKind(p, "robot_bridge") && !IsKind(p, "camera_capture")) continue;
    const std::string backend = ConfiguredBackend(p);
    if (backend != "sim") {
      throw std::invalid_argument("--time-factor: process " + p.name + " has backend '" + backend + "' (" +
                                  p.config + "): a real robot or camera runs in real time and cannot follow "
                                             "simulated time; only a simulated deployment can run slower");
    }
  }
}

ProcessSpec SimClockSpec(const std::string& host) {
  ProcessSpec spec;
  spec.name = "sim_clock";
  spec.binary = "femservo";
  spec.host = host.empty() ? "localhost" : host;
  spec.start_timeout = 10.0;
  // Not restarted: a new clock would start at today's wall time, a jump
  // forward of all the time the simulation lost, which every process would
  // integrate at once. Without it simulated time stands still: nothing moves.
  spec.restart = false;
  return spec;
}

std::vector<std::string> SimClockArgs(const ProcessSpec& spec, const std::string& lcm_url, const SimTime& sim) {
  return {"simclock", "--name", spec.name, "--lcm-url", lcm_url, "--time-factor", Format(sim.time_factor),
          "--tick", Format(sim.tick)};
}

}  // namespace femservo::tool
