// PointCloudTracker::Step allocates nothing after warm-up: this binary
// replaces the global operator new to count the allocations of a step
// (std::vector growth and the like; Eigen's own heap use goes through
// malloc and is not counted, but Step has no dynamic-size Eigen temporary).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fem_server/tracking/point_cloud_tracker.h"
#include "fem_server/tracking/test/synthetic_scene.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace femservo::fem {
namespace {

TEST(PointCloudTracker, StepAllocatesNothingAfterWarmUp) {
  const test::BlockScene scene = test::LoadBlockScene(0.5);
  const int n = scene.mesh.num_nodes();
  const Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, n);
  PointCloudTracker tracker(n, scene.surface, TrackingParams{});
  // Warm up with the largest cloud (20k points), misaligned and aligned.
  const Eigen::Matrix3Xd shifted = scene.p_CN.colwise() + Eigen::Vector3d(0.005, 0, 0.015);
  const Eigen::Matrix3Xf big = test::SampleVisibleCloud(shifted, scene.surface, 20000, 0.001, 1);
  const Eigen::Matrix3Xf aligned =
      test::SampleVisibleCloud(scene.p_CN, scene.surface, 20000, 0.001, 2);
  const Eigen::Matrix3Xf small = aligned.leftCols(3000);
  tracker.Step(scene.p_CN, v, big);
  tracker.Step(scene.p_CN, v, aligned);
  const long before = g_allocations.load();
  for (int k = 0; k < 3; ++k) {
    tracker.Step(scene.p_CN, v, big);
    tracker.Step(scene.p_CN, v, small);
    tracker.Step(shifted, v, aligned);
    tracker.Step(scene.p_CN, v, Eigen::Matrix3Xf(3, 0));
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(tracker.output().stats.visible_nodes, 0);
}

}  // namespace
}  // namespace femservo::fem
