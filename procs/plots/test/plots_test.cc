#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "procs/plots/equal_axes_view.h"
#include "procs/plots/session_figures.h"
#include "procs/plots/session_plots.h"
#include "procs/plots/test/png_stats.h"
#include "procs/plots/test/svg_reader.h"

namespace femservo::plots {
namespace {

using testing::ReadSvgGroups;

// Ranges of 1, 5 and 20 (mm) on x, y and z: squashed axes would show.
std::vector<Eigen::Vector3d> Helix(double phase) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 60; ++i) {
    const double s = i / 60.0;
    p.emplace_back(1e-3 * (0.5 * std::cos(6 * s + phase)), 1e-3 * (2.5 * std::sin(6 * s + phase)), 0.5 + 0.02 * s);
  }
  return p;
}

Session TwoFeatureSession() {
  Session s;
  s.title = "synthetic";
  s.positions_from = "test";
  s.feature_ids = {1, 4};
  for (int i = 0; i < 50; ++i) {
    for (int id : s.feature_ids) {
      ErrorSample e;
      e.t = 0.1 * i;
      e.task_id = 7;
      e.feature_id = id;
      e.e_C = Eigen::Vector3d(0.001 * id, -0.015 * std::exp(-0.1 * i), 0.0002 * i);
      s.errors.push_back(e);
    }
    TwistSample tw;
    tw.t = 0.1 * i;
    tw.V_G_C << 0.01, -0.02 * std::exp(-0.1 * i), 0, 0.001 * i, 0, -0.05;
    s.twists.push_back(tw);
  }
  s.trajectories = {{1, Helix(0.0), {Eigen::Vector3d(0, 0, 0.52), Eigen::Vector3d(0, 0.001, 0.521)}},
                    {4, Helix(1.0), {Eigen::Vector3d(0, 0.002, 0.5)}}};
  return s;
}

std::string TempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/plots_test_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(EqualAxesView, HasOneScaleAlongEveryAxis) {
  const EqualAxesView v({{0, 0, 0}, {1, 5, 20}}, CameraFrameView(), -55, 20, {0, 0}, {800, 600}, 1e-6);
  EXPECT_DOUBLE_EQ(v.half_side(), 10.0);  // the cube of the largest range
  Eigen::Matrix<double, 2, 3> M;
  for (int k = 0; k < 3; ++k) {
    const Point a = v.Project(v.centre()), b = v.Project(v.centre() + Eigen::Vector3d::Unit(k));
    M.col(k) << b.x - a.x, b.y - a.y;
  }
  // An orthographic view with equal axes: M = s * (two orthonormal rows).
  const Eigen::Matrix2d MMt = M * M.transpose() / (v.scale_px() * v.scale_px());
  EXPECT_TRUE(MMt.isIdentity(1e-9)) << MMt;
}

TEST(EqualAxesView, RejectsAViewThatIsNotARotation) {
  Eigen::Matrix3d squash = Eigen::Matrix3d::Identity();
  squash(2, 2) = 0.1;
  EXPECT_THROW(EqualAxesView({}, squash, 0, 0, {0, 0}, {10, 10}, 1), std::invalid_argument);
}

