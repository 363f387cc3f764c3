#include "fem_server/tracking/surface_visibility.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace femservo::fem {
namespace {

constexpr float kNoDepth = std::numeric_limits<float>::infinity();

// Twice the signed area of the 2D triangle (a, b, p).
double Edge(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

}  // namespace

SurfaceVisibility::SurfaceVisibility(int num_nodes, const SurfaceMesh& surface,
                                     const TrackingParams& params)
    : num_nodes_(num_nodes), surface_(surface), params_(params) {
  params_.Validate();
  for (int t = 0; t < surface_.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v = surface_.triangles(k, t);
      if (v < 0 || v >= num_nodes) {
        throw std::invalid_argument("SurfaceVisibility: surface triangle " + std::to_string(t) +
                                    " refers to node " + std::to_string(v) + ", outside [0, " +
                                    std::to_string(num_nodes) + ")");
      }
    }
  }
  const size_t side = static_cast<size_t>(params_.visibility_resolution_px) + 1;
  depth_.resize(side * side);
  const size_t num_triangles = static_cast<size_t>(surface_.triangles.cols());
  facing_.resize(num_triangles);
  triangle_visible_.resize(num_triangles);
  node_visible_.resize(static_cast<size_t>(num_nodes));
  node_mark_.resize(static_cast<size_t>(num_nodes));
  visible_triangles_.reserve(num_triangles);
  visible_nodes_.reserve(static_cast<size_t>(num_nodes));
  visible_triangle_nodes_.reserve(static_cast<size_t>(num_nodes));
}

float SurfaceVisibility::StoredDepth(double u, double v) const {
  const double fi = std::floor((u - u0_) / px_);
  const double fj = std::floor((v - v0_) / px_);
  if (!(fi >= 0 && fi < width_ && fj >= 0 && fj < height_)) return kNoDepth;
  return depth_[static_cast<size_t>(fj) * width_ + static_cast<size_t>(fi)];
}

bool SurfaceVisibility::PassesDepthTest(const Eigen::Vector3d& p_CQ) const {
  const double z = p_CQ(2);
  if (!(z >= params_.min_depth)) return false;
  const float stored = StoredDepth(p_CQ(0) / z, p_CQ(1) / z);
  return z <= stored + params_.visibility_depth_tolerance;
}

void SurfaceVisibility::Rasterise(int t, const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN) {
  double x[3], y[3], iz[3];
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d p = p_CN.col(surface_.triangles(k, t));
    iz[k] = 1.0 / p(2);
    x[k] = (p(0) * iz[k] - u0_) / px_;
    y[k] = (p(1) * iz[k] - v0_) / px_;
  }
  const double area = Edge(x[0], y[0], x[1], y[1], x[2], y[2]);
  if (area == 0) return;
  const int i0 = std::max(0, static_cast<int>(std::floor(std::min({x[0], x[1], x[2]}))));
  const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(std::max({x[0], x[1], x[2]}))));
  const int j0 = std::max(0, static_cast<int>(std::floor(std::min({y[0], y[1], y[2]}))));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(std::max({y[0], y[1], y[2]}))));
  constexpr double kInside = -1e-9;
  // A product instead of two divisions per pixel (round-off only).
  const double inv_area = 1.0 / area;
  for (int j = j0; j <= j1; ++j) {
    const double py = j + 0.5;
    for (int i = i0; i <= i1; ++i) {
      const double px = i + 0.5;
      const double b0 = Edge(x[1], y[1], x[2], y[2], px, py) * inv_area;
      const double b1 = Edge(x[2], y[2], x[0], y[0], px, py) * inv_area;
      const double b2 = 1.0 - b0 - b1;
      if (b0 < kInside || b1 < kInside || b2 < kInside) continue;
      const double inv_depth = b0 * iz[0] + b1 * iz[1] + b2 * iz[2];
      if (!(inv_depth > 0)) continue;
      float& stored = depth_[static_cast<size_t>(j) * width_ + i];
      stored = std::min(stored, static_cast<float>(1.0 / inv_depth));
    }
  }
}

