#include "procs/sim_world/sim_world_config.h"

namespace femservo {

SimWorldConfig::SimWorldConfig() {
  object.mesh = "fem_server/objects/foam_block_fine.msh";
  object.params.young_modulus = 65e3;   // model default 50 kPa: +30 %
  object.params.poisson_ratio = 0.3;    // model 0.35
  object.params.density = 45.0;         // model 40
  object.params.rayleigh_mass = 0.05;   // model 0.1
  object.params.rayleigh_stiffness = 0.005;
}

void SimWorldConfig::Read(ConfigNode& n) {
  ConfigNode o = n.Child("object");
  object.Read(o);
  n.Get("physics_step", &physics_step);
  n.Get("truth_rate", &truth_rate);
  n.Get("marker_size", &marker_size);
  n.Get("robot_state_timeout", &robot_state_timeout);
  n.Get("max_push_force", &max_push_force);
  n.Get("keep_up_window", &keep_up_window);
  n.Get("keep_up_tolerance", &keep_up_tolerance);
}

void SimWorldConfig::Validate() const {
  object.Validate();
  CheckRange("physics_step", physics_step, 1e-4, 0.05);
  CheckRange("truth_rate", truth_rate, 1.0, 120.0);
  CheckRange("marker_size", marker_size, 0.005, 0.2);
  CheckRange("robot_state_timeout", robot_state_timeout, 0.01, 10.0);
  CheckRange("max_push_force", max_push_force, 0.0, 100.0);
  CheckRange("keep_up_window", keep_up_window, 0.5, 60.0);
  CheckRange("keep_up_tolerance", keep_up_tolerance, 0.0, 1.0);
}

}  // namespace femservo
