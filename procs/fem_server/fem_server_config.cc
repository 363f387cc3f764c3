#include "procs/fem_server/fem_server_config.h"

#include <stdexcept>

namespace femservo {
namespace {

void ReadTracking(ConfigNode& n, fem::TrackingParams* t) {
  n.Get("stiffness", &t->stiffness);
  n.Get("cloud_to_mesh_weight", &t->cloud_to_mesh_weight);
  n.Get("use_mesh_to_cloud", &t->use_mesh_to_cloud);
  n.Get("use_cloud_to_mesh", &t->use_cloud_to_mesh);
  n.Get("slide_along_surface", &t->slide_along_surface);
  n.Get("outlier_k", &t->outlier_k);
  n.Get("outlier_min_margin", &t->outlier_min_margin);
  n.Get("max_distance", &t->max_distance);
  n.Get("damping", &t->damping);
  n.Get("max_cloud_points", &t->max_cloud_points);
  n.Get("min_depth", &t->min_depth);
  n.Get("visibility_resolution_px", &t->visibility_resolution_px);
  n.Get("visibility_depth_tolerance", &t->visibility_depth_tolerance);
  n.Get("min_facing_cos", &t->min_facing_cos);
}

void ReadAlignment(ConfigNode& n, AlignmentConfig* a) {
  n.Get("enabled", &a->enabled);
  n.Get("timeout", &a->timeout);
  n.Get("max_rms", &a->max_rms);
  n.Get("max_iterations", &a->icp.max_iterations);
  n.Get("max_distance", &a->icp.max_distance);
  n.Get("trim_fraction", &a->icp.trim_fraction);
  n.Get("max_cloud_points", &a->icp.max_cloud_points);
}

}  // namespace

void FemServerConfig::Read(ConfigNode& n) {
  if (n.Has("object")) {
    ConfigNode o = n.Child("object");
    object.Read(o);
  }
  n.Get("rate", &rate);
  n.Get("compute_J_S", &compute_J_S);
  n.Get("object_jacobians", &object_jacobians);
  n.Get("gamma_from", &gamma_from);
  if (n.Has("tracking")) {
    ConfigNode t = n.Child("tracking");
    ReadTracking(t, &tracking);
  }
  if (n.Has("alignment")) {
    ConfigNode a = n.Child("alignment");
    ReadAlignment(a, &alignment);
  }
  n.Get("compensate_cloud_motion", &compensate_cloud_motion);
  n.Get("untracked_after", &untracked_after);
  n.Get("cloud_max_age", &cloud_max_age);
  n.Get("cloud_max_points", &cloud_max_points);
  n.Get("robot_state_timeout", &robot_state_timeout);
  n.Get("max_node_speed", &max_node_speed);
  n.Get("fem_state_rate", &fem_state_rate);
}

void FemServerConfig::Validate() const {
  object.Validate();
  CheckRange("rate", rate, 1.0, 1000.0);
  if (gamma_from != "tracking" && gamma_from != "object" && gamma_from != "held") {
    throw ConfigError("gamma_from", "'" + gamma_from + "': expected tracking, object or held");
  }
  try {
    tracking.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("tracking", e.what());
  }
  try {
    alignment.icp.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("alignment", e.what());
  }
  CheckRange("alignment.timeout", alignment.timeout, 0.0, 60.0);
  CheckRange("alignment.max_rms", alignment.max_rms, 1e-4, 0.05);
  CheckRange("untracked_after", untracked_after, 0.01, 10.0);
  CheckRange("cloud_max_age", cloud_max_age, 0.01, 10.0);
  CheckRange("cloud_max_points", static_cast<double>(cloud_max_points), 10.0, 1e7);
  CheckRange("robot_state_timeout", robot_state_timeout, 0.01, 10.0);
  CheckRange("max_node_speed", max_node_speed, 0.01, 1000.0);
  CheckRange("fem_state_rate", fem_state_rate, 0.0, 100.0);
}

}  // namespace femservo