void SurfaceVisibility::Compute(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN) {
  if (p_CN.cols() != num_nodes_) {
    throw std::invalid_argument("SurfaceVisibility::Compute: p_CN has " +
                                std::to_string(p_CN.cols()) + " columns, expected " +
                                std::to_string(num_nodes_));
  }
  const int num_triangles = static_cast<int>(surface_.triangles.cols());
  std::fill(triangle_visible_.begin(), triangle_visible_.end(), 0);
  std::fill(node_visible_.begin(), node_visible_.end(), 0);
  std::fill(node_mark_.begin(), node_mark_.end(), 0);
  visible_triangles_.clear();
  visible_nodes_.clear();
  visible_triangle_nodes_.clear();

  // Facing triangles and the bounding box of their image.
  double u_min = std::numeric_limits<double>::infinity();
  double v_min = u_min;
  double u_max = -u_min;
  double v_max = -u_min;
  int num_facing = 0;
  for (int t = 0; t < num_triangles; ++t) {
    facing_[t] = 0;
    const Eigen::Vector3d a = p_CN.col(surface_.triangles(0, t));
    const Eigen::Vector3d b = p_CN.col(surface_.triangles(1, t));
    const Eigen::Vector3d c = p_CN.col(surface_.triangles(2, t));
    if (!(a(2) >= params_.min_depth && b(2) >= params_.min_depth && c(2) >= params_.min_depth)) {
      continue;
    }
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const Eigen::Vector3d g = (a + b + c) / 3.0;
    const double scale = n.norm() * g.norm();
    if (!(scale > 0) || !(n.dot(g) < -params_.min_facing_cos * scale)) continue;
    facing_[t] = 1;
    ++num_facing;
    for (const Eigen::Vector3d* p : {&a, &b, &c}) {
      const double u = (*p)(0) / (*p)(2);
      const double v = (*p)(1) / (*p)(2);
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  }
  if (num_facing == 0) {
    width_ = height_ = 0;
    return;
  }

  // Square pixels over the image's bounding box, longer side = resolution.
  const int resolution = params_.visibility_resolution_px;
  const double extent = std::max(u_max - u_min, v_max - v_min);
  px_ = extent > 0 ? extent / resolution : 1.0;
  u0_ = u_min;
  v0_ = v_min;
  width_ = std::min(resolution + 1, static_cast<int>((u_max - u_min) / px_) + 1);
  height_ = std::min(resolution + 1, static_cast<int>((v_max - v_min) / px_) + 1);
  std::fill(depth_.begin(), depth_.begin() + static_cast<size_t>(width_) * height_, kNoDepth);
  for (int t = 0; t < num_triangles; ++t) {
    if (facing_[t]) Rasterise(t, p_CN);
  }

  for (int t = 0; t < num_triangles; ++t) {
    if (!facing_[t]) continue;
    const Eigen::Vector3d a = p_CN.col(surface_.triangles(0, t));
    const Eigen::Vector3d b = p_CN.col(surface_.triangles(1, t));
    const Eigen::Vector3d c = p_CN.col(surface_.triangles(2, t));
    const Eigen::Vector3d g = (a + b + c) / 3.0;
    const bool seen = PassesDepthTest(g) || PassesDepthTest(0.25 * g + 0.75 * a) ||
                      PassesDepthTest(0.25 * g + 0.75 * b) || PassesDepthTest(0.25 * g + 0.75 * c);
    if (!seen) continue;
    triangle_visible_[t] = 1;
    visible_triangles_.push_back(t);
    for (int k = 0; k < 3; ++k) node_mark_[surface_.triangles(k, t)] = 1;
  }
  for (int i = 0; i < num_nodes_; ++i) {
    if (!node_mark_[i]) continue;
    visible_triangle_nodes_.push_back(i);
    if (PassesDepthTest(p_CN.col(i))) {
      node_visible_[i] = 1;
      visible_nodes_.push_back(i);
    }
  }
}

}  // namespace femservo::fem
