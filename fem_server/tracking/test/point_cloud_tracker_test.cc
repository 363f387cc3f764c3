// The tracking forces on the foam block 0.5 m in front of the camera, with
// clouds sampled from the visible surface of a displaced copy.
#include "fem_server/tracking/point_cloud_tracker.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "fem_server/tracking/test/synthetic_scene.h"

namespace femservo::fem {
namespace {

using test::BlockScene;
using test::LoadBlockScene;
using test::SampleVisibleCloud;
using test::Shifted;

// Largest node error |x_i - truth_i| over `nodes`, m.
double MaxError(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& truth,
                const std::vector<int>& nodes) {
  double worst = 0;
  for (int i : nodes) worst = std::max(worst, (x.col(i) - truth.col(i)).norm());
  return worst;
}

class TrackerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = LoadBlockScene(0.5);
    zero_v_ = Eigen::Matrix3Xd::Zero(3, scene_.mesh.num_nodes());
  }
  PointCloudTracker MakeTracker(const TrackingParams& params = {}) const {
    return PointCloudTracker(scene_.mesh.num_nodes(), scene_.surface, params);
  }
  BlockScene scene_;
  Eigen::Matrix3Xd zero_v_;
};

TEST_F(TrackerTest, ForcesPullTowardTheShiftedSurface) {
  PointCloudTracker tracker = MakeTracker();
  for (const Eigen::Vector3d& shift : {Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d(0, 0, -0.015),
                                       Eigen::Vector3d(0.015, -0.01, 0.01)}) {
    const Eigen::Matrix3Xf cloud =
        SampleVisibleCloud(Shifted(scene_.p_CN, shift), scene_.surface, 5000, 0.001, 11);
    const TrackingOutput& out = tracker.Step(scene_.p_CN, zero_v_, cloud);
    ASSERT_GT(out.stats.mesh_to_cloud, 50);
    ASSERT_GT(out.stats.cloud_to_mesh, 4000);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    int pulled = 0;
    for (int i = 0; i < tracker.num_nodes(); ++i) {
      const Eigen::Vector3d f = out.forces.segment<3>(3 * i);
      total += f;
      if (out.stiffness_diagonal(3 * i) == 0) {
        EXPECT_EQ(f.norm(), 0.0) << "a node without pairs is pushed: " << i;
        continue;
      }
      ++pulled;
      // Along the view axis the pull of every node has the sign of the shift.
      EXPECT_GT(f(2) * shift(2), 0.0) << "node " << i;
    }
    EXPECT_GT(pulled, 50);
    // The net force pulls along the view axis like the shift and, when the
    // shift has a lateral part, laterally the same way: closest points on a
    // face seen head-on pull mostly along its normal; only the face's
    // borders pull sideways.
    EXPECT_GT(total(2) * shift(2), 0.0);
    if (shift.head<2>().norm() > 0) {
      EXPECT_GT(total.head<2>().dot(shift.head<2>()), 0.0) << "total " << total.transpose();
    }
  }
}

TEST_F(TrackerTest, ResidualEqualsAPureShiftAlongTheView) {
  PointCloudTracker tracker = MakeTracker();
  const double shift = 0.02;
  const Eigen::Matrix3Xf cloud = SampleVisibleCloud(
      Shifted(scene_.p_CN, Eigen::Vector3d(0, 0, shift)), scene_.surface, 20000, 0.0, 5);
  const TrackingStats& s = tracker.Step(scene_.p_CN, zero_v_, cloud).stats;
  EXPECT_NEAR(s.rms_cloud_to_mesh, shift, 1e-4);
  EXPECT_NEAR(s.rms_mesh_to_cloud, shift, 5e-4);
  EXPECT_DOUBLE_EQ(s.rms_residual, s.rms_cloud_to_mesh);
  EXPECT_EQ(s.cloud_to_mesh, 20000);
  EXPECT_EQ(s.mesh_to_cloud, s.visible_nodes);

  // Aligned, with 1 mm noise: the residual is the noise along the normal.
  const Eigen::Matrix3Xf noisy = SampleVisibleCloud(scene_.p_CN, scene_.surface, 20000, 0.001, 6);
  const TrackingStats& t = tracker.Step(scene_.p_CN, zero_v_, noisy).stats;
  EXPECT_NEAR(t.rms_cloud_to_mesh, 0.001, 2e-4);
  // Noise-free and aligned: the search finds the point's own
  // triangle (distance 0) for nearly all points.
  const Eigen::Matrix3Xf exact = SampleVisibleCloud(scene_.p_CN, scene_.surface, 20000, 0.0, 7);
  const TrackingStats& e = tracker.Step(scene_.p_CN, zero_v_, exact).stats;
  std::printf("aligned noise-free cloud: RMS cloud->mesh %.3g m\n", e.rms_cloud_to_mesh);
  EXPECT_LT(e.rms_cloud_to_mesh, 2e-4);
}

