#include "procs/closed_loop_sim/scenario.h"

#include <filesystem>

#include "procs/runtime/config_eigen.h"

namespace femservo {

void Scenario::Read(ConfigNode& n) {
  n.Get("name", &name);
  n.Get("duration", &duration);
  n.Get("seed", &seed);
  n.Get("features_from", &features_from);
  n.Get("feature_noise", &feature_noise);
  n.Get("latency", &latency);
  n.Get("fixed", &fixed);
  n.Get("world", &world);
  n.Get("model", &model);
  n.Get("controller", &controller);
  n.Get("law", &law);
  n.Get("bridge", &bridge);
  n.Get("segmenter", &segmenter);
  n.Get("marker_tracker", &marker_tracker);
  n.Get("start_after", &start_after);
  n.Get("model_young_modulus", &model_young_modulus);
  n.Get("world_young_modulus", &world_young_modulus);
  ConfigNode task = n.Child("task");
  task.Require("features", &feature_ids);
  std::vector<std::vector<double>> rows;
  task.Require("offsets", &rows);
  offsets.clear();
  for (const std::vector<double>& r : rows) offsets.push_back(Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size())));
  task.Get("tolerance", &tolerance);
  task.Get("hold", &hold);
  if (n.Has("push")) {
    ConfigNode p = n.Child("push");
    push.enabled = true;
    p.Require("at", &push.at);
    p.Get("duration", &push.duration);
    p.Get("radius", &push.radius);
    ReadVector3(p, "force", &push.force_B);
  }
}

void Scenario::Validate() const {
  CheckRange("duration", duration, 0.1, 600.0);
  CheckOneOf("features_from", features_from, {"markers", "ideal"});
  CheckRange("feature_noise", feature_noise, 0.0, 0.05);
  CheckRange("latency", latency, 0.0, 1.0);
  if (!law.empty()) CheckOneOf("law", law, {"dynamic", "quasi_static", "broyden"});
  CheckRange("start_after", start_after, 0.0, duration);
  CheckConfig(!feature_ids.empty(), "task.features", "at least one feature id");
  CheckConfig(!offsets.empty(), "task.offsets", "at least one step");
  for (const Eigen::VectorXd& o : offsets) {
    CheckConfig(o.size() == 3 * static_cast<Eigen::Index>(feature_ids.size()), "task.offsets",
                "each step needs 3 numbers per feature");
  }
  CheckRange("task.tolerance", tolerance, 1e-4, 0.1);
  CheckRange("task.hold", hold, 0.0, 10.0);
  CheckRange("model_young_modulus", model_young_modulus, 0.0, 1e9);
  CheckRange("world_young_modulus", world_young_modulus, 0.0, 1e9);
}

std::string Scenario::Resolve(const std::string& path) const {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(dir) / path).lexically_normal().string();
}

Scenario LoadScenario(const std::string& path) {
  Scenario s = LoadConfig<Scenario>(path);
  s.dir = std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
  return s;
}

}  // namespace femservo
