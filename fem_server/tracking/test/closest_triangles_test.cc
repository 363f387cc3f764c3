// The fast closest-triangle search of the tracker against brute force over
// ClosestPointOnTriangle: PackedTriangles::Offer/Resolve one triangle at a
// time, and ClosestTriangles over a grid, both with degenerate triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "fem_server/tracking/closest_triangles.h"
#include "fem_server/tracking/packed_triangles.h"
#include "fem_server/tracking/triangle_geometry.h"
#include "fem_server/tracking/triangle_grid.h"

namespace femservo::fem {
namespace {

double BruteDistanceSq(const Eigen::Vector3d& q, const Eigen::Matrix3Xd& p,
                       const Eigen::Matrix3Xi& triangles, int t) {
  return (ClosestPointOnTriangle(q, p.col(triangles(0, t)), p.col(triangles(1, t)),
                                 p.col(triangles(2, t)))
              .p -
          q)
      .squaredNorm();
}

// Random triangles in [-1, 1]^3, every fourth one degenerate: collinear,
// a repeated corner, all corners equal, or a near-sliver.
void RandomTriangles(int count, unsigned seed, Eigen::Matrix3Xd* p, Eigen::Matrix3Xi* triangles) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  p->resize(3, 3 * count);
  triangles->resize(3, count);
  for (int t = 0; t < count; ++t) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    Eigen::Vector3d b(u(rng), u(rng), u(rng));
    Eigen::Vector3d c(u(rng), u(rng), u(rng));
    switch (t % 16) {
      case 3:  // collinear, c between a and b
        c = a + 0.7 * (b - a);
        break;
      case 7:  // a repeated corner
        c = b;
        break;
      case 11:  // a point
        b = c = a;
        break;
      case 15:  // a sliver, c beyond b, 1e-7 off the line
        c = a + 2.0 * (b - a) + 1e-7 * Eigen::Vector3d(0, 0, 1);
        break;
      default:
        break;
    }
    p->col(3 * t) = a;
    p->col(3 * t + 1) = b;
    p->col(3 * t + 2) = c;
    triangles->col(t) << 3 * t, 3 * t + 1, 3 * t + 2;
  }
}

