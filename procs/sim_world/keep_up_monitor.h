#pragma once
/// @file
/// Whether sim_world keeps up with its clock: the cost of its physics steps
/// (wall and thread CPU time) against physics_step, and the loop's missed
/// periods, over windows of a few wall seconds. Pure: the caller measures and
/// passes the figures in, so it is tested with made-up numbers.
///
/// On the wall clock the true object must step physics_step of simulated
/// time every physics_step of real time; on SIM_CLOCK at time factor F it has
/// physics_step / F of wall time per step. It falls behind when more than
/// `tolerance` of the loop's periods in a window were missed (overruns): the
/// true object then runs slower than the clock, by that fraction.

#include <cstdint>
#include <optional>
#include <string>

namespace femservo {

/// The figures of one window and what they mean.
struct KeepUpVerdict {
  bool simulated = false;       ///< on SIM_CLOCK (else the wall clock)
  double physics_step = 0.0;    ///< s of simulated time per step
  double time_factor = 1.0;     ///< the clock's simulated s per wall s (1 on the wall clock; 0 unknown)
  double window = 0.0;          ///< wall s the figures cover
  double measured_factor = 0.0; ///< clock s elapsed / wall s over the window
  int64_t ticks = 0;            ///< loop periods run in the window
  int64_t missed = 0;           ///< loop periods missed (overruns) in the window
  int64_t steps = 0;            ///< physics steps timed in the window (0: none, e.g. no ROBOT_STATE yet)
  double step_wall = 0.0;       ///< s, mean wall time of a physics step
  double step_cpu = 0.0;        ///< s, mean thread CPU time of a physics step
  bool keeps_up = true;
  /// When it does not keep up: a time factor it would (0.8 of what it
  /// managed, rounded down to 0.05, at least 0.05).
  double suggested_factor = 1.0;

  /// Wall seconds a step may take at this time factor.
  double budget() const;
  /// For HEARTBEAT's detail and the log: what it measured and, when it falls
  /// behind, the fix. "" on the wall clock when it keeps up.
  std::string Describe() const;
};

class KeepUpMonitor {
 public:
  /// `physics_step` s > 0; `window` wall s > 0; `tolerance` in [0, 1], the
  /// fraction of missed periods tolerated. Throws std::invalid_argument.
  KeepUpMonitor(double physics_step, double window, double tolerance, bool simulated);

  /// One physics step's wall and thread CPU time, s.
  void AddStep(double wall, double cpu);
  /// Once per loop period, at wall time `wall_now` and clock time `clock_now`
  /// (s), with the loop's overruns since start and the clock's time factor
  /// (1 on the wall clock). When `window` wall s have passed since the
  /// window began (the first call begins one), returns its verdict and begins
  /// the next; nullopt otherwise.
  std::optional<KeepUpVerdict> Tick(double wall_now, double clock_now, int64_t overruns, double time_factor);

 private:
  void Begin(double wall_now, double clock_now, int64_t overruns);

  double physics_step_;
  double window_;
  double tolerance_;
  bool simulated_;
  bool begun_ = false;
  double wall_start_ = 0.0;
  double clock_start_ = 0.0;
  int64_t overruns_start_ = 0;
  int64_t ticks_ = 0;
  int64_t steps_ = 0;
  double step_wall_sum_ = 0.0;
  double step_cpu_sum_ = 0.0;
};

}  // namespace femservo
