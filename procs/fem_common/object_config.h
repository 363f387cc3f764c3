#pragma once
/// @file
/// The object of a FEM process (fem_server's model, sim_world's truth): mesh,
/// material, which node groups are static, manipulated and features, and
/// where the mesh sits in the gripper. Shared by both processes so they read
/// the same keys the same way.
///
///   object:
///     mesh: fem_server/objects/foam_block.msh   # relative to the repository or absolute
///     young_modulus: 50000     # Pa
///     poisson_ratio: 0.35
///     density: 40              # kg/m^3
///     rayleigh_mass: 0.1       # 1/s
///     rayleigh_stiffness: 0.01 # s
///     mass: lumped             # lumped | consistent
///     fixed: false             # true: the "static" group is fixed (paper experiment 2)
///     features: [{group: feature_1, id: 1}, {group: feature_2, id: 2}]
///     X_GM: {translation: [...], rpy: [...]}   # mesh rest frame in the gripper frame G

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fem_server/mesh/tet_mesh.h"
#include "fem_server/physics/fem_params.h"
#include "procs/runtime/config.h"

namespace femservo {

struct FeatureSite {
  std::string group;  ///< a node group of the mesh with exactly one node
  int id = 0;         ///< marker id (FEATURE_POINTS, SIM_OBJECT_TRUTH)
};

struct ObjectConfig {
  std::string mesh = "fem_server/objects/foam_block.msh";
  fem::FemParams params;
  bool fixed = false;
  std::string static_group = "static";
  std::string manipulated_group = "manipulated";
  std::vector<FeatureSite> features = {{"feature_1", 1}, {"feature_2", 2}, {"feature_3", 3}};
  Eigen::Isometry3d X_GM = Eigen::Isometry3d::Identity();

  void Read(ConfigNode& n);
  void Validate() const;
};

/// The loaded object: mesh, partition and the feature node of each site.
struct LoadedObject {
  fem::TetMesh mesh;
  fem::NodePartition partition;
  std::vector<int> feature_nodes;  ///< sorted: the order of the model's feature rows
  std::vector<int> feature_ids;    ///< marker id of each, same order
};

/// Loads the mesh (a relative path is tried against the working directory,
/// then the source tree) and builds the partition. Throws ConfigError naming
/// the key when a group is missing or does not fit its role.
LoadedObject LoadObject(const ObjectConfig& config);

}  // namespace femservo
