#pragma once
/// @file
/// A closed-loop simulation scenario (YAML): which process configs to run,
/// the task, and what to vary. Paths are relative to the scenario file.
///
///   name: exp2
///   duration: 8.0                # s of simulated time
///   seed: 1                      # camera noise, feature noise
///   features_from: markers       # markers (rendered camera + AprilTag tracker) | ideal (true markers + noise)
///   feature_noise: 0.0005        # m per axis, ideal features
///   latency: 0.033               # s from exposure to cloud and features (transfer + segmentation)
///   fixed: false                 # the object's "static" group clamped (paper experiment 2), world and model
///   world: ../sim_world.yaml     # sim_world's config (the truth)
///   model: ../fem_server.yaml    # fem_server's config (the model)
///   controller: ../controller.yaml
///   law: dynamic                 # overrides the controller's law: dynamic | quasi_static | broyden
///   bridge: ../robot_bridge.yaml
///   segmenter: ../segmenter.yaml
///   marker_tracker: ../marker_tracker.yaml
///   start_after: 1.5             # s: the task starts when the model has aligned and settled
///   task:
///     features: [1]
///     offsets: [[0.0, -0.02, 0.0]]   # m, in C, from each feature's position at start; one 3F row per step
///     tolerance: 0.002
///     hold: 0.3
///   push: {at: 4.0, duration: 0.3, force: [0.0, 0.0, 1.0]}   # N in B on the feature nodes' neighbourhood; optional

#include <string>
#include <vector>

#include <Eigen/Core>

#include "procs/runtime/config.h"

namespace femservo {

struct PushConfig {
  bool enabled = false;
  double at = 0.0;
  double duration = 0.2;
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
  double radius = 0.02;
};

struct Scenario {
  std::string name = "scenario";
  std::string dir;  ///< folder of the scenario file (paths below are resolved against it)
  double duration = 8.0;
  int seed = 1;
  std::string features_from = "markers";
  double feature_noise = 0.0005;
  double latency = 0.033;
  bool fixed = false;
  std::string world = "../sim_world.yaml";
  std::string model = "../fem_server.yaml";
  std::string controller = "../controller.yaml";
  std::string law;
  std::string bridge = "../robot_bridge.yaml";
  std::string segmenter = "../segmenter.yaml";
  std::string marker_tracker = "../marker_tracker.yaml";
  double start_after = 1.5;
  std::vector<int> feature_ids = {1};
  std::vector<Eigen::VectorXd> offsets;
  double tolerance = 0.002;
  double hold = 0.3;
  PushConfig push;
  /// Optional overrides of the model's and the world's Young's modulus (Pa; 0: keep the configs').
  double model_young_modulus = 0.0;
  double world_young_modulus = 0.0;

  void Read(ConfigNode& n);
  void Validate() const;
  /// `path` resolved against dir (absolute paths unchanged).
  std::string Resolve(const std::string& path) const;
};

/// Loads a scenario file (throws ConfigError naming the file and key).
Scenario LoadScenario(const std::string& path);

}  // namespace femservo