TEST(SessionPlots, TrajectoryMarksStartTargetsAndEndOnEqualAxes) {
  const std::string dir = TempDir("trajectory");
  const Session s = TwoFeatureSession();
  WriteSessionPlots(s, dir, "x_", {"a note"});
  const std::vector<testing::SvgGroup> groups = ReadSvgGroups(testing::ReadFile(dir + "/x_trajectory.svg"));
  ASSERT_EQ(groups.size(), 1u);
  const testing::SvgGroup& g = groups[0];
  EXPECT_EQ(g.cls, "panel3d");
  std::vector<Eigen::Vector3d> data;
  std::vector<Point> px;
  for (const Trajectory& tr : s.trajectories) {
    const auto lines = g.Series("feature " + std::to_string(tr.feature_id));
    ASSERT_EQ(lines.size(), 1u);
    ASSERT_EQ(lines[0]->points.size(), tr.p_C.size());
    for (size_t i = 0; i < tr.p_C.size(); ++i) data.push_back(1e3 * tr.p_C[i]), px.push_back(lines[0]->points[i]);
  }
  const testing::AffineFit fit = testing::FitAffine(data, px);
  EXPECT_LT(fit.max_residual_px, 0.02);  // SVG keeps 2 decimals
  const double s2 = fit.M.row(0).squaredNorm();
  EXPECT_TRUE((fit.M * fit.M.transpose() / s2).isIdentity(1e-3)) << "axes not equal: M = " << fit.M;
  // The cube is of the largest range, targets included (z: 500 to 521 mm).
  EXPECT_NEAR(g.Number("half-side"), 10.5, 1e-6);
  auto expect_marker = [&](const std::string& role, int id, const Eigen::Vector3d& p_C) {
    const Eigen::Vector2d want = fit.M * (1e3 * p_C) + fit.b;
    for (const testing::SvgMarker& m : g.markers) {
      if (m.role == role && m.label == "feature " + std::to_string(id) && std::abs(m.centre.x - want.x()) < 0.05 &&
          std::abs(m.centre.y - want.y()) < 0.05)
        return;
    }
    ADD_FAILURE() << "no " << role << " marker of feature " << id << " at " << want.transpose();
  };
  int counts[3] = {0, 0, 0};
  for (const testing::SvgMarker& m : g.markers) {
    counts[0] += m.role == "start", counts[1] += m.role == "target", counts[2] += m.role == "end";
  }
  EXPECT_EQ(counts[0], 2);
  EXPECT_EQ(counts[1], 3);
  EXPECT_EQ(counts[2], 2);
  for (const Trajectory& tr : s.trajectories) {
    expect_marker("start", tr.feature_id, tr.p_C.front());
    expect_marker("end", tr.feature_id, tr.p_C.back());
    for (const Eigen::Vector3d& t : tr.targets_C) expect_marker("target", tr.feature_id, t);
  }
  const testing::PngStats png = testing::ReadPngStats(dir + "/x_trajectory.png");
  EXPECT_EQ(png.width, 900);
  EXPECT_EQ(png.height, 760);
  EXPECT_GT(png.non_white_fraction, 0.005);
  EXPECT_GT(testing::CountPixelsNear(dir + "/x_trajectory.png", PaletteColour(1), 30), 100);
}

TEST(SessionPlots, ErrorPanelsMapBackToTheErrors) {
  const std::string dir = TempDir("error");
  const Session s = TwoFeatureSession();
  const SessionPlotFiles files = WriteSessionPlots(s, dir, "", {});
  EXPECT_EQ(files.html, dir + "/plots.html");
  const std::string html = testing::ReadFile(files.html);
  for (const char* f : {"error.svg", "twist.svg", "trajectory.svg", "error.csv"})
    EXPECT_NE(html.find(f), std::string::npos) << f;
  const std::vector<testing::SvgGroup> panels = ReadSvgGroups(testing::ReadFile(dir + "/error.svg"));
  ASSERT_EQ(panels.size(), 2u);  // one per feature
  for (size_t f = 0; f < 2; ++f) {
    const testing::SvgGroup& g = panels[f];
    EXPECT_EQ(g.data.at("title"), "feature " + std::to_string(s.feature_ids[f]));
    const auto line = g.Series("e_y");
    ASSERT_EQ(line.size(), 1u);
    ASSERT_EQ(line[0]->points.size(), 50u);
    EXPECT_EQ(g.Series("|e|").size(), 1u);
    const double y0 = g.Number("y-min"), y1 = g.Number("y-max"), top = g.Number("top"), bottom = g.Number("bottom");
    const double tol = 0.006 * (y1 - y0) / (bottom - top);
    for (size_t i = 0; i < 50; ++i) {
      const double y_mm = y0 + (bottom - line[0]->points[i].y) / (bottom - top) * (y1 - y0);
      EXPECT_NEAR(y_mm, 1e3 * s.errors[2 * i + f].e_C.y(), tol) << i;
    }
  }
  const testing::PngStats png = testing::ReadPngStats(dir + "/twist.png");
  EXPECT_EQ(png.width, 1000);
  EXPECT_GT(png.non_white_fraction, 0.01);
}

}  // namespace
}  // namespace femservo::plots
