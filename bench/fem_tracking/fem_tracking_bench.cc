// Tracking figures of issue 6: one PointCloudTracker::Step (visibility,
// correspondences both ways, outlier rejection, forces) on the reference
// objects 0.5 m from the camera, for 5k and 20k-point clouds, aligned
// (steady tracking, 1 mm noise) and 1 cm off (locking on). Median thread
// CPU time (the one-core cost on a shared host), wall time printed too.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "fem_server/tracking/point_cloud_tracker.h"
#include "fem_server/tracking/test/synthetic_scene.h"

namespace femservo::fem {
namespace {

double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * ts.tv_sec + 1e-6 * ts.tv_nsec;
}

// Median CPU ms of `n` steps; prints a line.
double Measure(const test::BlockScene& scene, const char* name, int points, double offset, int n) {
  const int nodes = scene.mesh.num_nodes();
  const Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, nodes);
  const Eigen::Matrix3Xd truth = scene.p_CN.colwise() + Eigen::Vector3d(0.5 * offset, 0, offset);
  const Eigen::Matrix3Xf cloud = test::SampleVisibleCloud(truth, scene.surface, points, 0.001, 7);
  PointCloudTracker tracker(nodes, scene.surface, TrackingParams{});
  tracker.Step(scene.p_CN, v, cloud);
  std::vector<double> cpu, wall;
  for (int k = 0; k < n; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuMs();
    tracker.Step(scene.p_CN, v, cloud);
    cpu.push_back(ThreadCpuMs() - c0);
    wall.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(cpu.begin(), cpu.begin() + n / 2, cpu.end());
  std::nth_element(wall.begin(), wall.begin() + n / 2, wall.end());
  const TrackingStats& s = tracker.output().stats;
  std::printf(
      "  %-10s %3d nodes %6d points %4.1f mm off: median %6.3f ms CPU %6.3f ms wall "
      "(%d visible nodes, %d + %d pairs, residual %.2f mm)\n",
      name, nodes, points, 1e3 * offset, cpu[n / 2], wall[n / 2], s.visible_nodes, s.mesh_to_cloud,
      s.cloud_to_mesh, 1e3 * s.rms_residual);
  return cpu[n / 2];
}

int DoMain() {
  const test::BlockScene block = test::LoadBlockScene(0.5);
  const test::BlockScene arch =
      test::LoadObjectScene("foam_arch", Eigen::Vector3d(0.06, 0.025, 0.06), 0.5);
  const int n = 101;
  std::printf("fem_tracking_bench: PointCloudTracker::Step, default TrackingParams\n");
  Measure(block, "foam_block", 5000, 0.0, n);
  Measure(block, "foam_block", 20000, 0.0, n);
  const double arch_5k = Measure(arch, "foam_arch", 5000, 0.0, n);
  const double arch_20k = Measure(arch, "foam_arch", 20000, 0.0, n);
  const double arch_lock_5k = Measure(arch, "foam_arch", 5000, 0.01, n);
  Measure(arch, "foam_arch", 20000, 0.01, n);
  std::printf("\nBENCH fem_tracking_step_5k_ms %.3f ms\n", arch_5k);
  std::printf("BENCH fem_tracking_step_20k_ms %.3f ms\n", arch_20k);
  std::printf("BENCH fem_tracking_lock_5k_ms %.3f ms\n", arch_lock_5k);
  return 0;
}

}  // namespace
}  // namespace femservo::fem

int main() { return femservo::fem::DoMain(); }
