#include "perception/organized_outlier_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace femservo::perception {
namespace {

/// A w x h grid of points on the plane z = 0.5 m (1 mm apart, noise `sigma`),
/// border `pad` px.
OrganizedCloud NoisyPlane(int w, int h, int pad, double sigma, uint32_t seed) {
  OrganizedCloud c;
  c.roi = cv::Rect(100, 50, w, h);
  c.pad = pad;
  c.points.assign(static_cast<size_t>(c.stride()) * c.rows(), Eigen::Vector3f::Zero());
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(sigma));
  for (int v = c.roi.y; v < c.roi.y + h; ++v) {
    for (int u = c.roi.x; u < c.roi.x + w; ++u) {
      c.points[c.Index(u, v)] = Eigen::Vector3f(0.001f * u, 0.001f * v, 0.5f + noise(rng));
    }
  }
  return c;
}

/// The filter written the slow, obvious way: every window pixel's distance,
/// sorted; mean and std over all non-isolated points, then again over those
/// within the first threshold.
std::vector<Eigen::Vector3f> Reference(const OrganizedCloud& c, const OrganizedOutlierOptions& o, double* threshold) {
  const int r = o.window_px, k = o.neighbours;
  std::vector<double> mean(c.points.size(), -1.0);
  for (int row = 0; row < c.rows(); ++row) {
    for (int col = 0; col < c.stride(); ++col) {
      const Eigen::Vector3f& p = c.points[row * c.stride() + col];
      if (p.z() <= 0.0f) continue;
      std::vector<double> d;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int y = row + dy, x = col + dx;
          if ((dx == 0 && dy == 0) || y < 0 || x < 0 || y >= c.rows() || x >= c.stride()) continue;
          const Eigen::Vector3f& q = c.points[y * c.stride() + x];
          if (q.z() > 0.0f) d.push_back((q - p).cast<double>().norm());
        }
      }
      if (static_cast<int>(d.size()) < k) {
        mean[row * c.stride() + col] = std::numeric_limits<double>::infinity();
        continue;
      }
      std::sort(d.begin(), d.end());
      double s = 0.0;
      for (int j = 0; j < k; ++j) s += d[j];
      mean[row * c.stride() + col] = s / k;
    }
  }
  *threshold = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    double sum = 0.0, sum_sq = 0.0;
    int n = 0;
    for (const double m : mean) {
      if (m < 0.0 || std::isinf(m) || m > *threshold) continue;
      sum += m;
      sum_sq += m * m;
      ++n;
    }
    const double mu = sum / n;
    *threshold = mu + o.std_ratio * std::sqrt((sum_sq - n * mu * mu) / (n - 1));
  }
  std::vector<Eigen::Vector3f> kept;
  for (size_t i = 0; i < mean.size(); ++i) {
    if (mean[i] >= 0.0 && mean[i] <= *threshold) kept.push_back(c.points[i]);
  }
  return kept;
}

bool Contains(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& p) {
  for (const Eigen::Vector3f& q : points) {
    if (q == p) return true;
  }
  return false;
}

TEST(OrganizedOutlierFilter, RemovesSpecksAndIsolatedPointsAndKeepsTheSurface) {
  OrganizedCloud c = NoisyPlane(60, 40, 2, 0.0015, 1);
  // A single pixel 3 cm off, a 2 x 2 speck 2 cm off, a point alone on the grid.
  const int single = c.Index(120, 60), speck = c.Index(140, 70);
  c.points[single].z() += 0.03f;
  for (int i : {speck, speck + 1, speck + c.stride(), speck + c.stride() + 1}) c.points[i].z() -= 0.02f;
  c.points[c.Index(150, 80)] = Eigen::Vector3f::Zero();  // a hole does not make its neighbours outliers
  const Eigen::Vector3f off_single = c.points[single], off_speck = c.points[speck];
  OrganizedOutlierFilter filter(OrganizedOutlierOptions{});
  std::vector<Eigen::Vector3f> kept;
  const int removed = filter.Apply(c, &kept);
  EXPECT_EQ(removed + static_cast<int>(kept.size()), 60 * 40 - 1);
  EXPECT_FALSE(Contains(kept, off_single));
  EXPECT_FALSE(Contains(kept, off_speck));
  for (const Eigen::Vector3f& p : kept) EXPECT_LT(std::abs(p.z() - 0.5f), 0.01f);
  EXPECT_GT(kept.size(), 0.9 * 60 * 40);  // the noise tail goes, the surface stays
  EXPECT_TRUE(std::isfinite(filter.threshold()));
}

