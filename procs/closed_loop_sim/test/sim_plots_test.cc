// The simulator's plots (plots.h) through the shared plotting code: the 3D
// trajectory plot marks start, targets and end, on equal axes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "procs/closed_loop_sim/plots.h"
#include "procs/closed_loop_sim/trace_csv.h"
#include "procs/plots/test/png_stats.h"
#include "procs/plots/test/svg_reader.h"

namespace femservo {
namespace {

TEST(SimPlots, TrajectoryMarksStartTargetsAndEndOnEqualAxes) {
  const std::string dir = ::testing::TempDir() + "/sim_plots_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Feature 5 moves 2 mm in x, 4 mm in y and 30 mm in z (a gnuplot splot
  // would stretch each to the same length); two steps of targets.
  std::vector<Eigen::Vector3d> truth;
  {
    std::ofstream csv(dir + "/run.csv");
    TraceCsv trace(csv, {5});
    for (int i = 0; i <= 80; ++i) {
      const double s = i / 80.0;
      TraceRow row;
      row.t = 2.0 + 0.05 * i;
      FeatureError f;
      f.measured_error = Eigen::Vector3d(0.001, -0.01 * (1 - s), 0.0);
      f.true_error = 0.01 * (1 - s);
      if (i > 0)
        f.p_C_true =
            Eigen::Vector3d(0.002 * s * s, 0.004 * std::sin(3 * s), 0.5 + 0.03 * s);  // row 0: not rendered yet
      truth.push_back(f.p_C_true);
      row.features = {f};
      row.target_C = i < 40 ? Eigen::Vector3d(0.0, 0.002, 0.52) : Eigen::Vector3d(0.002, 0.0, 0.53);
      trace.Write(row);
    }
  }
  ASSERT_EQ(WritePlots(dir, "run", {5}), "");
  const auto groups = plots::testing::ReadSvgGroups(plots::testing::ReadFile(dir + "/run_trajectory.svg"));
  ASSERT_EQ(groups.size(), 1u);
  const auto lines = groups[0].Series("feature 5");
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0]->points.size(), truth.size() - 1);  // the unknown first position is not drawn
  std::vector<Eigen::Vector3d> data_mm;
  for (size_t i = 1; i < truth.size(); ++i) data_mm.push_back(1e3 * truth[i]);
  const plots::testing::AffineFit fit = plots::testing::FitAffine(data_mm, lines[0]->points);
  EXPECT_LT(fit.max_residual_px, 0.02);
  EXPECT_TRUE((fit.M * fit.M.transpose() / fit.M.row(0).squaredNorm()).isIdentity(1e-3))
      << "unequal axes: M = " << fit.M;
  std::map<std::string, std::vector<Eigen::Vector2d>> markers;
  for (const auto& m : groups[0].markers) markers[m.role].emplace_back(m.centre.x, m.centre.y);
  auto at = [&](const Eigen::Vector3d& p_C) { return Eigen::Vector2d(fit.M * (1e3 * p_C) + fit.b); };
  ASSERT_EQ(markers["start"].size(), 1u);
  ASSERT_EQ(markers["end"].size(), 1u);
  ASSERT_EQ(markers["target"].size(), 2u);
  EXPECT_LT((markers["start"][0] - at(truth[1])).norm(), 0.05);
  EXPECT_LT((markers["end"][0] - at(truth.back())).norm(), 0.05);
  EXPECT_LT((markers["target"][0] - at(Eigen::Vector3d(0.0, 0.002, 0.52))).norm(), 0.05);
  EXPECT_LT((markers["target"][1] - at(Eigen::Vector3d(0.002, 0.0, 0.53))).norm(), 0.05);
  for (const char* f : {"error", "twist", "trajectory"}) {
    EXPECT_GT(plots::testing::ReadPngStats(dir + "/run_" + f + ".png").non_white_fraction, 0.01) << f;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/run_plots.html"));
}

}  // namespace
}  // namespace femservo