TEST_F(TrackerTest, RejectsFarAndStatisticalOutliers) {
  const double shift = 0.02;
  const Eigen::Matrix3Xd target = Shifted(scene_.p_CN, Eigen::Vector3d(0, 0, shift));
  PointCloudTracker tracker = MakeTracker();
  const int m = 10000;
  const int outliers = m / 20;  // 5 %
  // 5 % of the points 10 cm farther along their ray: beyond max_distance.
  Eigen::Matrix3Xf cloud = SampleVisibleCloud(target, scene_.surface, m, 0.001, 21);
  for (int k = 0; k < outliers; ++k) {
    const int c = 20 * k;
    cloud.col(c) += 0.1f * cloud.col(c).normalized();
  }
  const TrackingStats& far = tracker.Step(scene_.p_CN, zero_v_, cloud).stats;
  EXPECT_EQ(far.cloud_points_far + far.rejected_cloud_to_mesh, outliers);
  EXPECT_NEAR(far.rms_cloud_to_mesh, shift, 1e-3);

  // 5 % of the points 2.5 cm nearer the camera, within max_distance: the
  // distance statistics reject them.
  const Eigen::Matrix3Xd near_target = Shifted(scene_.p_CN, Eigen::Vector3d(0, 0, 0.005));
  Eigen::Matrix3Xf cloud2 = SampleVisibleCloud(near_target, scene_.surface, m, 0.001, 22);
  for (int k = 0; k < outliers; ++k) {
    const int c = 20 * k + 3;
    cloud2.col(c) -= 0.025f * cloud2.col(c).normalized();
  }
  const TrackingStats& stat = tracker.Step(scene_.p_CN, zero_v_, cloud2).stats;
  EXPECT_EQ(stat.cloud_points_far, 0);
  EXPECT_GE(stat.rejected_cloud_to_mesh, outliers);
  EXPECT_LT(stat.rejected_cloud_to_mesh, outliers + m / 100);
  EXPECT_LT(stat.threshold_cloud_to_mesh, 0.02);
  EXPECT_NEAR(stat.rms_cloud_to_mesh, 0.005, 1e-3);
}

TEST_F(TrackerTest, RigidRelaxationConvergesToAShiftedPose) {
  // x <- the rigid motion that best moves each paired node to
  // x_i + f_i / s_i (s_i its stiffness), a few dozen times: a stand-in for
  // a very stiff FEM.
  const Eigen::Matrix3Xd truth = Shifted(scene_.p_CN, Eigen::Vector3d(0.012, -0.008, 0.025));
  const Eigen::Matrix3Xf cloud = SampleVisibleCloud(truth, scene_.surface, 8000, 0.001, 31);
  PointCloudTracker tracker = MakeTracker();
  Eigen::Matrix3Xd x = scene_.p_CN;
  const int n = tracker.num_nodes();
  constexpr int kIterations = 150;
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const TrackingOutput& out = tracker.Step(x, zero_v_, cloud);
    Eigen::Matrix3Xd target = x;
    std::vector<double> w(n, 0.0);
    for (int i = 0; i < n; ++i) {
      const double s = out.stiffness_diagonal(3 * i);
      if (s <= 0) continue;
      w[i] = s;
      target.col(i) += out.forces.segment<3>(3 * i) / s;
    }
    const Eigen::Matrix3Xd before = x;
    test::ApplyRigidFit(before, target, w, &x);
  }
  const double error = MaxError(x, truth, all);
  std::printf("rigid relaxation: max node error %.2f mm after %d iterations (start %.1f mm)\n",
              1e3 * error, kIterations, 1e3 * MaxError(scene_.p_CN, truth, all));
  EXPECT_LT(error, 0.002);
}