TEST(OrganizedOutlierFilter, APointWithFewerThanKNeighboursIsIsolated) {
  // A point on the surface, alone in a 9 x 9 hole: no neighbour in its window.
  OrganizedCloud c = NoisyPlane(30, 30, 2, 0.0015, 2);
  for (int v = 60; v < 69; ++v) {
    for (int u = 110; u < 119; ++u) c.points[c.Index(u, v)] = Eigen::Vector3f::Zero();
  }
  const Eigen::Vector3f alone(0.114f, 0.064f, 0.5f);
  c.points[c.Index(114, 64)] = alone;
  OrganizedOutlierFilter filter(OrganizedOutlierOptions{});
  std::vector<Eigen::Vector3f> kept;
  const int removed = filter.Apply(c, &kept);
  EXPECT_EQ(removed + static_cast<int>(kept.size()), 30 * 30 - 81 + 1);
  EXPECT_FALSE(Contains(kept, alone));
  EXPECT_GT(kept.size(), 0.9 * (30 * 30 - 81));
}

TEST(OrganizedOutlierFilter, AgreesWithTheSlowReference) {
  // Holes, specks and edges, for K held in registers (8, 3) and not (30).
  OrganizedCloud c = NoisyPlane(45, 37, 3, 0.002, 5);
  std::mt19937 rng(6);
  for (int i = 0; i < 150; ++i) {
    Eigen::Vector3f& p = c.points[c.Index(100 + rng() % 45, 50 + rng() % 37)];
    p = (i % 3 == 0) ? Eigen::Vector3f::Zero() : Eigen::Vector3f(p.x(), p.y(), p.z() + 0.001f * (rng() % 40));
  }
  for (const OrganizedOutlierOptions& o :
       {OrganizedOutlierOptions{}, OrganizedOutlierOptions{1, 3, 1.5}, OrganizedOutlierOptions{3, 30, 2.5}}) {
    double expected_threshold = 0.0;
    const std::vector<Eigen::Vector3f> expected = Reference(c, o, &expected_threshold);
    OrganizedOutlierFilter filter(o);
    std::vector<Eigen::Vector3f> kept;
    filter.Apply(c, &kept);
    EXPECT_NEAR(filter.threshold(), expected_threshold, 1e-6) << "window " << o.window_px << " K " << o.neighbours;
    // Equal up to points within float rounding of the threshold.
    EXPECT_LE(std::abs(static_cast<int>(kept.size()) - static_cast<int>(expected.size())), 2);
    int missing = 0;
    for (const Eigen::Vector3f& p : expected) missing += !Contains(kept, p);
    EXPECT_LE(missing, 2) << "window " << o.window_px << " K " << o.neighbours;
    EXPECT_GT(kept.size(), 0.5 * 45 * 37);
  }
}

TEST(OrganizedOutlierFilter, EmptyCloudsAndFilterOff) {
  OrganizedOutlierFilter filter(OrganizedOutlierOptions{});
  std::vector<Eigen::Vector3f> kept{{1, 2, 3}};
  OrganizedCloud empty;
  empty.pad = 2;
  EXPECT_EQ(filter.Apply(empty, &kept), 0);
  EXPECT_TRUE(kept.empty());
  OrganizedCloud c = NoisyPlane(10, 10, 2, 0.0015, 3);
  c.points[c.Index(105, 55)].z() += 0.05f;
  OrganizedOutlierOptions off;
  off.neighbours = 0;
  EXPECT_EQ(OrganizedOutlierFilter(off).Apply(c, &kept), 0);
  EXPECT_EQ(kept.size(), 100u);
}

TEST(OrganizedOutlierFilter, RejectsBadOptionsAndANarrowBorder) {
  OrganizedOutlierOptions o;
  o.window_px = 0;
  EXPECT_THROW(OrganizedOutlierFilter{o}, std::invalid_argument);
  o = OrganizedOutlierOptions{};
  o.neighbours = 25;  // a 5 x 5 window holds 24 neighbours
  EXPECT_THROW(OrganizedOutlierFilter{o}, std::invalid_argument);
  o = OrganizedOutlierOptions{};
  o.std_ratio = std::nan("");
  EXPECT_THROW(OrganizedOutlierFilter{o}, std::invalid_argument);
  OrganizedCloud c = NoisyPlane(10, 10, 1, 0.0, 4);
  std::vector<Eigen::Vector3f> kept;
  EXPECT_THROW(OrganizedOutlierFilter(OrganizedOutlierOptions{}).Apply(c, &kept), std::invalid_argument);
}

}  // namespace
}  // namespace femservo::perception
