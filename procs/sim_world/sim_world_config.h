#pragma once
/// @file
/// sim_world.yaml: the simulated true object.

#include "procs/fem_common/object_config.h"

namespace femservo {

struct SimWorldConfig {
  /// The true object: by default the finer mesh, 30 % stiffer than the model's
  /// default (the model's stiffness error of the issue), denser and less damped.
  ObjectConfig object;
  double physics_step = 1.0 / 250.0;  ///< s, backward Euler step of the truth
  double truth_rate = 30.0;           ///< Hz, SIM_OBJECT_TRUTH (the camera rate)
  double marker_size = 0.02;          ///< m, AprilTag side drawn by the sim camera
  double robot_state_timeout = 0.5;   ///< s without ROBOT_STATE: the object holds still, flagged
  double max_push_force = 5.0;        ///< N: a SIM_PUSH above this is rejected (a foam block weighs ~0.1 N)
  /// Keeping up with the clock (keep_up_monitor.h): judged over windows of
  /// this many wall seconds ...
  double keep_up_window = 2.0;
  /// ... falling behind when more than this fraction of physics steps is missed.
  double keep_up_tolerance = 0.05;

  SimWorldConfig();
  void Read(ConfigNode& n);
  void Validate() const;
};

}  // namespace femservo