TEST_F(TrackerTest, SmoothedNodeRelaxationReachesABentSurface) {
  // Each paired node moves by half its spring's stretch per iteration,
  // d_i = 0.5 f_i / s_i, smoothed over its surface neighbours (a
  // mass-spring-like smoothing, d_i <- (d_i + mean of neighbours' d) / 2),
  // no FEM: the visible nodes reach a bent and shifted surface (up to
  // 1.5 + 0.8 cm away). Without a model they slide along it (closest points
  // carry no tangential information), so what is checked is the distance to
  // the surface; the sliding is printed.
  const Eigen::Matrix3Xd truth =
      Shifted(test::Bend(scene_.p_CN, 6.0), Eigen::Vector3d(0, 0, 0.008));
  const Eigen::Matrix3Xf cloud = SampleVisibleCloud(truth, scene_.surface, 10000, 0.001, 41);
  PointCloudTracker tracker = MakeTracker();
  tracker.Step(scene_.p_CN, zero_v_, cloud);
  const std::vector<int> front = tracker.visibility().visible_nodes();
  const int n = tracker.num_nodes();
  std::vector<std::vector<int>> neighbours(n);
  for (int t = 0; t < scene_.surface.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      neighbours[scene_.surface.triangles(k, t)].push_back(
          scene_.surface.triangles((k + 1) % 3, t));
      neighbours[scene_.surface.triangles((k + 1) % 3, t)].push_back(
          scene_.surface.triangles(k, t));
    }
  }
  Eigen::Matrix3Xd x = scene_.p_CN;
  Eigen::Matrix3Xd d(3, n);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const TrackingOutput& out = tracker.Step(x, zero_v_, cloud);
    d.setZero();
    for (int i = 0; i < n; ++i) {
      const double s = out.stiffness_diagonal(3 * i);
      if (s > 0) d.col(i) = 0.5 * out.forces.segment<3>(3 * i) / s;
    }
    for (int i = 0; i < n; ++i) {
      if (out.stiffness_diagonal(3 * i) <= 0) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      int count = 0;
      for (int j : neighbours[i]) {
        if (out.stiffness_diagonal(3 * j) <= 0) continue;
        mean += d.col(j);
        ++count;
      }
      x.col(i) +=
          count > 0 ? Eigen::Vector3d(0.5 * (d.col(i) + mean / count)) : Eigen::Vector3d(d.col(i));
    }
  }
  double worst = 0, sum_sq = 0;
  for (int i : front) {
    const double e = test::DistanceToSurface(x.col(i), truth, scene_.surface);
    worst = std::max(worst, e);
    sum_sq += e * e;
  }
  std::printf(
      "smoothed node relaxation on a bend: %zu visible nodes %.2f mm RMS, %.2f mm max from "
      "the surface (start %.1f mm), slid up to %.1f mm along it\n",
      front.size(), 1e3 * std::sqrt(sum_sq / front.size()), 1e3 * worst,
      1e3 * MaxError(scene_.p_CN, truth, front), 1e3 * MaxError(x, truth, front));
  // Nodes alone settle a little off the surface at its borders, where
  // closest points pull them over the face's edge: within 2 mm RMS.
  EXPECT_LT(std::sqrt(sum_sq / front.size()), 0.0015);
  EXPECT_LT(worst, 0.004);
  EXPECT_LT(tracker.output().stats.rms_residual, 0.0015);
}

TEST_F(TrackerTest, DampsTheNodesItPulls) {
  TrackingParams params;
  params.damping = 0.2;
  PointCloudTracker tracker = MakeTracker(params);
  const Eigen::Matrix3Xf cloud = SampleVisibleCloud(scene_.p_CN, scene_.surface, 5000, 0.0, 51);
  const Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Constant(3, tracker.num_nodes(), 0.1);
  const TrackingOutput& still = tracker.Step(scene_.p_CN, zero_v_, cloud);
  const Eigen::VectorXd f_still = still.forces;
  const TrackingOutput& moving = tracker.Step(scene_.p_CN, v, cloud);
  for (int i = 0; i < tracker.num_nodes(); ++i) {
    const double c = moving.damping(i);
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, params.damping);
    EXPECT_EQ(c > 0, moving.stiffness_diagonal(3 * i) > 0) << "node " << i;
    const Eigen::Vector3d df = moving.forces.segment<3>(3 * i) - f_still.segment<3>(3 * i);
    EXPECT_LT((df + c * v.col(i)).norm(), 1e-12) << "node " << i;
  }
  EXPECT_NEAR(moving.damping.maxCoeff(), params.damping, 1e-12);
}

