#pragma once
/// @file
/// The steel cantilever of the validation tests (PERF_NOTES: 1 x 0.1 x 0.1 m,
/// 1 kN tip load, Euler-Bernoulli tip 1.905e-4 m, f1 83.8 Hz).

#include "fem_server/physics/box_mesh.h"
#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem::test {

inline constexpr double kSteelE = 210e9;
inline constexpr double kSteelNu = 0.3;
inline constexpr double kSteelRho = 7850.0;
inline constexpr double kTipLoad = 1000.0;
inline constexpr double kInertia = 0.1 * 0.1 * 0.1 * 0.1 / 12.0;

/// n x n x 10n cells, clamped at z = 0 (no manipulated nodes), gravity g_x.
inline FemModel MakeCantilever(int n, double gravity_x, Ordering ordering = Ordering::kAmd) {
  TetMesh mesh = MakeBoxMesh({n, n, 10 * n}, Eigen::Vector3d(0.1, 0.1, 1.0));
  FemParams p;
  p.young_modulus = kSteelE;
  p.poisson_ratio = kSteelNu;
  p.density = kSteelRho;
  p.gravity_W = Eigen::Vector3d(gravity_x, 0.0, 0.0);
  NodePartition part;
  part.fixed = mesh.node_groups["z_min"];
  part.feature = mesh.node_groups["z_max"];
  return FemModel(std::move(mesh), p, std::move(part), ordering);
}

/// A total force `load` (N) along +x shared equally by the tip-face nodes.
inline void ApplyTipLoad(const FemModel& model, double load, FemData* data) {
  const std::vector<int>& tip = model.mesh().node_groups.at("z_max");
  for (int i : tip) data->f_ext(0, i) = load / tip.size();
}

/// Mean x displacement of the tip face, m.
inline double TipDeflection(const FemModel& model, const FemData& data) {
  const std::vector<int>& tip = model.mesh().node_groups.at("z_max");
  double sum = 0.0;
  for (int i : tip) sum += data.x(0, i) - model.mesh().nodes(0, i);
  return sum / tip.size();
}

}  // namespace femservo::fem::test