TEST(PackedTriangles, OfferAndResolveMatchClosestPointOnTriangle) {
  Eigen::Matrix3Xd p;
  Eigen::Matrix3Xi triangles;
  RandomTriangles(400, 11, &p, &triangles);
  std::vector<int> which;
  for (int t = 0; t < triangles.cols(); ++t) which.push_back(t);
  PackedTriangles packed(static_cast<int>(triangles.cols()));
  packed.Pack(p, triangles, which);
  ASSERT_EQ(packed.size(), triangles.cols());
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  int inside_count = 0;
  for (int k = 0; k < packed.size(); ++k) {
    EXPECT_EQ(packed.triangle(k), k);
    EXPECT_EQ(packed.slot_of(k), k);
    for (int trial = 0; trial < 20; ++trial) {
      // Half the queries near the triangle's plane, where "inside" is common.
      const Eigen::Vector3d on = p.col(3 * k) + 0.3 * (p.col(3 * k + 1) - p.col(3 * k)) +
                                 0.3 * (p.col(3 * k + 2) - p.col(3 * k));
      const Eigen::Vector3d q =
          trial % 2 ? Eigen::Vector3d(u(rng), u(rng), u(rng))
                    : Eigen::Vector3d(on + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
      const TrianglePoint exact =
          ClosestPointOnTriangle(q, p.col(3 * k), p.col(3 * k + 1), p.col(3 * k + 2));
      const double exact_sq = (exact.p - q).squaredNorm();
      double best_sq = std::numeric_limits<double>::infinity();
      bool inside = false;
      ASSERT_TRUE(packed.Offer(k, q, &best_sq, &inside));
      EXPECT_NEAR(best_sq, exact_sq, 1e-12 * (1 + exact_sq)) << "slot " << k;
      inside_count += inside;
      const TrianglePoint found = packed.Resolve(k, q, inside);
      EXPECT_LT((found.p - exact.p).norm(), 1e-9) << "slot " << k;
      EXPECT_NEAR(found.bary.sum(), 1.0, 1e-12);
      EXPECT_GE(found.bary.minCoeff(), -1e-12);
      const Eigen::Vector3d from_bary = found.bary(0) * p.col(3 * k) +
                                        found.bary(1) * p.col(3 * k + 1) +
                                        found.bary(2) * p.col(3 * k + 2);
      EXPECT_LT((from_bary - found.p).norm(), 1e-9);
      // A best already closer (by more than round-off) is kept.
      double closer = 0.99 * exact_sq - 1e-12;
      if (closer > 0) {
        EXPECT_FALSE(packed.Offer(k, q, &closer, &inside));
        EXPECT_EQ(closer, 0.99 * exact_sq - 1e-12);
      }
    }
  }
  EXPECT_GT(inside_count, 1000);  // the projection path was exercised
  // Degenerate triangles never take the projection path.
  const Eigen::Vector3d q(0.1, 0.2, 0.3);
  for (int k : {3, 7, 11, 15}) {
    double best_sq = std::numeric_limits<double>::infinity();
    bool inside = true;
    ASSERT_TRUE(packed.Offer(k, q, &best_sq, &inside));
    EXPECT_FALSE(inside) << "slot " << k;
  }
}

// A wavy sheet of 2 x 20 x 20 triangles over [0, 0.1]^2 plus degenerate ones.
struct Sheet {
  Eigen::Matrix3Xd p;
  Eigen::Matrix3Xi triangles;
  std::vector<int> which;
};

Sheet MakeSheet() {
  const int n = 20;
  Sheet s;
  s.p.resize(3, (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = 0.1 * i / n, y = 0.1 * j / n;
      s.p.col(i + (n + 1) * j) << x, y, 0.01 * std::sin(60 * x) * std::cos(40 * y);
    }
  }
  s.triangles.resize(3, 2 * n * n + 3);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = i + (n + 1) * j;
      const int t = 2 * (i + n * j);
      s.triangles.col(t) << a, a + 1, a + n + 2;
      s.triangles.col(t + 1) << a, a + n + 2, a + n + 1;
    }
  }
  // Degenerate: along a grid line (collinear), a repeated corner, a point.
  s.triangles.col(2 * n * n) << 0, 1, 2;
  s.triangles.col(2 * n * n + 1) << 30, 30, 52;
  s.triangles.col(2 * n * n + 2) << 100, 100, 100;
  // Visible set in a scrambled order, some left out.
  for (int t = 0; t < s.triangles.cols(); ++t) {
    const int u = (t * 37) % static_cast<int>(s.triangles.cols());
    if (u % 9 != 4) s.which.push_back(u);
  }
  return s;
}

