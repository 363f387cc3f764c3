// The small geometry pieces of the tracker against slow references:
// closest point on a triangle, the uniform grid, the robust threshold, the
// tuning's validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fem_server/tracking/robust_threshold.h"
#include "fem_server/tracking/tracking_params.h"
#include "fem_server/tracking/triangle_geometry.h"
#include "fem_server/tracking/triangle_grid.h"
#include "fem_server/tracking/uniform_grid.h"

namespace femservo::fem {
namespace {

TEST(ClosestPointOnTriangle, MatchesADenseSamplingOfTheTriangle) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b(u(rng), u(rng), u(rng));
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const TrianglePoint p = ClosestPointOnTriangle(q, a, b, c);
    // Barycentrics are a convex combination that reproduces the point.
    EXPECT_GE(p.bary.minCoeff(), -1e-12);
    EXPECT_NEAR(p.bary.sum(), 1.0, 1e-12);
    const Eigen::Vector3d from_bary = p.bary(0) * a + p.bary(1) * b + p.bary(2) * c;
    EXPECT_LT((from_bary - p.p).norm(), 1e-12);
    // No sample of the triangle is closer (a grid of 201 x 201 barycentrics).
    double best = std::numeric_limits<double>::infinity();
    const int n = 200;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d s = a + (b - a) * i / double(n) + (c - a) * j / double(n);
        best = std::min(best, (s - q).norm());
      }
    }
    const double d = (p.p - q).norm();
    EXPECT_LE(d, best + 1e-12);
    EXPECT_GE(d, best - 0.02);  // the sampling's resolution
  }
}

TEST(ClosestPointOnTriangle, HandlesADegenerateTriangle) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  const TrianglePoint p = ClosestPointOnTriangle(Eigen::Vector3d(1.5, 1, 0), a, b, c);
  EXPECT_TRUE(p.p.allFinite());
  EXPECT_NEAR((p.p - Eigen::Vector3d(1.5, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(UniformGrid, NearestMatchesBruteForceWithinTheRadius) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  Eigen::Matrix3Xd points(3, 3000);
  for (int i = 0; i < points.cols(); ++i) points.col(i) << u(rng), u(rng), 0.3 * u(rng);
  Eigen::AlignedBox3d box(Eigen::Vector3d(-0.01, -0.01, -0.01), Eigen::Vector3d(0.11, 0.11, 0.05));
  UniformGrid grid(4096);
  const int used = 2500;  // only the first columns count
  grid.Build(box, 0.004, points, used);
  EXPECT_EQ(grid.num_points(), used);
  std::uniform_real_distribution<double> uq(-0.03, 0.13);
  for (double radius : {0.002, 0.01, 0.05}) {
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::Vector3d q(uq(rng), uq(rng), uq(rng) * 0.4);
      int brute = -1;
      double brute_sq = radius * radius;
      for (int i = 0; i < used; ++i) {
        const double d2 = (points.col(i) - q).squaredNorm();
        if (d2 < brute_sq) {
          brute_sq = d2;
          brute = i;
        }
      }
      double d2 = 0;
      const int found = grid.Nearest(q, radius, &d2);
      ASSERT_EQ(found >= 0, brute >= 0) << "radius " << radius << " trial " << trial;
      if (brute >= 0) {
        EXPECT_DOUBLE_EQ(d2, brute_sq);
      }
    }
  }
}

TEST(UniformGrid, LeavesOutPointsOutsideTheBoxAndCapsTheCells) {
  Eigen::Matrix3Xd points(3, 3);
  points << 0.5, 2.0, 0.1, 0.5, 0.5, 0.1, 0.5, 0.5, 0.1;
  UniformGrid grid(64);
  grid.Build(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), 1e-6, points,
             3);
  EXPECT_EQ(grid.num_points(), 2);
  EXPECT_GE(grid.cell_size(), 0.25 - 1e-12);  // 64 cells: at least 1/4 per axis
  double d2 = 0;
  EXPECT_EQ(grid.Nearest(Eigen::Vector3d(0.45, 0.5, 0.5), 0.2, &d2), 0);
  EXPECT_EQ(grid.Nearest(Eigen::Vector3d(2.0, 0.5, 0.5), 0.2, &d2), -1);
  EXPECT_THROW(UniformGrid(0), std::invalid_argument);
}