TEST_F(TrackerTest, HandlesBadCloudsWithCounts) {
  PointCloudTracker tracker = MakeTracker();
  const int n = tracker.num_nodes();
  // Empty.
  const TrackingOutput& empty = tracker.Step(scene_.p_CN, zero_v_, Eigen::Matrix3Xf(3, 0));
  EXPECT_EQ(empty.stats.cloud_points_in, 0);
  EXPECT_EQ(empty.stats.mesh_to_cloud + empty.stats.cloud_to_mesh, 0);
  EXPECT_GT(empty.stats.visible_nodes, 0);
  EXPECT_EQ(empty.stats.rejected_mesh_to_cloud, empty.stats.visible_nodes);
  EXPECT_EQ(empty.forces.norm(), 0.0);
  EXPECT_EQ(empty.stats.rms_residual, 0.0);

  // NaN, Inf and points behind the camera among good ones.
  Eigen::Matrix3Xf cloud = SampleVisibleCloud(Shifted(scene_.p_CN, Eigen::Vector3d(0, 0, 0.01)),
                                              scene_.surface, 3000, 0.001, 61);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int c = 0; c < 300; c += 3) cloud(c % 3, c) = nan;
  for (int c = 1; c < 300; c += 3) cloud(1, c) = -inf;
  for (int c = 2; c < 300; c += 3) cloud(2, c) = -cloud(2, c);
  const TrackingOutput& bad = tracker.Step(scene_.p_CN, zero_v_, cloud);
  EXPECT_EQ(bad.stats.cloud_points_non_finite, 200);
  EXPECT_EQ(bad.stats.cloud_points_behind, 100);
  EXPECT_EQ(bad.stats.cloud_points_used, 2700);
  EXPECT_TRUE(bad.forces.allFinite());
  EXPECT_GT(bad.stats.cloud_to_mesh, 2500);

  // 10^6 points: subsampled with a constant stride to max_cloud_points.
  std::mt19937 rng(62);
  Eigen::Matrix3Xf huge = SampleVisibleCloud(scene_.p_CN, scene_.surface, 1000000, 0.001, 63);
  for (int c = 0; c < huge.cols(); c += 997) huge(0, c) = nan;
  const auto t0 = std::chrono::steady_clock::now();
  const TrackingOutput& big = tracker.Step(scene_.p_CN, zero_v_, huge);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("10^6-point cloud: %.2f ms, %d used, %d skipped by the stride\n", ms,
              big.stats.cloud_points_used, big.stats.cloud_points_skipped);
  EXPECT_EQ(big.stats.cloud_points_in, 1000000);
  EXPECT_LE(big.stats.cloud_points_used + big.stats.cloud_points_non_finite, 20000);
  EXPECT_EQ(big.stats.cloud_points_skipped + big.stats.cloud_points_used +
                big.stats.cloud_points_non_finite,
            1000000);
  EXPECT_GT(big.stats.cloud_points_used, 19000);
  EXPECT_TRUE(big.forces.allFinite());

  // All points behind the camera.
  const Eigen::Matrix3Xf behind = -cloud.rightCols(1000);
  const TrackingOutput& back = tracker.Step(scene_.p_CN, zero_v_, behind);
  EXPECT_EQ(back.stats.cloud_points_behind, 1000);
  EXPECT_TRUE(back.forces.allFinite());

  // A non-finite model gives zero outputs, flagged; wrong sizes throw.
  Eigen::Matrix3Xd broken = scene_.p_CN;
  broken(1, 7) = std::numeric_limits<double>::quiet_NaN();
  const TrackingOutput& nan_model = tracker.Step(broken, zero_v_, cloud);
  EXPECT_FALSE(nan_model.stats.model_finite);
  EXPECT_EQ(nan_model.forces.norm(), 0.0);
  EXPECT_THROW(tracker.Step(scene_.p_CN.leftCols(n - 1), zero_v_, cloud), std::invalid_argument);
  EXPECT_THROW(tracker.Step(scene_.p_CN, zero_v_.leftCols(2), cloud), std::invalid_argument);
}

TEST_F(TrackerTest, EachDirectionAloneWorks) {
  const Eigen::Matrix3Xf cloud = SampleVisibleCloud(
      Shifted(scene_.p_CN, Eigen::Vector3d(0, 0, 0.01)), scene_.surface, 5000, 0.001, 71);
  for (bool mesh_to_cloud : {true, false}) {
    TrackingParams params;
    params.use_mesh_to_cloud = mesh_to_cloud;
    params.use_cloud_to_mesh = !mesh_to_cloud;
    PointCloudTracker tracker = MakeTracker(params);
    const TrackingOutput& out = tracker.Step(scene_.p_CN, zero_v_, cloud);
    EXPECT_EQ(out.stats.mesh_to_cloud > 0, mesh_to_cloud);
    EXPECT_EQ(out.stats.cloud_to_mesh > 0, !mesh_to_cloud);
    // Either way the visible nodes carry about `stiffness` each in total.
    const double total = out.stiffness_diagonal.sum() / 3;
    EXPECT_NEAR(total / out.stats.visible_nodes, params.stiffness, 0.1 * params.stiffness);
    EXPECT_GT(out.forces.sum(), 0.0);
  }
}

