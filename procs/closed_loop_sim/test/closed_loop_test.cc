// The paper's experiments on the closed-loop simulator, with the shipped
// configs: the world is the finer mesh, 30 % stiffer than the model
// (config/sim_world*.yaml: E 65 kPa, the model 50 kPa), differently dense
// and damped. Experiments 2 and 3 run through the rendered camera, the
// segmenter, the marker tracker and the tracked model.
#include "procs/closed_loop_sim/closed_loop.h"

#include <cstdio>

#include <gtest/gtest.h>

namespace femservo {
namespace {

Scenario Load(const std::string& name) {
  return LoadScenario(std::string(FEMSERVO_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
}

SimSummary RunQuiet(Scenario s) {
  ClosedLoop loop(s);
  loop.LogEvents(false);
  const SimSummary r = loop.Run(nullptr);
  std::printf("FIGURE %s\n", r.Line().c_str());
  return r;
}

TEST(ClosedLoop, Experiment2ConvergesThroughThePerceptionPath) {
  const Scenario s = Load("exp2");
  ASSERT_EQ(s.features_from, "markers");
  const SimSummary r = RunQuiet(s);
  EXPECT_TRUE(r.converged) << r.Line();
  EXPECT_LT(r.time_to_band, 3.0) << r.Line();
  EXPECT_LT(r.final_true_error[0], 0.002) << r.Line();
  EXPECT_FALSE(r.left_workspace);
}

TEST(ClosedLoop, Experiment3ConvergesForBothPoints) {
  const Scenario s = Load("exp3");
  ASSERT_EQ(s.features_from, "markers");
  const SimSummary r = RunQuiet(s);
  EXPECT_TRUE(r.converged) << r.Line();
  ASSERT_EQ(r.final_true_error.size(), 2u);
  EXPECT_LT(r.final_true_error[0], 0.003) << r.Line();
  EXPECT_LT(r.final_true_error[1], 0.003) << r.Line();
  EXPECT_FALSE(r.left_workspace);
}

// The paper finds the dynamic law settles faster and overshoots less than
// the quasi-static one; the figures are printed as this simulation gives
// them (the world is not tuned to force the paper's result).
TEST(ClosedLoop, Experiment1DynamicAndQuasiStaticSideBySide) {
  Scenario s = Load("exp1");
  s.features_from = "ideal";  // the law comparison; the perception path is covered above
  s.law = "dynamic";
  const SimSummary dyn = RunQuiet(s);
  s.law = "quasi_static";
  const SimSummary qs = RunQuiet(s);
  std::printf("FIGURE exp1 settling: dynamic %.2f s, quasi-static %.2f s; overshoot: dynamic %.2f mm, quasi-static %.2f mm\n",
              dyn.time_to_converge, qs.time_to_converge, 1e3 * dyn.max_overshoot, 1e3 * qs.max_overshoot);
  EXPECT_TRUE(dyn.converged) << dyn.Line();
  EXPECT_TRUE(qs.converged) << qs.Line();
  EXPECT_FALSE(dyn.left_workspace) << dyn.Line();
  EXPECT_FALSE(qs.left_workspace) << qs.Line();
}

// Experiment 2 at the paper's scale: the foam column (25 cm, bottom clamped),
// one point moved 150 mm, full perception path, the world 30 % stiffer. Both
// laws are run and printed side by side (measured: within the 2 mm band after
// 2.83 s dynamic, 2.88 s quasi-static).
TEST(ClosedLoop, Experiment2From150mmThroughThePerceptionPath) {
  Scenario s = Load("exp2_column");
  ASSERT_EQ(s.features_from, "markers");
  ASSERT_NEAR(s.offsets.at(0).norm(), 0.15, 1e-9);
  s.law = "dynamic";
  const SimSummary dyn = RunQuiet(s);
  s.law = "quasi_static";
  const SimSummary qs = RunQuiet(s);
  std::printf("FIGURE exp2 150 mm, within 2 mm after: dynamic %.2f s, quasi-static %.2f s; final true error %.2f / %.2f mm\n",
              dyn.time_to_band, qs.time_to_band, 1e3 * dyn.final_true_error.at(0), 1e3 * qs.final_true_error.at(0));
  for (const SimSummary* r : {&dyn, &qs}) {
    EXPECT_TRUE(r->converged) << r->Line();
    EXPECT_LT(r->final_true_error.at(0), 0.002) << r->Line();
    EXPECT_LT(r->max_overshoot, 0.005) << r->Line();
    EXPECT_FALSE(r->left_workspace) << r->Line();
  }
  EXPECT_LT(dyn.time_to_band, 3.0) << dyn.Line();  // the paper: from ~150 mm to ~0 in under 3 s
  EXPECT_LT(qs.time_to_band, 3.5) << qs.Line();
}

// Same scenario, same seed: the same run, to the last bit of every figure.
TEST(ClosedLoop, TheSameScenarioRunsTheSameTwice) {
  Scenario s = Load("exp3");
  s.duration = 3.0;
  const SimSummary a = RunQuiet(s);
  const SimSummary b = RunQuiet(s);
  EXPECT_EQ(a.time_to_band, b.time_to_band);
  EXPECT_EQ(a.max_overshoot, b.max_overshoot);
  ASSERT_EQ(a.final_error.size(), b.final_error.size());
  for (size_t k = 0; k < a.final_error.size(); ++k) {
    EXPECT_EQ(a.final_error[k], b.final_error[k]);
    EXPECT_EQ(a.final_true_error[k], b.final_true_error[k]);
  }
}

TEST(ClosedLoop, AnUnreachableTargetStopsWithAReasonInsideTheWorkspace) {
  Scenario s = Load("exp2");
  s.features_from = "ideal";
  s.duration = 4.0;
  s.offsets = {Eigen::Vector3d(0.0, -0.6, 0.0)};  // 60 cm up: far out of reach
  const SimSummary r = RunQuiet(s);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.stop_reason.empty()) << r.Line();
  EXPECT_FALSE(r.left_workspace) << r.Line();
}

}  // namespace
}  // namespace femservo