TEST(TriangleGrid, RangesHoldTheClosestTriangleOfEveryPointWithinTheMargin) {
  // A wavy sheet of 2 x 20 x 20 triangles over [0, 0.1]^2.
  const int n = 20;
  Eigen::Matrix3Xd p(3, (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = 0.1 * i / n, y = 0.1 * j / n;
      p.col(i + (n + 1) * j) << x, y, 0.01 * std::sin(60 * x) * std::cos(40 * y);
    }
  }
  Eigen::Matrix3Xi triangles(3, 2 * n * n);
  std::vector<int> which;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = i + (n + 1) * j;
      const int t = 2 * (i + n * j);
      triangles.col(t) << a, a + 1, a + n + 2;
      triangles.col(t + 1) << a, a + n + 2, a + n + 1;
      which.push_back(t);
      which.push_back(t + 1);
    }
  }
  TriangleGrid grid(4096);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.02, -0.02, -0.03),
                                Eigen::Vector3d(0.12, 0.12, 0.03));
  grid.Build(box, 0.005, 0.005, p, triangles, which);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.01, 0.11), uz(-0.02, 0.02);
  Eigen::Matrix3Xd queries(3, 2000);
  for (int i = 0; i < queries.cols(); ++i) queries.col(i) << u(rng), u(rng), uz(rng);
  grid.Bin(queries, static_cast<int>(queries.cols()));
  EXPECT_EQ(grid.points().num_points(), queries.cols());  // all inside the box
  int checked = 0;
  for (int h = 0; h < grid.points().num_points(); ++h) {
    const Eigen::Vector3d q = queries.col(grid.points().index(h));
    EXPECT_EQ(q, Eigen::Vector3d(grid.points().x()[h], grid.points().y()[h], grid.points().z()[h]));
    double brute = std::numeric_limits<double>::infinity();
    int nearest = -1;
    for (size_t w = 0; w < which.size(); ++w) {
      const int t = which[w];
      const double d = (ClosestPointOnTriangle(q, p.col(triangles(0, t)), p.col(triangles(1, t)),
                                               p.col(triangles(2, t)))
                            .p -
                        q)
                           .norm();
      if (d < brute) {
        brute = d;
        nearest = static_cast<int>(w);
      }
    }
    if (brute > grid.margin()) continue;
    ++checked;
    // The point is in one of the rows of its nearest triangle's range.
    const TriangleGrid::CellRange& r = grid.range(nearest);
    bool listed = false;
    for (int k = r.lo[2]; k <= r.hi[2]; ++k) {
      for (int j = r.lo[1]; j <= r.hi[1]; ++j) {
        int begin = 0;
        int end = 0;
        grid.points().RowPoints(r.lo[0], r.hi[0], j, k, &begin, &end);
        listed = listed || (h >= begin && h < end);
      }
    }
    EXPECT_TRUE(listed) << "point " << grid.points().index(h);
  }
  EXPECT_GT(checked, 300);
  // Points outside the box are left out.
  Eigen::Matrix3Xd outside(3, 2);
  outside << 0.5, 0.05, 0.05, 0.05, 0.0, 0.0;
  grid.Bin(outside, 2);
  ASSERT_EQ(grid.points().num_points(), 1);
  EXPECT_EQ(grid.points().index(0), 1);
  EXPECT_THROW(TriangleGrid(0), std::invalid_argument);
}

TEST(RobustThreshold, IgnoresAFewLargeOutliers) {
  std::vector<double> d;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.01, 0.001);
  for (int i = 0; i < 950; ++i) d.push_back(noise(rng));
  for (int i = 0; i < 50; ++i) d.push_back(0.03);
  std::vector<double> scratch;
  const double t = RobustThreshold(d, 3.0, 0.0, 1.0, &scratch);
  EXPECT_GT(t, 0.0125);  // above the inliers' 2.5 sigma
  EXPECT_LT(t, 0.0145);  // below the outliers, where mean + 3 sigma is not:
  double mean = 0, var = 0;
  for (double x : d) mean += x / d.size();
  for (double x : d) var += (x - mean) * (x - mean) / d.size();
  EXPECT_GT(mean + 3 * std::sqrt(var), 0.0145);
  EXPECT_NEAR(RobustThreshold(d, 3.0, 0.02, 1.0, &scratch), 0.03, 5e-4);   // median + margin
  EXPECT_DOUBLE_EQ(RobustThreshold(d, 3.0, 0.0, 0.005, &scratch), 0.005);  // the cap
  EXPECT_DOUBLE_EQ(RobustThreshold({}, 3.0, 0.0, 0.05, &scratch), 0.05);
}

TEST(RobustThreshold, ManyDistancesGiveTheThresholdOfAllWithinHalfASigma) {
  // 20,000 distances: the statistics come from an even stride of them.
  std::vector<double> d;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.002, 0.0005);
  for (int i = 0; i < 20000; ++i) d.push_back(i % 20 == 0 ? 0.02 : std::abs(noise(rng)));
  // The threshold of all of them, by the same formula.
  std::vector<double> s = d;
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  const double median = s[s.size() / 2];
  for (double& x : s) x = std::abs(x - median);
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  const double all = median + 3.0 * 1.4826 * s[s.size() / 2];
  std::vector<double> scratch;
  const double t = RobustThreshold(d, 3.0, 0.0, 1.0, &scratch);
  EXPECT_NEAR(t, all, 0.5 * 0.0005);  // measured: 0.2 sigma apart
  EXPECT_LE(scratch.size(), 2048u);
  EXPECT_LT(t, 0.02);  // the outliers are still out
}

TEST(TrackingParams, DefaultsAreValidAndErrorsNameTheField) {
  EXPECT_NO_THROW(TrackingParams{}.Validate());
  auto expect_names = [](TrackingParams p, const std::string& field) {
    try {
      p.Validate();
      ADD_FAILURE() << field << ": no throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  TrackingParams p;
  p.stiffness = 0;
  expect_names(p, "stiffness");
  p = {};
  p.cloud_to_mesh_weight = 1.5;
  expect_names(p, "cloud_to_mesh_weight");
  p = {};
  p.use_mesh_to_cloud = p.use_cloud_to_mesh = false;
  expect_names(p, "use_cloud_to_mesh");
  p = {};
  p.outlier_k = std::nan("");
  expect_names(p, "outlier_k");
  p = {};
  p.outlier_min_margin = -1;
  expect_names(p, "outlier_min_margin");
  p = {};
  p.max_distance = 0;
  expect_names(p, "max_distance");
  p = {};
  p.damping = -0.1;
  expect_names(p, "damping");
  p = {};
  p.max_cloud_points = 0;
  expect_names(p, "max_cloud_points");
  p = {};
  p.min_depth = 0;
  expect_names(p, "min_depth");
  p = {};
  p.visibility_resolution_px = 4;
  expect_names(p, "visibility_resolution_px");
  p = {};
  p.visibility_depth_tolerance = std::numeric_limits<double>::infinity();
  expect_names(p, "visibility_depth_tolerance");
  p = {};
  p.min_facing_cos = 1;
  expect_names(p, "min_facing_cos");
}

}  // namespace
}  // namespace femservo::fem
