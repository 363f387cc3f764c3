#pragma once
/// @file
/// A closed-loop simulation scenario (YAML): which process configs to run,
/// the task, and what to vary. Paths are relative to the scenario file.
/// `femservo_closed_loop_sim --print-config SCENARIO` prints every key with
/// its value, doc and bounds; config/scenarios/ holds examples.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/name_value.h"
#include "procs/runtime/config_archive.h"

namespace femservo {

struct PushConfig {
  double at = -1.0;
  double duration = 0.2;
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
  double radius = 0.02;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(at).Doc("s of simulated time (negative: no push)").Range(-1.0, 1e4));
    a->Visit(FEMSERVO_NVP(duration).Doc("s").Range(0.0, 1e4));
    a->Visit(FEMSERVO_NVP_AS("force", force_B)
                 .Doc("N in B, spread over the feature nodes' neighbourhood")
                 .Range(-100.0, 100.0));
    a->Visit(FEMSERVO_NVP(radius).Doc("m, of that neighbourhood").Range(1e-4, 1.0));
  }
  /// A push is configured (at >= 0).
  bool enabled() const { return at >= 0.0; }
};

/// A spell of lost markers: the task's features measured invalid (a marker
/// hidden, or missed by the detector).
struct DropoutConfig {
  double at = -1.0;
  double duration = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(at).Doc("s of simulated time (negative: none)").Range(-1.0, 1e4));
    a->Visit(FEMSERVO_NVP(duration).Doc("s").Range(0.0, 1e4));
  }
  bool Covers(double t) const { return at >= 0.0 && t >= at && t < at + duration; }
};

/// The task's keys, over the Scenario's fields that hold them.
struct ScenarioTaskKeys {
  std::vector<int>* features;
  std::vector<Eigen::VectorXd>* offsets;
  double* tolerance;
  double* hold;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(MakeNameValue("features", features)
                 .Doc("marker ids of the task's feature points")
                 .Range(0, 586)
                 .Required()
                 .NonEmpty());
    a->Visit(MakeNameValue("offsets", offsets)
                 .Doc("m, in C, from each feature's start; one 3F row per step")
                 .Range(-2.0, 2.0)
                 .Required()
                 .NonEmpty());
    for (const Eigen::VectorXd& o : *offsets) {
      a->Check(o.size() == 3 * static_cast<Eigen::Index>(features->size()), "offsets",
               "each step needs 3 numbers per feature");
    }
    a->Visit(MakeNameValue("tolerance", tolerance).Doc("m").Range(1e-4, 0.1));
    a->Visit(MakeNameValue("hold", hold).Doc("s within tolerance that ends a step").Range(0.0, 10.0));
  }
};

struct Scenario {
  std::string name = "scenario";
  std::string dir;  ///< folder of the scenario file (paths below are resolved against it); not a key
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
  double start_wait = 5.0;
  std::vector<int> feature_ids = {1};
  std::vector<Eigen::VectorXd> offsets;
  double tolerance = 0.002;
  double hold = 0.3;
  PushConfig push;
  DropoutConfig dropout;
  double model_young_modulus = 0.0;
  double world_young_modulus = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(name));
    a->Visit(FEMSERVO_NVP(duration).Doc("s of simulated time").Range(0.1, 600.0));
    a->Visit(FEMSERVO_NVP(seed).Doc("camera noise, feature noise").Range(0, 2147483647));
    a->Visit(FEMSERVO_NVP(features_from)
                 .Doc("rendered camera + AprilTag tracker, or true markers + noise")
                 .OneOf({"markers", "ideal"}));
    a->Visit(FEMSERVO_NVP(feature_noise).Doc("m per axis, ideal features").Range(0.0, 0.05));
    a->Visit(FEMSERVO_NVP(latency).Doc("s from exposure to cloud and features").Range(0.0, 1.0));
    a->Visit(FEMSERVO_NVP(fixed).Doc("the object's static group clamped (paper experiment 2), world and model"));
    a->Visit(FEMSERVO_NVP(world).Doc("sim_world's config (the truth), relative to this file"));
    a->Visit(FEMSERVO_NVP(model).Doc("fem_server's config (the model)"));
    a->Visit(FEMSERVO_NVP(controller));
    a->Visit(FEMSERVO_NVP(law).Doc("overrides the controller's law (\"\": keep it)"));
    a->Check(law.empty() || law == "dynamic" || law == "quasi_static" || law == "broyden", "law",
             "'" + law + "' is not one of: dynamic, quasi_static, broyden");
    a->Visit(FEMSERVO_NVP(bridge));
    a->Visit(FEMSERVO_NVP(segmenter));
    a->Visit(FEMSERVO_NVP(marker_tracker));
    a->Visit(FEMSERVO_NVP(start_after)
                 .Doc("s: the task starts when the model has aligned and settled")
                 .Range(0.0, duration));
    a->Visit(FEMSERVO_NVP(start_wait)
                 .Doc("s past start_after the task waits for a valid (aligned) model; then it is sent anyway "
                      "(and refused)")
                 .Range(0.0, 600.0));
    ScenarioTaskKeys task{&feature_ids, &offsets, &tolerance, &hold};
    a->Visit(MakeNameValue("task", &task).Required());
    a->Visit(FEMSERVO_NVP(push).Doc("a disturbance"));
    a->Visit(FEMSERVO_NVP(dropout).Doc("the task's markers lost for a while"));
    a->Visit(FEMSERVO_NVP(model_young_modulus).Doc("Pa, overrides the model's (0: keep)").Range(0.0, 1e9));
    a->Visit(FEMSERVO_NVP(world_young_modulus).Doc("Pa, overrides the world's (0: keep)").Range(0.0, 1e9));
  }
  /// `path` resolved against dir (absolute paths unchanged).
  std::string Resolve(const std::string& path) const;
};

/// Loads a scenario file (throws ConfigError naming the file and key).
Scenario LoadScenario(const std::string& path);

}  // namespace femservo
