#include "perception/organized_outlier_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"

namespace femservo::perception {
namespace {

/// A w x h grid of points on the plane z = 0.5 m (1 mm apart, noise `sigma`),
/// border `pad` px.
OrganizedCloud NoisyPlane(int w, int h, int pad, double sigma, uint32_t seed, double z_per_row = 0.0) {
  OrganizedCloud c;
  c.roi = cv::Rect(100, 50, w, h);
  c.pad = pad;
  c.points.assign(static_cast<size_t>(c.stride()) * c.rows(), Eigen::Vector3f::Zero());
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(sigma));
  for (int v = c.roi.y; v < c.roi.y + h; ++v) {
    for (int u = c.roi.x; u < c.roi.x + w; ++u) {
      const float z = static_cast<float>(0.5 + z_per_row * (v - c.roi.y)) + noise(rng);
      c.points[c.Index(u, v)] = Eigen::Vector3f(0.001f * u, 0.001f * v, z);
    }
  }
  return c;
}

/// The filter written the slow, obvious way: every window pixel's distance,
/// sorted; mean and std over all non-isolated points, then again over those
/// within the first threshold.
std::vector<Eigen::Vector3f> Reference(const OrganizedCloud& c, const OrganizedOutlierOptions& o,
                                       std::function<double(double)>* threshold_at, double* law_c, double* law_q) {
  *law_c = 1.0;
  *law_q = 0.0;
  double threshold_storage = 0.0;
  double* threshold = &threshold_storage;
  std::vector<double> per_point(c.points.size());
  std::array<double, 16> range_threshold{};
  auto range_of = std::make_shared<std::function<int(double)>>();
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
  // s = d, or d / (c z^q) with the law fitted on log d, log z of the points
  // of the estimate; two estimates of mean + ratio std of s.
  std::vector<double> s = mean;
  std::vector<bool> counted(mean.size());
  for (size_t i = 0; i < mean.size(); ++i) counted[i] = mean[i] >= 0.0 && !std::isinf(mean[i]);
  *threshold = std::numeric_limits<double>::infinity();
  double z0 = 1e9;  // the nearest point's depth: the ranges start there
  for (size_t i = 0; i < s.size(); ++i) {
    if (counted[i]) z0 = std::min(z0, static_cast<double>(c.points[i].z()));
  }
  for (int pass = 0; pass < 2; ++pass) {
    if (o.depth_relative) {
      std::vector<double> x, y;
      for (size_t i = 0; i < mean.size(); ++i) {
        if (counted[i]) x.push_back(std::log(c.points[i].z())), y.push_back(std::log(mean[i]));
      }
      const double n = x.size(), mx = std::accumulate(x.begin(), x.end(), 0.0) / n,
                   my = std::accumulate(y.begin(), y.end(), 0.0) / n;
      double vxx = 0.0, vxy = 0.0;
      for (size_t j = 0; j < x.size(); ++j) vxx += (x[j] - mx) * (x[j] - mx) / n, vxy += (x[j] - mx) * (y[j] - my) / n;
      const double q = vxx > 0.05 * 0.05 ? std::clamp(vxy / vxx, 0.0, 3.0) : 1.0, cc = std::exp(my - q * mx);
      for (size_t i = 0; i < mean.size(); ++i) {
        if (mean[i] >= 0.0 && !std::isinf(mean[i])) s[i] = mean[i] / (cc * std::pow(c.points[i].z(), q));
      }
      *law_c = cc;
      *law_q = q;
    }
    // mean + ratio std over the frame, and (relative) per depth range z0 1.25^j
    // holding 300 points or more.
    const auto estimate = [&](const std::function<bool(size_t)>& in) {
      double sum = 0.0, sum_sq = 0.0, n = 0.0;
      for (size_t i = 0; i < s.size(); ++i) {
        if (counted[i] && in(i)) sum += s[i], sum_sq += s[i] * s[i], n += 1.0;
      }
      const double mu = sum / n;
      return std::make_pair(n, mu + o.std_ratio * std::sqrt((sum_sq - n * mu * mu) / (n - 1)));
    };
    *threshold = estimate([](size_t) { return true; }).second;
    for (size_t i = 0; i < s.size(); ++i) per_point[i] = *threshold;
    if (o.depth_relative) {
      const auto range = [&](double z) {
        return std::clamp(static_cast<int>(std::floor(std::log(z / z0) / std::log(1.25))), 0, 15);
      };
      for (int j = 0; j < 16; ++j) {
        const auto [n, t] = estimate([&](size_t i) { return range(c.points[i].z()) == j; });
        for (size_t i = 0; i < s.size(); ++i) {
          if (mean[i] >= 0.0 && range(c.points[i].z()) == j && n >= 300) per_point[i] = t;
        }
        range_threshold[j] = n >= 300 ? t : *threshold;
      }
      *range_of = range;
    }
    for (size_t i = 0; i < s.size(); ++i) counted[i] = counted[i] && s[i] <= per_point[i];
  }
  std::vector<Eigen::Vector3f> kept;
  for (size_t i = 0; i < mean.size(); ++i) {
    if (mean[i] >= 0.0 && s[i] <= per_point[i]) kept.push_back(c.points[i]);
  }
  if (o.depth_relative)
    *threshold_at = [=](double z) { return range_threshold[(*range_of)(z)] * *law_c * std::pow(z, *law_q); };
  else *threshold_at = [t = *threshold](double) { return t; };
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
  EXPECT_TRUE(std::isfinite(filter.ThresholdAt(0.5)));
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
  // A plane seen head-on, and one whose depth runs from 0.5 to 0.86 m (the
  // depth law is fitted there).
  for (const double slope : {0.0, 0.01}) {
    OrganizedCloud cloud = NoisyPlane(45, 37, 3, 0.002, 5, slope);
    std::mt19937 rng(6);
    for (int i = 0; i < 150; ++i) {
      Eigen::Vector3f& p = cloud.points[cloud.Index(100 + rng() % 45, 50 + rng() % 37)];
      p = (i % 3 == 0) ? Eigen::Vector3f::Zero() : Eigen::Vector3f(p.x(), p.y(), p.z() + 0.001f * (rng() % 40));
    }
    for (const OrganizedOutlierOptions& o :
         {OrganizedOutlierOptions{}, OrganizedOutlierOptions{1, 3, 1.5, false},
          OrganizedOutlierOptions{3, 30, 2.5, false}, OrganizedOutlierOptions{2, 8, 2.0, false},
          OrganizedOutlierOptions{3, 30, 2.5, true}}) {
      std::function<double(double)> expected_threshold;
      double c = 0.0, q = 0.0;
      const std::vector<Eigen::Vector3f> expected = Reference(cloud, o, &expected_threshold, &c, &q);
      OrganizedOutlierFilter filter(o);
      std::vector<Eigen::Vector3f> kept;
      filter.Apply(cloud, &kept);
      const std::string what = "window " + std::to_string(o.window_px) + " K " + std::to_string(o.neighbours) +
                               (o.depth_relative ? " relative" : " absolute");
      for (double z : {0.3, 0.5, 0.7}) {
        EXPECT_NEAR(filter.ThresholdAt(z), expected_threshold(z), 1e-6) << what << " at " << z;
      }
      // Equal up to points within float rounding of a threshold (the relative
      // law is evaluated in float: a few more points sit on its edges).
      const int slack = o.depth_relative ? 8 : 2;
      EXPECT_LE(std::abs(static_cast<int>(kept.size()) - static_cast<int>(expected.size())), slack) << what;
      int missing = 0;
      for (const Eigen::Vector3f& p : expected) missing += !Contains(kept, p);
      EXPECT_LE(missing, slack) << what;
      EXPECT_GT(kept.size(), 0.5 * 45 * 37);
      if (slope > 0.0 && o.depth_relative) {
        EXPECT_GT(q, 0.0) << "the law's exponent was fitted";
      }
    }
  }
}

/// What a filter kept of a frame holding a large surface at 0.22 m and a
/// smaller one at 0.5 m (the simulated D435's noise, std 0.3 and 1.5 mm),
/// each with 100 specks 7-13 noise stds off (2-4 mm near, 10-19 mm far).
struct NearFarResult {
  double near_kept = 0.0, far_kept = 0.0;      ///< share of the good points kept
  double near_specks = 0.0, far_specks = 0.0;  ///< share of the specks removed
};

NearFarResult FilterNearAndFar(const OrganizedOutlierOptions& o, bool with_near = true, bool with_far = true) {
  SceneTruth scene;
  const SurfaceMesh near = MakeBox({-0.045, 0.0, 0.23}, {0.05, 0.07, 0.01}, 8);
  const SurfaceMesh far = MakeBox({0.12, 0.0, 0.51}, {0.06, 0.08, 0.01}, 8);
  for (const SurfaceMesh* m : {with_near ? &near : nullptr, with_far ? &far : nullptr}) {
    if (m == nullptr) continue;
    const int base = static_cast<int>(scene.mesh.vertices_C.size());
    for (const Eigen::Vector3f& v : m->vertices_C) scene.mesh.vertices_C.push_back(v);
    for (const Eigen::Vector3i& t : m->triangles) scene.mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
  SimCamera camera(SimCameraOptions{});
  RgbdImage image = camera.Render(scene, 0, 0);
  std::mt19937 rng(11);
  std::vector<std::pair<int, int>> specks;  // pixels moved off their surface
  while (specks.size() < (with_near && with_far ? 200u : 100u)) {
    const int u = static_cast<int>(rng() % 640), v = static_cast<int>(rng() % 480);
    uint16_t& d = image.depth.at<uint16_t>(v, u);
    const bool near = d > 0 && d < 350;
    if (d == 0 || std::count(specks.begin(), specks.end(), std::make_pair(u, v)) > 0) continue;
    if (std::count_if(specks.begin(), specks.end(), [&](const auto& s) {
          return (image.depth.at<uint16_t>(s.second, s.first) < 350) == near;
        }) >= 100) {
      continue;
    }
    const int off = near ? 2 + static_cast<int>(rng() % 3) : 10 + static_cast<int>(rng() % 10);  // mm
    d = static_cast<uint16_t>(d + (rng() % 2 ? 1 : -1) * off);
    specks.emplace_back(u, v);
  }
  const cv::Mat mask = image.depth > 0;
  OrganizedCloud cloud;
  PixelRays rays;
  BackProjectMasked(mask, image, 0.1, 2.0, o.window_px, &rays, &cloud);
  std::vector<Eigen::Vector3f> kept;
  OrganizedOutlierFilter(o).Apply(cloud, &kept);
  std::vector<Eigen::Vector3f> speck_points;
  for (const auto& [u, v] : specks) speck_points.push_back(cloud.points[cloud.Index(u, v)]);
  NearFarResult r;
  double near_total = 0, far_total = 0, near_specks_in = 0, far_specks_in = 0;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (p.z() <= 0.0f || Contains(speck_points, p)) continue;
    (p.z() < 0.35f ? near_total : far_total)++;
  }
  for (const Eigen::Vector3f& p : kept) {
    const bool speck = Contains(speck_points, p);
    double& count = p.z() < 0.35f ? (speck ? near_specks_in : r.near_kept) : (speck ? far_specks_in : r.far_kept);
    count += 1.0;
  }
  r.near_kept = near_total > 0 ? r.near_kept / near_total : 0.0;
  r.far_kept = far_total > 0 ? r.far_kept / far_total : 0.0;
  r.near_specks = with_near ? 1.0 - near_specks_in / 100.0 : 0.0;
  r.far_specks = with_far ? 1.0 - far_specks_in / 100.0 : 0.0;
  return r;
}

TEST(OrganizedOutlierFilter, DepthRelativeKeepsNearAndFarSurfacesAsIfEachWereAlone) {
  OrganizedOutlierOptions absolute;
  absolute.depth_relative = false;
  // Each surface alone in the frame: what the criterion keeps of one surface
  // (mean + 2 std of a skewed distribution: the 1 mm depth steps at 0.22 m).
  const double near_alone = FilterNearAndFar(absolute, true, false).near_kept;
  const double far_alone = FilterNearAndFar(absolute, false, true).far_kept;
  const NearFarResult a = FilterNearAndFar(absolute);
  const NearFarResult r = FilterNearAndFar(OrganizedOutlierOptions{});
  std::printf("alone          kept %.1f %% at 0.22 m, %.1f %% at 0.5 m\n", 100 * near_alone, 100 * far_alone);
  for (const auto& [name, x] : {std::pair<const char*, const NearFarResult&>{"absolute", a}, {"depth-relative", r}}) {
    std::printf("%-14s kept %.1f %% at 0.22 m, %.1f %% at 0.5 m; specks removed %.0f %% / %.0f %%\n", name,
                100 * x.near_kept, 100 * x.far_kept, 100 * x.near_specks, 100 * x.far_specks);
  }
  EXPECT_GT(r.near_kept, near_alone - 0.03);
  EXPECT_GT(r.far_kept, far_alone - 0.03);
  EXPECT_GT(r.near_specks, 0.9);
  EXPECT_GT(r.far_specks, 0.9);
  // One figure for the frame, set by the near surface, costs the far one.
  EXPECT_LT(a.far_kept, far_alone - 0.2);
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