// CPU time of this thread, s: less disturbed than wall time on a shared machine.
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// A pair's stiffness in A_D lies along the pair (trace k w per pair, so the
// block's trace is s_i), or is s_i I with slide_along_surface off; either
// way symmetric positive semi-definite. The forces do not change.
TEST_F(TrackerTest, SpringStiffnessLiesAlongThePairs) {
  const Eigen::Matrix3Xf cloud = SampleVisibleCloud(
      Shifted(scene_.p_CN, Eigen::Vector3d(0.004, -0.002, 0.006)), scene_.surface, 5000, 0.001, 81);
  TrackingParams isotropic, slide;
  isotropic.slide_along_surface = false;
  slide.slide_along_surface = true;
  PointCloudTracker sliding_tracker = MakeTracker(slide);
  PointCloudTracker isotropic_tracker = MakeTracker(isotropic);
  const TrackingOutput& sliding = sliding_tracker.Step(scene_.p_CN, zero_v_, cloud);
  const TrackingOutput& fixed = isotropic_tracker.Step(scene_.p_CN, zero_v_, cloud);
  EXPECT_EQ((sliding.forces - fixed.forces).norm(), 0.0);
  int paired = 0, anisotropic = 0;
  for (int i = 0; i < sliding_tracker.num_nodes(); ++i) {
    const double s = sliding.stiffness_diagonal(3 * i);
    const Eigen::Matrix3d k = sliding.stiffness_blocks.middleCols<3>(3 * i);
    const Eigen::Matrix3d k_iso = fixed.stiffness_blocks.middleCols<3>(3 * i);
    EXPECT_LT((k_iso - s * Eigen::Matrix3d::Identity()).norm(), 1e-9 * std::max(1.0, s)) << "node " << i;
    if (s <= 0) {
      EXPECT_EQ(k.norm(), 0.0) << "node " << i;
      continue;
    }
    ++paired;
    EXPECT_NEAR(k.trace(), s, 1e-9 * s) << "node " << i;
    EXPECT_LT((k - k.transpose()).norm(), 1e-12 * s) << "node " << i;
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(k).eigenvalues();
    EXPECT_GE(eig.minCoeff(), -1e-9 * s) << "node " << i;
    if (eig.maxCoeff() > 0.6 * s) ++anisotropic;  // mostly one direction (the face normal)
  }
  ASSERT_GT(paired, 20);
  EXPECT_GT(anisotropic, paired / 2);
}

TEST_F(TrackerTest, PrintsTheTimeOfAStep) {
  // Aligned (steady tracking, 1 mm noise) and 1 cm off (locking on).
  PointCloudTracker tracker = MakeTracker();
  for (double offset : {0.0, 0.01}) {
    for (int m : {5000, 20000}) {
      const Eigen::Matrix3Xf cloud =
          SampleVisibleCloud(Shifted(scene_.p_CN, Eigen::Vector3d(0.5 * offset, 0, offset)),
                             scene_.surface, m, 0.001, 81);
      tracker.Step(scene_.p_CN, zero_v_, cloud);  // warm-up
      std::vector<double> wall_ms, cpu_ms;
      for (int k = 0; k < 30; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = ThreadCpuSeconds();
        tracker.Step(scene_.p_CN, zero_v_, cloud);
        cpu_ms.push_back(1e3 * (ThreadCpuSeconds() - c0));
        wall_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
      std::sort(wall_ms.begin(), wall_ms.end());
      std::sort(cpu_ms.begin(), cpu_ms.end());
      std::printf(
          "tracking step, %d nodes, %d-point cloud, %.0f mm off: median %.3f ms wall, "
          "%.3f ms thread CPU (max %.3f ms wall), %d far searches\n",
          tracker.num_nodes(), m, 1e3 * offset, wall_ms[wall_ms.size() / 2],
          cpu_ms[cpu_ms.size() / 2], wall_ms.back(),
          tracker.output().stats.cloud_to_mesh_far_searches);
      EXPECT_GT(tracker.output().stats.cloud_to_mesh, m / 2);
    }
  }
}

}  // namespace
}  // namespace femservo::fem