TEST(ClosestTriangles, MatchesBruteForceWithinTheMargin) {
  const Sheet s = MakeSheet();
  TriangleGrid grid(4096);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.02, -0.02, -0.03),
                                Eigen::Vector3d(0.12, 0.12, 0.03));
  const double margin = 0.004;
  grid.Build(box, 0.004, margin, s.p, s.triangles, s.which);
  PackedTriangles packed(static_cast<int>(s.triangles.cols()));
  packed.Pack(s.p, s.triangles, s.which);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-0.01, 0.11), uz(-0.015, 0.015);
  std::normal_distribution<double> noise(0.0, 0.001);
  Eigen::Matrix3Xd queries(3, 3000);
  for (int i = 0; i < queries.cols(); ++i) {
    if (i % 3 == 0) {
      queries.col(i) << u(rng), u(rng), uz(rng);
    } else {  // near the sheet, like a tracked cloud; some exactly on a vertex
      const int v = static_cast<int>(rng() % s.p.cols());
      queries.col(i) = s.p.col(v);
      if (i % 5) queries.col(i) += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    }
  }
  grid.Bin(queries, static_cast<int>(queries.cols()));
  ClosestTriangles closest;
  closest.Run(packed, grid, grid.points(), margin * margin);
  int within = 0;
  for (int h = 0; h < grid.points().num_points(); ++h) {
    const Eigen::Vector3d q = queries.col(grid.points().index(h));
    double brute_sq = std::numeric_limits<double>::infinity();
    for (int t : s.which) brute_sq = std::min(brute_sq, BruteDistanceSq(q, s.p, s.triangles, t));
    const int k = closest.slot(h);
    if (brute_sq > margin * margin * (1 + 1e-9)) {
      EXPECT_EQ(k, -1) << "point " << grid.points().index(h);
      continue;
    }
    if (brute_sq < margin * margin * (1 - 1e-9)) {
      ++within;
      ASSERT_GE(k, 0) << "point " << grid.points().index(h);
    }
    if (k < 0) continue;
    EXPECT_NEAR(closest.distance_sq(h), brute_sq, 1e-15) << "point " << grid.points().index(h);
    // The slot's own exact distance is that distance, and Resolve finds the point.
    EXPECT_NEAR(BruteDistanceSq(q, s.p, s.triangles, packed.triangle(k)), brute_sq, 1e-15);
    const TrianglePoint found = packed.Resolve(k, q, closest.inside(h));
    EXPECT_NEAR((found.p - q).squaredNorm(), brute_sq, 1e-15);
  }
  EXPECT_GT(within, 2000);
}

TEST(ClosestTriangles, WithAWideMarginIsTheGlobalNearest) {
  // Random triangles (a quarter degenerate), a margin larger than the box:
  // every triangle is a candidate of every point.
  Eigen::Matrix3Xd p;
  Eigen::Matrix3Xi triangles;
  RandomTriangles(120, 31, &p, &triangles);
  std::vector<int> which;
  for (int t = 0; t < triangles.cols(); ++t) which.push_back(t);
  TriangleGrid grid(512);
  const Eigen::AlignedBox3d box(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2));
  grid.Build(box, 0.5, 10.0, p, triangles, which);
  PackedTriangles packed(static_cast<int>(triangles.cols()));
  packed.Pack(p, triangles, which);
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  Eigen::Matrix3Xd queries(3, 500);
  for (int i = 0; i < queries.cols(); ++i) queries.col(i) << u(rng), u(rng), u(rng);
  grid.Bin(queries, static_cast<int>(queries.cols()));
  ASSERT_EQ(grid.points().num_points(), queries.cols());
  ClosestTriangles closest;
  closest.Run(packed, grid, grid.points(), 100.0);
  for (int h = 0; h < grid.points().num_points(); ++h) {
    const Eigen::Vector3d q = queries.col(grid.points().index(h));
    double brute_sq = std::numeric_limits<double>::infinity();
    for (int t : which) brute_sq = std::min(brute_sq, BruteDistanceSq(q, p, triangles, t));
    ASSERT_GE(closest.slot(h), 0);
    EXPECT_NEAR(closest.distance_sq(h), brute_sq, 1e-12 * (1 + brute_sq));
    const TrianglePoint found = packed.Resolve(closest.slot(h), q, closest.inside(h));
    EXPECT_NEAR((found.p - q).squaredNorm(), brute_sq, 1e-12 * (1 + brute_sq));
  }
  // A tight bound leaves points without a match.
  closest.Run(packed, grid, grid.points(), 1e-6);
  int unmatched = 0;
  for (int h = 0; h < grid.points().num_points(); ++h) {
    unmatched += closest.slot(h) < 0;
    EXPECT_LE(closest.distance_sq(h), 1e-6);
  }
  EXPECT_GT(unmatched, 400);
}

}  // namespace
}  // namespace femservo::fem
