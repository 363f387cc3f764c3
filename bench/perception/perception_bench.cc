// Perception figures of issue 5: sim render of a 2,000-triangle mesh, a
// 640x480 frame to OBJECT_CLOUD (with the time of each of its stages) and to
// FEATURE_POINTS (one core, median), and frames lost by 640x480 RGB-D at 60 Hz
// through LCM on this host.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include <time.h>

#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/apriltag_tracker.h"
#include "perception/cloud_filter.h"
#include "perception/color_segmenter.h"
#include "perception/hsv_thresholds.h"
#include "perception/organized_cloud.h"
#include "perception/organized_outlier_filter.h"
#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"
#include "procs/perception_lcm/library_threads.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/lcm_node.h"
#include "procs/runtime/lcm_url.h"
#include "procs/translators/cloud_translator.h"
#include "procs/translators/feature_translator.h"
#include "procs/translators/rgbd_frame_translator.h"

namespace femservo {
namespace {

using Clock = std::chrono::steady_clock;

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * ts.tv_sec + 1e-6 * ts.tv_nsec;
}

/// Median thread CPU time of f (ms): the one-core cost, whatever else this
/// shared 2-core host runs (wall time is printed too).
template <class F>
double MedianMs(int n, F&& f, const char* what = nullptr) {
  std::vector<double> cpu, wall;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    const double c0 = ThreadCpuMs();
    f(i);
    cpu.push_back(ThreadCpuMs() - c0);
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::nth_element(cpu.begin(), cpu.begin() + n / 2, cpu.end());
  std::nth_element(wall.begin(), wall.begin() + n / 2, wall.end());
  if (what) std::printf("  %-28s median %7.2f ms CPU, %7.2f ms wall\n", what, cpu[n / 2], wall[n / 2]);
  return cpu[n / 2];
}

perception::SceneTruth Scene() {
  // 2 x 32 x 31 = 1,984 triangles, five 3 cm tags, 0.6 m away.
  return perception::MakeSphereScene({0.01, 0.02, 0.72}, 0.12,
                                     {{0, 0, -1}, {0.45, 0, -1}, {-0.45, 0, -1}, {0, 0.45, -1}, {0, -0.45, -1}},
                                     {0, 5, 12, 23, 42}, 0.03, 32, 32);
}

/// Profile of frame -> cloud: each stage of ColorSegmenter::Segment timed
/// alone, with the default options.
void PrintCloudStages(const perception::RgbdImage& img, const rgbd_frame_t& raw) {
  const perception::SegmenterOptions o;
  MedianMs(
      50, [&](int) { RgbdImageFromMessage(raw); }, "  decode raw");
  cv::Mat hsv, mask, tmp, cleaned;
  MedianMs(
      50, [&](int) { perception::ThresholdHsv(img.color, o.hsv, &hsv, &mask); }, "  HSV threshold");
  const cv::Mat open = cv::getStructuringElement(cv::MORPH_ELLIPSE, {o.open_px, o.open_px});
  const cv::Mat close = cv::getStructuringElement(cv::MORPH_ELLIPSE, {o.close_px, o.close_px});
  MedianMs(50, [&](int) {
    cv::morphologyEx(mask, tmp, cv::MORPH_OPEN, open);
    cv::morphologyEx(tmp, cleaned, cv::MORPH_CLOSE, close);
  }, "  opening + closing");
  perception::OrganizedCloud grid;
  perception::PixelRays rays;
  MedianMs(
      50,
      [&](int) {
        perception::BackProjectMasked(cleaned, img, o.min_depth, o.max_depth, o.filter.outlier_window_px, &rays, &grid);
      },
      "  back-projection");
  perception::OrganizedOutlierFilter outliers(o.filter.outlier());
  std::vector<Eigen::Vector3f> inliers, voxels;
  int removed = 0;
  MedianMs(50, [&](int) { removed = outliers.Apply(grid, &inliers); }, "  outlier removal (pixel grid, depth-relative)");
  perception::OrganizedOutlierOptions absolute = o.filter.outlier();
  absolute.depth_relative = false;
  perception::OrganizedOutlierFilter one_threshold(absolute);
  std::vector<Eigen::Vector3f> inliers_absolute;
  MedianMs(
      50, [&](int) { one_threshold.Apply(grid, &inliers_absolute); },
      "  outlier removal (pixel grid, one threshold: outlier_depth_relative false)");
  perception::CloudFilterOptions voxel_only = o.filter;
  voxel_only.outlier_neighbours = 0;
  perception::CloudFilter voxel(voxel_only);
  MedianMs(50, [&](int) { voxel.Filter(grid, &voxels); }, "  voxel grid (PCL, all points)");
  MedianMs(50, [&](int i) { CloudToMessage(voxels, img, i); }, "  to point_cloud_t");
  std::printf("  %zu points with depth, %d outliers, %zu voxels\n", inliers.size() + removed, removed, voxels.size());
}

int64_t LostFramesAt60Hz(const rgbd_frame_t& frame, int frames) {
  const int port = 40001 + 2 * (getpid() % 5000);
  const std::string url = ImageLcmUrl("udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0");
  std::atomic<int64_t> received{0};  // before the node: destroyed after it
  ProcessHealth rx_health, tx_health;
  LcmNode rx(url, rx_health), tx(url, tx_health);
  rx.Subscribe<rgbd_frame_t>(channels::kCameraRgbd, [&](const rgbd_frame_t&, const RxInfo&) { received.fetch_add(1); });
  rx.Start();
  rgbd_frame_t m = frame;
  auto next = Clock::now();
  for (int i = 0; i < frames; ++i) {
    m.header.seq = i;
    tx.Publish(channels::kCameraRgbd, m);
    next += std::chrono::microseconds(16667);
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  rx.Stop();
  return frames - received.load();
}

int Main() {
  StopLibraryThreads();
  const perception::SceneTruth scene = Scene();
  std::printf("mesh: %zu triangles, %zu markers\n", scene.mesh.triangles.size(), scene.markers.size());
  perception::SimCamera cam(perception::SimCameraOptions{});
  const double render_ms = MedianMs(100, [&](int i) { cam.Render(scene, i, 0); }, "sim render");
  const perception::RgbdImage image = cam.Render(scene, 0, 0);

  const rgbd_frame_t raw = RgbdImageToMessage(image, {});
  const rgbd_frame_t compressed =
      RgbdImageToMessage(image, {perception::ColorEncoding::kJpeg, perception::DepthEncoding::kPng, 90, 1});
  const double encode_ms = MedianMs(
      30,
      [&](int) {
        RgbdImageToMessage(image, {perception::ColorEncoding::kJpeg, perception::DepthEncoding::kPng, 90, 1});
      },
      "encode jpeg+png");
  std::printf("frame sizes: raw %zu KB, jpeg+png %zu KB (encode %.2f ms)\n",
              (raw.color_data.size() + raw.depth_data.size()) / 1024,
              (compressed.color_data.size() + compressed.depth_data.size()) / 1024, encode_ms);

  // One core: OpenCV's worker threads would take part of the colour
  // stages off this thread's CPU clock.
  const int cv_threads = cv::getNumThreads();
  cv::setNumThreads(1);
  perception::ColorSegmenter segmenter(perception::SegmenterOptions{});
  size_t points = 0;
  const double cloud_ms = MedianMs(
      100,
      [&](int i) {
        const perception::RgbdImage img = RgbdImageFromMessage(raw);
        const perception::SegmentedCloud c = segmenter.Segment(img);
        points = CloudToMessage(c.points_C, img, i).xyz.size() / 3;
      },
      "raw frame -> cloud");
  PrintCloudStages(RgbdImageFromMessage(raw), raw);
  const double cloud_compressed_ms = MedianMs(
      30,
      [&](int i) {
        const perception::RgbdImage img = RgbdImageFromMessage(compressed);
        CloudToMessage(segmenter.Segment(img).points_C, img, i);
      },
      "jpeg+png frame -> cloud");

  if (getenv("PERCEPTION_BENCH_SWEEP")) {
    const perception::RgbdImage img = RgbdImageFromMessage(raw);
    for (double leaf : {0.004, 0.006, 0.008, 0.010}) {
      for (int k : {8, 16}) {
        perception::SegmenterOptions o;
        o.filter.voxel_leaf = leaf;
        o.filter.outlier_neighbours = k;
        perception::ColorSegmenter s(o);
        size_t n = 0;
        char label[64];
        std::snprintf(label, sizeof label, "leaf %.3f K %d", leaf, k);
        MedianMs(20, [&](int) { n = s.Segment(img).points_C.size(); }, label);
        std::printf("    %zu points\n", n);
      }
    }
    for (double d : {1.0, 1.5, 2.0}) {
      perception::AprilTagTrackerOptions o;
      o.expected_ids = {0, 5, 12, 23, 42};
      o.quad_decimate = d;
      perception::AprilTagTracker t(o);
      char label[64];
      std::snprintf(label, sizeof label, "decimate %.1f", d);
      int ok = 0;
      double worst = 0;
      MedianMs(20, [&](int) {
        const auto f = t.Track(img);
        ok = 0;
        for (size_t i = 0; i < f.size(); ++i) {
          if (!f[i].valid) continue;
          ++ok;
          worst = std::max(worst, (f[i].p_C - scene.markers[i].p_CM).norm());
        }
      }, label);
      std::printf("    %d valid, worst %.2f mm\n", ok, 1e3 * worst);
    }
  }
  cv::setNumThreads(cv_threads);
  perception::AprilTagTrackerOptions topt;
  topt.expected_ids = {0, 5, 12, 23, 42};
  perception::AprilTagTracker tracker(topt);
  int valid = 0;
  const double features_ms = MedianMs(
      50,
      [&](int i) {
        const perception::RgbdImage img = RgbdImageFromMessage(raw);
        const feature_points_t f = FeaturesToMessage(tracker.Track(img), img, i);
        valid = static_cast<int>(std::count(f.valid.begin(), f.valid.end(), true));
      },
      "raw frame -> features");
  const int frames = 300;
  const int64_t lost = LostFramesAt60Hz(raw, frames);

  std::printf("cloud: %zu points; frame (jpeg+png) -> cloud %.2f ms; features: %d/5 valid\n", points,
              cloud_compressed_ms, valid);
  std::printf("60 Hz raw RGB-D (%zu KB/frame) over LCM: %lld of %d frames lost\n",
              (raw.color_data.size() + raw.depth_data.size()) / 1024, static_cast<long long>(lost), frames);
  std::printf("BENCH sim_render_ms %.2f\n", render_ms);
  std::printf("BENCH frame_to_cloud_ms %.2f\n", cloud_ms);
  std::printf("BENCH frame_to_features_ms %.2f\n", features_ms);
  std::printf("BENCH rgbd_lost_frames_60hz %lld\n", static_cast<long long>(lost));
  return 0;
}

}  // namespace
}  // namespace femservo

int main() { return femservo::Main(); }
