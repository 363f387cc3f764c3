// Cantilever beam 1 x 0.1 x 0.1 m, steel, clamped at z = 0, 1 kN at the tip
// (as in ../shared/PERF_NOTES.md): linear tetrahedra converge toward
// Euler-Bernoulli from the stiff side as the mesh is refined.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "fem_server/physics/box_mesh.h"
#include "fem_server/physics/modal_analysis.h"
#include "fem_server/physics/static_solver.h"
#include "fem_server/physics/test/cantilever.h"

namespace femservo::fem {
namespace {

TEST(Cantilever, TipDeflectionAndFirstFrequencyConvergeTowardEulerBernoulli) {
  const double tip_eb = test::kTipLoad * 1.0 / (3.0 * test::kSteelE * test::kInertia);  // 1.905e-4 m
  const double f1_eb = 1.8751 * 1.8751 / (2.0 * M_PI) *
                       std::sqrt(test::kSteelE * test::kInertia / (test::kSteelRho * 0.01));  // 83.8 Hz
  double previous_tip = 0.0, previous_f1 = 1e30;
  for (int n : {1, 2, 4}) {
    const FemModel model = test::MakeCantilever(n, 0.0);
    FemData data(model);
    test::ApplyTipLoad(model, test::kTipLoad, &data);
    const StaticResult r = SolveStatic(model, &data, {1, 1e-10, true});
    ASSERT_TRUE(r.converged);
    const double tip = test::TipDeflection(model, data);
    FemData modal(model);
    const ModalResult modes = ComputeModes(model, &modal, 1);
    const double f1 = modes.frequencies_hz[0];
    std::cout << "cantilever " << n << "x" << n << "x" << 10 * n << " cells (" << model.num_nodes()
              << " nodes): tip " << tip << " m (" << 100.0 * (tip / tip_eb - 1.0) << " % vs EB " << tip_eb
              << "), f1 " << f1 << " Hz (" << 100.0 * (f1 / f1_eb - 1.0) << " % vs EB " << f1_eb << ")\n";
    EXPECT_GT(tip, previous_tip);  // softer with each refinement
    EXPECT_LT(f1, previous_f1);
    EXPECT_LT(tip, 1.02 * tip_eb);  // linear tets are too stiff (plus ~1 % of shear in EB's favour)
    previous_tip = tip;
    previous_f1 = f1;
  }
  EXPECT_GT(previous_tip, 0.75 * tip_eb);  // 4 x 4 x 40: about -17 %, as CalculiX C3D4 at h = 0.025
  EXPECT_LT(previous_f1, 1.15 * f1_eb);
}

TEST(Cantilever, CorotationalMatchesLinearUnderSmallLoad) {
  const FemModel model = test::MakeCantilever(2, 0.0);
  FemData linear(model), corotational(model);
  for (FemData* d : {&linear, &corotational}) test::ApplyTipLoad(model, 1.0, d);  // 1 N: tip ~2e-7 m
  ASSERT_TRUE(SolveStatic(model, &linear, {1, 1e-12, true}).converged);
  // Round-off floor of the residual: forces come from positions ~1 m with
  // 5 cm elements, so each node's f_el carries ~eps (1 m / 5 cm) E A ~ 2e-6 N
  // of noise (E A = 5e8 N), ~3e-5 N in norm against a 1 N load.
  const StaticResult r = SolveStatic(model, &corotational, {50, 3e-4, false});
  ASSERT_TRUE(r.converged) << r.residual_norm << " N after " << r.iterations;
  const Eigen::Matrix3Xd u_lin = linear.x - model.mesh().nodes;
  const Eigen::Matrix3Xd u_cor = corotational.x - model.mesh().nodes;
  EXPECT_LT((u_cor - u_lin).norm() / u_lin.norm(), 1e-6);
}

TEST(Cantilever, LargeLoadCorotationalShortensTheBeam) {
  // 200 kN bends the beam (2 x 2 x 20 cells) by ~2 cm: the corotational solution converges and
  // keeps the beam length (linear elasticity stretches it).
  const FemModel model = test::MakeCantilever(2, 0.0);
  FemData linear(model), corotational(model);
  for (FemData* d : {&linear, &corotational}) test::ApplyTipLoad(model, 2e5, d);
  SolveStatic(model, &linear, {1, 1e-12, true});
  const StaticResult r = SolveStatic(model, &corotational, {500, 1e-9, false});
  ASSERT_TRUE(r.converged) << r.residual_norm << " after " << r.iterations;
  const int tip = model.mesh().node_groups.at("z_max")[0];
  const double length_lin = (linear.x.col(tip) - model.mesh().nodes.col(tip)).norm();
  EXPECT_GT(length_lin, 0.015);
  // Axial position of the tip: linear keeps z = 1 (no shortening); corotational shortens.
  EXPECT_LT(corotational.x(2, tip), linear.x(2, tip) - 1e-5);
}

}  // namespace
}  // namespace femservo::fem
