#pragma once
/// @file
/// Box-mesh models shared by the physics tests.

#include <array>
#include <vector>

#include "fem_server/physics/box_mesh.h"
#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"
#include "fem_server/physics/fem_step.h"

namespace femservo::fem::test {

/// A bar along z: z_min fixed (unless free_floating), z_max on the gripper,
/// `num_features` nodes of the x_max face as features (spread along z).
inline FemModel MakeBar(const std::array<int, 3>& cells, const Eigen::Vector3d& size,
                        const FemParams& params, int num_features, bool fixed_base = true,
                        Ordering ordering = Ordering::kAmd) {
  TetMesh mesh = MakeBoxMesh(cells, size);
  NodePartition part;
  if (fixed_base) part.fixed = mesh.node_groups["z_min"];
  part.manipulated = mesh.node_groups["z_max"];
  std::vector<int> candidates;
  for (int n : mesh.node_groups["x_max"]) {
    const double z = mesh.nodes(2, n);
    if (z > 1e-12 && z < size.z() - 1e-12) candidates.push_back(n);
  }
  for (int k = 0; k < num_features && k < static_cast<int>(candidates.size()); ++k) {
    part.feature.push_back(candidates[(k * candidates.size()) / num_features]);
  }
  std::sort(part.feature.begin(), part.feature.end());
  part.feature.erase(std::unique(part.feature.begin(), part.feature.end()), part.feature.end());
  return FemModel(std::move(mesh), params, std::move(part), ordering);
}

/// Runs `steps` steps moving the gripper with a fixed twist, to reach a
/// deformed, moving state.
inline void Shake(const FemModel& model, FemData* data, int steps, const Vector6d& twist) {
  for (int k = 0; k < steps; ++k) {
    const GripperMotion motion = IntegrateTwist(data->X_WG, twist, model.params().time_step);
    Step(model, motion, data);
  }
}

/// 450-node bar of the benchmarks: 4 x 5 x 14 cells of 1 cm, foam-like.
inline FemParams FoamParams() {
  FemParams p;
  p.young_modulus = 50e3;
  p.poisson_ratio = 0.35;
  p.density = 40.0;
  p.rayleigh_mass = 0.1;
  p.rayleigh_stiffness = 0.01;
  return p;
}

}  // namespace femservo::fem::test
