#include "procs/sim_world/keep_up_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace femservo {
namespace {

std::string Ms(double s) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3g ms", 1e3 * s);
  return b;
}

}  // namespace

double KeepUpVerdict::budget() const {
  return time_factor > 0.0 ? physics_step / time_factor : physics_step;
}

std::string KeepUpVerdict::Describe() const {
  char b[400];
  const std::string steps_text =
      steps > 0 ? "true object steps take " + Ms(step_wall) + " (" + Ms(step_cpu) + " CPU)" : "no steps timed";
  if (keeps_up) {
    if (!simulated) return "";
    std::snprintf(b, sizeof(b), "follows SIM_CLOCK at time factor %.2f (measured %.2f); %s of a %s budget",
                  time_factor, measured_factor, steps_text.c_str(), Ms(budget()).c_str());
    return b;
  }
  char at[96] = "";
  if (simulated) {
    std::snprintf(at, sizeof(at), " with SIM_CLOCK at time factor %.2f", time_factor);
  }
  const std::string budget_text = simulated ? " (" + Ms(budget()) + " of wall time at that factor)" : "";
  std::snprintf(b, sizeof(b),
                "cannot keep up%s: %s for a %s physics step%s; %lld of %lld steps missed in %.1f s: "
                "run the simulation slower, femservo launch --time-factor %.2f",
                at, steps_text.c_str(), Ms(physics_step).c_str(), budget_text.c_str(),
                static_cast<long long>(missed), static_cast<long long>(ticks + missed), window, suggested_factor);
  return b;
}

KeepUpMonitor::KeepUpMonitor(double physics_step, double window, double tolerance, bool simulated)
    : physics_step_(physics_step), window_(window), tolerance_(tolerance), simulated_(simulated) {
  if (!(physics_step > 0.0)) throw std::invalid_argument("KeepUpMonitor: physics_step " + std::to_string(physics_step) + " s must be > 0");
  if (!(window > 0.0)) throw std::invalid_argument("KeepUpMonitor: window " + std::to_string(window) + " s must be > 0");
  if (!(tolerance >= 0.0 && tolerance <= 1.0)) {
    throw std::invalid_argument("KeepUpMonitor: tolerance " + std::to_string(tolerance) + " outside [0, 1]");
  }
}

void KeepUpMonitor::AddStep(double wall, double cpu) {
  ++steps_;
  step_wall_sum_ += wall;
  step_cpu_sum_ += cpu;
}

std::optional<KeepUpVerdict> KeepUpMonitor::Tick(double wall_now, double clock_now, int64_t overruns,
                                                 double time_factor) {
  if (!begun_) Begin(wall_now, clock_now, overruns);
  ++ticks_;
  const double elapsed = wall_now - wall_start_;
  if (elapsed < window_) return std::nullopt;

  KeepUpVerdict v;
  v.simulated = simulated_;
  v.physics_step = physics_step_;
  v.time_factor = simulated_ ? time_factor : 1.0;
  v.window = elapsed;
  v.measured_factor = (clock_now - clock_start_) / elapsed;
  v.ticks = ticks_;
  v.missed = std::max<int64_t>(0, overruns - overruns_start_);
  v.steps = steps_;
  v.step_wall = steps_ > 0 ? step_wall_sum_ / static_cast<double>(steps_) : 0.0;
  v.step_cpu = steps_ > 0 ? step_cpu_sum_ / static_cast<double>(steps_) : 0.0;
  const double done = static_cast<double>(v.ticks) / static_cast<double>(v.ticks + v.missed);
  v.keeps_up = 1.0 - done <= tolerance_;
  // The factor it could follow: what it managed of this one, and what its
  // step cost allows; 0.8 of that leaves room for the rest of the host.
  const double factor = v.time_factor > 0.0 ? v.time_factor : 1.0;
  double could = factor * done;
  if (v.step_wall > 0.0) could = std::min(could, physics_step_ / v.step_wall);
  v.suggested_factor = std::max(0.05, std::floor(20.0 * 0.8 * could + 1e-9) / 20.0);  // 1e-9: 0.25 is 0.2499...

  Begin(wall_now, clock_now, overruns);  // this tick closes the window; the next begins after it
  return v;
}

void KeepUpMonitor::Begin(double wall_now, double clock_now, int64_t overruns) {
  begun_ = true;
  wall_start_ = wall_now;
  clock_start_ = clock_now;
  overruns_start_ = overruns;
  ticks_ = 0;
  steps_ = 0;
  step_wall_sum_ = 0.0;
  step_cpu_sum_ = 0.0;
}

}  // namespace femservo
