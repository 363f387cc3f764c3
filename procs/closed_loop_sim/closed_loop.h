#pragma once
/// @file
/// The closed-loop simulator: the processes' cores composed in one process
/// on a simulated clock, deterministic for a seed, as fast as the machine
/// allows. Per 1 ms: the bridge core ticks the simulated Panda; per physics
/// step: the true object (sim_world's SimObject) follows the gripper; per
/// camera frame: the sim camera renders the truth, the segmenter makes the
/// cloud, the marker tracker (or ideal markers + noise) the features, both
/// delivered after `latency`; per model step: fem_server's TrackedModel;
/// per control cycle: the controller's ServoController, its command given
/// to the bridge core 1 ms later. Messages pass through the same
/// translators the processes use (deformation_model_t, feature_points_t).

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "controller/task_failure.h"
#include "procs/closed_loop_sim/scenario.h"

namespace femservo {

/// The outcome of one run.
struct SimSummary {
  std::string scenario;
  std::string law;
  bool converged = false;          ///< every step of the task reached
  double time_to_converge = -1;    ///< s after the task started, to the last step reached, hold included (-1: not)
  double time_to_band = -1;        ///< s after the task started until every feature first entered the band of the last step
  std::vector<int> feature_ids;
  std::vector<double> final_error; ///< m, per feature, measured (what the controller sees)
  std::vector<double> final_true_error;  ///< m, per feature, true marker vs target
  double max_overshoot = 0;        ///< m, largest error growth past the first entry into the band
  std::string stop_reason;         ///< why the task stopped, "" when it did not
  control::TaskFailure failure = control::TaskFailure::kNone;  ///< the controller's verdict when it failed
  int stops = 0;                   ///< control cycles of the running task that commanded a stop
  double first_held = -1;          ///< s after the task started when the workspace first held the gripper (-1: never)
  double ended = -1;               ///< s after the task started when it failed (-1: did not)
  bool left_workspace = false;     ///< the gripper went outside the bridge's workspace box
  double sim_time = 0;             ///< s simulated
  double wall_time = 0;            ///< s taken
  /// One line: time to converge and final error per feature.
  std::string Line() const;
};

class ClosedLoop {
 public:
  /// Loads every config the scenario names (throws ConfigError).
  explicit ClosedLoop(const Scenario& scenario);
  ~ClosedLoop();
  /// Runs the scenario; writes one CSV row per control cycle to `csv` (if
  /// not null, header first); calls `progress` about every simulated second.
  SimSummary Run(std::ostream* csv, const std::function<void(double t, double error)>& progress = nullptr);
  /// Prints the model's events (alignment, recoveries) to stderr (default on).
  void LogEvents(bool on) { log_events_ = on; }
  /// Saves every `every`-th rendered colour frame as <dir>/frame_<seq>.png (0: none).
  void SaveFrames(const std::string& dir, int every) {
    frame_dir_ = dir;
    frame_every_ = every;
  }

 private:
  struct Parts;     // the cores and their configs
  struct RunState;  // one Run's messages between the stages
  Scenario scenario_;
  std::unique_ptr<Parts> parts_;
  std::string frame_dir_;
  int frame_every_ = 0;
  bool log_events_ = true;
};

}  // namespace femservo
