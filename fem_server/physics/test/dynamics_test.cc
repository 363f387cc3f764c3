// Behaviour of the backward-Euler step over time: dissipation, drift under
// large rotations, and settling at the static solution.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "fem_server/physics/static_solver.h"
#include "fem_server/physics/test/test_models.h"

namespace femservo::fem {
namespace {

FemParams Undamped(double h) {
  FemParams p = test::FoamParams();
  p.rayleigh_mass = p.rayleigh_stiffness = 0.0;
  p.gravity_W.setZero();
  p.time_step = h;
  return p;
}

TEST(Dynamics, FreeVibrationEnergyNeverGrowsUnderSmallDeformation) {
  for (MassType mass : {MassType::kLumped, MassType::kConsistent}) {
    FemParams p = Undamped(1e-3);
    p.mass_type = mass;
    TetMesh mesh = MakeBoxMesh({3, 3, 8}, Eigen::Vector3d(0.03, 0.03, 0.08));
    NodePartition part;
    part.fixed = mesh.node_groups["z_min"];
    const FemModel model(std::move(mesh), p, std::move(part));
    FemData data(model);
    for (int i = 0; i < model.num_nodes(); ++i) {  // bending-like initial velocity, ~1 mm/s
      const double z = model.mesh().nodes(2, i);
      data.v.col(i) = Eigen::Vector3d(0.01 * z / 0.08, 0.003 * z / 0.08, 0.0);
    }
    for (int n : model.partition().fixed) data.v.col(n).setZero();
    double energy = KineticEnergy(model, data) + ElasticEnergy(model, data);
    const double e0 = energy;
    for (int k = 0; k < 400; ++k) {
      ASSERT_TRUE(Step(model, GripperMotion{}, &data));
      const double e = KineticEnergy(model, data) + ElasticEnergy(model, data);
      ASSERT_LE(e, energy * (1.0 + 1e-9)) << "step " << k;
      energy = e;
    }
    std::cout << "free vibration, " << (mass == MassType::kLumped ? "lumped" : "consistent")
              << " mass, h = 1 ms: energy " << e0 << " J -> " << energy << " J after 0.4 s\n";
    EXPECT_LT(energy, e0);
  }
}

TEST(Dynamics, DriftUnderLargeRotationIsMeasured) {
  // A free soft cube (E 50 kPa) spinning at 3 rad/s, h = 1/60 s: 0.05 rad per
  // step. With one linearisation per step x += h v is tangent, so each step
  // stretches the body by about (w h)^2 / 2 = 1.25e-3 and the elastic forces
  // pull it back: a steady spurious strain whose energy appears in the first
  // step and then stays constant; the kinetic energy decays slowly (backward
  // Euler). Measured and bounded here.
  const FemParams p = Undamped(1.0 / 60.0);
  TetMesh mesh = MakeBoxMesh({3, 3, 3}, Eigen::Vector3d(0.04, 0.04, 0.04), Eigen::Vector3d(-0.02, -0.02, -0.02));
  NodePartition part;
  part.feature = {0};
  const FemModel model(std::move(mesh), p, std::move(part));
  FemData data(model);
  const Eigen::Vector3d w(0.0, 0.0, 3.0);
  for (int i = 0; i < model.num_nodes(); ++i) data.v.col(i) = w.cross(data.x.col(i));
  auto radius = [&] { return std::sqrt(data.x.colwise().squaredNorm().mean()); };
  const double r0 = radius(), kinetic0 = KineticEnergy(model, data);
  ASSERT_TRUE(Step(model, GripperMotion{}, &data));
  ASSERT_TRUE(Step(model, GripperMotion{}, &data));
  const double total2 = KineticEnergy(model, data) + ElasticEnergy(model, data);
  double max_total = total2;
  for (int k = 2; k < 120; ++k) {  // 2 s, ~1 turn
    ASSERT_TRUE(Step(model, GripperMotion{}, &data));
    max_total = std::max(max_total, KineticEnergy(model, data) + ElasticEnergy(model, data));
  }
  const double kinetic1 = KineticEnergy(model, data), elastic1 = ElasticEnergy(model, data);
  const double r1 = radius();
  std::cout << "spinning cube 3 rad/s, h = 1/60 s, 2 s: kinetic " << kinetic0 << " -> " << kinetic1 << " J ("
            << 100.0 * (kinetic1 / kinetic0 - 1.0) << " %), spurious elastic " << elastic1 << " J ("
            << elastic1 / kinetic0 << " x the kinetic energy), RMS radius " << 100.0 * (r1 / r0 - 1.0)
            << " %, total energy after step 2: max " << 100.0 * (max_total / total2 - 1.0) << " %\n";
  EXPECT_LE(kinetic1, kinetic0);
  EXPECT_LE(max_total, total2 * (1.0 + 1e-6));  // no growth after the first steps
  EXPECT_LT(std::abs(r1 / r0 - 1.0), 5e-3);
  EXPECT_EQ(data.num_inverted, 0);
}

TEST(Dynamics, CantileverReleasedUnderGravitySettlesAtStaticSolution) {
  FemParams p = test::FoamParams();
  p.gravity_W = Eigen::Vector3d(-9.81, 0.0, 0.0);  // bends the bar sideways
  p.rayleigh_mass = 5.0;
  TetMesh mesh = MakeBoxMesh({3, 3, 8}, Eigen::Vector3d(0.03, 0.03, 0.08));
  NodePartition part;
  part.fixed = mesh.node_groups["z_min"];
  const FemModel model(std::move(mesh), p, std::move(part));
  FemData dynamic(model), statics(model);
  const StaticResult r = SolveStatic(model, &statics);  // what fem_solve static computes
  ASSERT_TRUE(r.converged);
  for (int k = 0; k < 900; ++k) ASSERT_TRUE(Step(model, GripperMotion{}, &dynamic));
  const double sag = (statics.x - model.mesh().nodes).cwiseAbs().maxCoeff();
  const double diff = (dynamic.x - statics.x).cwiseAbs().maxCoeff();
  std::cout << "cantilever under gravity: static sag " << sag << " m, settled after 15 s within " << diff
            << " m; max speed " << dynamic.v.cwiseAbs().maxCoeff() << " m/s\n";
  EXPECT_GT(sag, 1e-4);
  EXPECT_LT(diff, 1e-6 * sag);
}

}  // namespace
}  // namespace femservo::fem
