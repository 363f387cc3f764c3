#include "procs/fem_common/object_config.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "fem_server/mesh/gmsh_loader.h"
#include "procs/runtime/data_files.h"

namespace femservo {
namespace {

std::string ResolveMesh(const std::string& path) {
  const std::string found = FindDataFile(path);
  if (found.empty()) {
    throw ConfigError("object.mesh",
                      "file " + path + " not found (here, in " + InstalledDataDir() + " or in the source tree)");
  }
  return found;
}

}  // namespace

bool ObjectConfig::DistinctIds(const std::vector<FeatureSite>& features) {
  for (size_t i = 0; i < features.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (features[i].id == features[j].id) return false;
    }
  }
  return true;
}

LoadedObject LoadObject(const ObjectConfig& config) {
  LoadedObject out;
  out.mesh = fem::LoadGmsh(ResolveMesh(config.mesh));
  auto group = [&](const std::string& name, const std::string& key) -> const std::vector<int>& {
    auto it = out.mesh.node_groups.find(name);
    if (it == out.mesh.node_groups.end() || it->second.empty()) {
      throw ConfigError(key, "mesh " + config.mesh + " has no node group '" + name + "'");
    }
    return it->second;
  };
  out.partition.manipulated = group(config.manipulated_group, "object.manipulated_group");
  if (config.fixed) out.partition.fixed = group(config.static_group, "object.static_group");
  std::vector<std::pair<int, int>> sites;  // (node, id)
  for (const FeatureSite& site : config.features) {
    const std::vector<int>& nodes = group(site.group, "object.features");
    CheckConfig(nodes.size() == 1, "object.features",
                "group '" + site.group + "' has " + std::to_string(nodes.size()) + " nodes, a feature site needs one");
    sites.emplace_back(nodes[0], site.id);
  }
  // The model's feature rows (J_D, gamma) follow the sorted node order.
  std::sort(sites.begin(), sites.end());
  for (const auto& [node, id] : sites) {
    out.feature_nodes.push_back(node);
    out.feature_ids.push_back(id);
  }
  out.partition.feature = out.feature_nodes;
  try {
    out.partition.Validate(out.mesh.num_nodes());
  } catch (const std::invalid_argument& e) {
    throw ConfigError("object", e.what());
  }
  return out;
}

}  // namespace femservo
