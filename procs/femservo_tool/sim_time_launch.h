#pragma once
/// @file
/// `femservo launch --time-factor F`: the whole simulated system on SIM_CLOCK
/// at F of real time. Which deployments may run so, and the clock source the
/// launcher starts before every other process.

#include <string>

#include "procs/femservo_tool/deployment.h"

namespace femservo::tool {

/// What the launcher needs to run a deployment on simulated time.
struct SimTime {
  double time_factor = 0.0;  ///< simulated s per wall s, (0, 1]; 0 = wall clock (no SIM_CLOCK)
  double tick = 1e-3;        ///< s of simulated time per SIM_CLOCK message
  bool enabled() const { return time_factor > 0.0; }
};

/// Throws std::invalid_argument, saying why and what to do, when `d` cannot
/// run on simulated time started from `host` ("" = every host): a time
/// factor outside (0, 1] or a tick outside [0.1, 10] ms; a process on another
/// host (one SIM_CLOCK must drive them all); a robot_bridge or
/// camera_capture whose config names a backend other than `sim` (a real
/// robot or camera runs in real time, it cannot follow simulated time).
void CheckSimTimeDeployment(const Deployment& d, const std::string& host, const SimTime& sim);

/// The `femservo simclock` process the launcher starts first (name
/// "sim_clock", binary "femservo"; not restarted when it dies: simulated time
/// then stands still, the robot with it).
ProcessSpec SimClockSpec(const std::string& host);

/// Its argv after the binary: "simclock --name ... --lcm-url ... --time-factor F --tick S".
std::vector<std::string> SimClockArgs(const ProcessSpec& spec, const std::string& lcm_url, const SimTime& sim);

}  // namespace femservo::tool
