#include "fem_server/tracking/point_cloud_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fem_server/tracking/robust_threshold.h"
#include "fem_server/tracking/triangle_geometry.h"

namespace femservo::fem {
namespace {

// Cells per axis of the longest side of the cloud's grid: for the region of
// a 0.1 m object padded by max_distance, about 5 mm cells, i.e. tens of
// points per occupied cell at 20k points.
constexpr double kCloudCellsPerSide = 32.0;
constexpr int kMaxGridCells = 32768;
// A node without a binned point within its gap to the near grid's box
// compares the near grid's points within this many cells and the points
// outside the box one by one, if there are at most kMaxOutsideCompared.
constexpr double kNearReachCells = 4.0;
constexpr int kMaxOutsideCompared = 256;
// Cells of the triangle grid: a few per mean edge (margin = cell), at least 2 mm.
constexpr double kTriangleCellsPerEdge = 4.0;
constexpr double kMinTriangleCell = 0.002;  // m

double RootMeanSquare(const std::vector<double>& d) {
  if (d.empty()) return 0.0;
  double sum = 0;
  for (double x : d) sum += x * x;
  return std::sqrt(sum / static_cast<double>(d.size()));
}

}  // namespace

PointCloudTracker::PointCloudTracker(int num_nodes, const SurfaceMesh& surface,
                                     const TrackingParams& params)
    : num_nodes_(num_nodes),
      params_(params),
      visibility_(num_nodes, surface, params),
      cloud_grid_(kMaxGridCells),
      vertex_grid_(kMaxGridCells),
      triangle_grid_(kMaxGridCells),
      packed_(static_cast<int>(surface.triangles.cols())),
      far_grid_(kMaxGridCells) {
  if (num_nodes < 1) {
    throw std::invalid_argument("PointCloudTracker: num_nodes = " + std::to_string(num_nodes) +
                                ": must be >= 1");
  }
  // Node -> surface triangles (CSR), for the one-ring search.
  rings_ = BuildNodeRings(num_nodes, surface);

  const int cap = params_.max_cloud_points;
  output_.forces = Eigen::VectorXd::Zero(3 * num_nodes);
  output_.stiffness_diagonal = Eigen::VectorXd::Zero(3 * num_nodes);
  output_.stiffness_blocks = Eigen::Matrix3Xd::Zero(3, 3 * num_nodes);
  output_.damping = Eigen::VectorXd::Zero(num_nodes);
  cloud_.resize(3, cap);
  vertices_.resize(3, num_nodes);
  node_pairs_.reserve(static_cast<size_t>(num_nodes));
  cloud_pairs_.reserve(static_cast<size_t>(cap));
  distances_.reserve(static_cast<size_t>(std::max(cap, num_nodes)));
  scratch_.reserve(static_cast<size_t>(std::max(cap, num_nodes)));
  outside_.reserve(static_cast<size_t>(kMaxOutsideCompared) + 1);
  weight_sum_.resize(static_cast<size_t>(num_nodes));
  far_points_.resize(3, cap);
  far_slot_.resize(static_cast<size_t>(cap));
  far_sq_.resize(static_cast<size_t>(cap));
  far_inside_.resize(static_cast<size_t>(cap));
}

void PointCloudTracker::TakeCloud(const Eigen::Ref<const Eigen::Matrix3Xf>& p_CY,
                                  const Eigen::AlignedBox3d& region) {
  TrackingStats& stats = output_.stats;
  const long long m = p_CY.cols();
  const long long cap = params_.max_cloud_points;
  const long long stride = m > cap ? (m + cap - 1) / cap : 1;
  const long long examined = (m + stride - 1) / stride;
  stats.cloud_points_skipped = static_cast<int>(m - examined);
  int used = 0;
  for (long long c = 0; c < m; c += stride) {
    const Eigen::Vector3d y = p_CY.col(c).cast<double>();
    if (!y.allFinite()) {
      ++stats.cloud_points_non_finite;
    } else if (!(y(2) >= params_.min_depth)) {
      ++stats.cloud_points_behind;
    } else if (!region.contains(y)) {
      ++stats.cloud_points_far;
    } else {
      cloud_.col(used++) = y;
    }
  }
  stats.cloud_points_used = used;
}

void PointCloudTracker::MatchMeshToCloud(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN,
                                         const Eigen::AlignedBox3d& region) {
  TrackingStats& stats = output_.stats;
  const int used = stats.cloud_points_used;
  // The cloud binned in the small cells around the visible surface (the
  // near grid) holds every point of that box; a point outside the box is
  // at least `gap` from the node. So a binned point found within `gap` is
  // the nearest of all. Else (a node at the box's edge, where the cloud
  // ends) the nearest within `reach` of the near grid and of the few points
  // outside its box, compared one by one; and if neither is within reach
  // (a misaligned model, a hole in the cloud), the grid of the whole
  // cloud, built once per step if needed.
  const UniformGrid& near = triangle_grid_.points();
  const Eigen::AlignedBox3d& box = triangle_grid_.box();
  const double reach = std::min(params_.max_distance, kNearReachCells * triangle_grid_.cell_size());
  bool outside_listed = false;
  bool cloud_grid_built = false;
  distances_.clear();
  for (int i : visibility_.visible_nodes()) {
    const Eigen::Vector3d q = p_CN.col(i);
    const double gap = std::min((q - box.min()).minCoeff(), (box.max() - q).minCoeff());
    double d2 = 0;
    int y = gap > 0 ? near.Nearest(q, reach, &d2) : -1;
    if (gap > 0 && !(y >= 0 && d2 <= gap * gap)) {
      if (!outside_listed) {
        ListOutsidePoints(near, used);
        outside_listed = true;
      }
      if (static_cast<int>(outside_.size()) > kMaxOutsideCompared) {
        y = -1;
      } else {
        if (y < 0) d2 = reach * reach;
        for (int c : outside_) {
          const double e2 = (cloud_.col(c) - q).squaredNorm();
          if (e2 < d2) {
            d2 = e2;
            y = c;
          }
        }
      }
    }
    if (y < 0) {
      if (!cloud_grid_built) {
        cloud_grid_.Build(region, region.sizes().maxCoeff() / kCloudCellsPerSide, cloud_, used);
        cloud_grid_built = true;
      }
      y = cloud_grid_.Nearest(q, params_.max_distance, &d2);
    }
    if (y < 0) continue;
    node_pairs_.push_back({i, y});
    distances_.push_back(std::sqrt(d2));
  }
  const double threshold = RobustThreshold(
      distances_, params_.outlier_k, params_.outlier_min_margin, params_.max_distance, &scratch_);
  stats.threshold_mesh_to_cloud = threshold;
  size_t kept = 0;
  for (size_t p = 0; p < node_pairs_.size(); ++p) {
    if (distances_[p] > threshold) continue;
    node_pairs_[kept] = node_pairs_[p];
    distances_[kept] = distances_[p];
    ++kept;
  }
  node_pairs_.resize(kept);
  distances_.resize(kept);
  stats.mesh_to_cloud = static_cast<int>(kept);
  stats.rejected_mesh_to_cloud = stats.visible_nodes - stats.mesh_to_cloud;
  stats.rms_mesh_to_cloud = RootMeanSquare(distances_);
}

void PointCloudTracker::ListOutsidePoints(const UniformGrid& near, int used) {
  outside_.clear();
  for (int c = 0; c < used; ++c) {
    if (near.held(c) >= 0) continue;
    outside_.push_back(c);
    if (static_cast<int>(outside_.size()) > kMaxOutsideCompared) return;  // the whole-cloud grid then
  }
}

void PointCloudTracker::MatchFarCloudToMesh(int num_far) {
  // Points farther than the margin: their grid candidates again up to
  // max_distance, then the one-ring of the nearest vertex of the visible
  // triangles.
  const std::vector<int>& nodes = visibility_.visible_triangle_nodes();
  // Over the vertices' box, not the region: Nearest is exact for queries
  // outside the box too, and the grid has far fewer cells.
  vertex_grid_.Build(triangle_grid_.box(), std::max(max_edge_, 1e-4), vertices_,
                     static_cast<int>(nodes.size()));
  const double max_sq = params_.max_distance * params_.max_distance;
  far_grid_.Build(triangle_grid_.box(), triangle_grid_.cell_size(), far_points_, num_far);
  closest_far_.Run(packed_, triangle_grid_, far_grid_, max_sq);
  for (int f = 0; f < num_far; ++f) {
    const int h = far_grid_.held(f);
    far_slot_[f] = h < 0 ? -1 : closest_far_.slot(h);
    far_sq_[f] = h < 0 ? max_sq : closest_far_.distance_sq(h);
    far_inside_[f] = h >= 0 && closest_far_.inside(h);
    const Eigen::Vector3d y = far_points_.col(f);
    double d2 = 0;
    const int v = vertex_grid_.Nearest(y, params_.max_distance + max_edge_, &d2);
    if (v < 0) continue;
    const int n = nodes[v];
    for (int r = rings_.start[n]; r < rings_.start[n + 1]; ++r) {
      const int k = packed_.slot_of(rings_.triangles[r]);
      bool inside = false;
      if (k >= 0 && packed_.Offer(k, y, &far_sq_[f], &inside)) {
        far_slot_[f] = k;
        far_inside_[f] = inside;
      }
    }
  }
}

void PointCloudTracker::PrepareSurface(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN) {
  const std::vector<int>& nodes = visibility_.visible_triangle_nodes();
  const int num_vertices = static_cast<int>(nodes.size());
  for (int k = 0; k < num_vertices; ++k) vertices_.col(k) = p_CN.col(nodes[k]);
  // Small cells around the visible surface only: a point then has about six
  // candidate triangles, and points within a cell size of the surface
  // (steady tracking) get their exact closest point from those alone.
  const double cell = std::max(kMinTriangleCell, mean_edge_ / kTriangleCellsPerEdge);
  Eigen::AlignedBox3d surface_box;
  for (int k = 0; k < num_vertices; ++k) surface_box.extend(vertices_.col(k));
  surface_box.min().array() -= cell;
  surface_box.max().array() += cell;
  triangle_grid_.Build(surface_box, cell, cell, p_CN, visibility_.surface().triangles,
                       visibility_.visible_triangles());
  triangle_grid_.Bin(cloud_, output_.stats.cloud_points_used);
}

void PointCloudTracker::MatchCloudToMesh(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN) {
  TrackingStats& stats = output_.stats;
  packed_.Pack(p_CN, visibility_.surface().triangles, visibility_.visible_triangles());
  const int used = stats.cloud_points_used;

  // Within the margin: exact, all points at once (binned by PrepareSurface).
  const UniformGrid& binned = triangle_grid_.points();
  closest_.Run(packed_, triangle_grid_, binned, triangle_grid_.margin() * triangle_grid_.margin());
  // The rest, the points outside the grid's box then those without a
  // candidate within the margin, take the far search.
  int num_far = 0;
  for (int c = 0; c < used; ++c) {
    if (binned.held(c) >= 0) continue;
    far_points_.col(num_far++) = cloud_.col(c);
  }
  for (int h = 0; h < binned.num_points(); ++h) {
    if (closest_.slot(h) >= 0) continue;
    far_points_.col(num_far++) = cloud_.col(binned.index(h));
  }
  stats.cloud_to_mesh_far_searches = num_far;
  if (num_far > 0) MatchFarCloudToMesh(num_far);

  // The pairs in the binned order, where the arrays are read in sequence,
  // then the far points'. (The order only changes the round-off of the
  // sums in Accumulate.)
  distances_.clear();
  const double* x = binned.x();
  const double* y = binned.y();
  const double* z = binned.z();
  auto add = [&](int k, const Eigen::Vector3d& p, const TrianglePoint& q, double d2) {
    cloud_pairs_.push_back({packed_.triangle(k), q.bary, p - q.p});
    distances_.push_back(std::sqrt(d2));
  };
  for (int h = 0; h < binned.num_points(); ++h) {
    const int k = closest_.slot(h);
    if (k < 0) continue;
    const Eigen::Vector3d p(x[h], y[h], z[h]);
    // One add per branch: a TrianglePoint merged from both went through
    // the stack and stalled on store forwarding.
    if (closest_.inside(h)) {
      add(k, p, packed_.Resolve(k, p, true), closest_.distance_sq(h));
    } else {
      add(k, p, packed_.Resolve(k, p, false), closest_.distance_sq(h));
    }
  }
  for (int f = 0; f < num_far; ++f) {
    const int k = far_slot_[f];
    if (k < 0) continue;
    const Eigen::Vector3d p = far_points_.col(f);
    add(k, p, packed_.Resolve(k, p, far_inside_[f] != 0), far_sq_[f]);
  }
  const double threshold = RobustThreshold(
      distances_, params_.outlier_k, params_.outlier_min_margin, params_.max_distance, &scratch_);
  stats.threshold_cloud_to_mesh = threshold;
  size_t kept = 0;
  for (size_t p = 0; p < cloud_pairs_.size(); ++p) {
    if (distances_[p] > threshold) continue;
    if (kept != p) {  // most pairs are kept: no copy onto themselves
      cloud_pairs_[kept] = cloud_pairs_[p];
      distances_[kept] = distances_[p];
    }
    ++kept;
  }
  cloud_pairs_.resize(kept);
  distances_.resize(kept);
  stats.cloud_to_mesh = static_cast<int>(kept);
  stats.rejected_cloud_to_mesh = stats.cloud_points_used - stats.cloud_to_mesh;
  stats.rms_cloud_to_mesh = RootMeanSquare(distances_);
}

void PointCloudTracker::Accumulate(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN,
                                   const Eigen::Ref<const Eigen::Matrix3Xd>& v_CN) {
  const TrackingStats& stats = output_.stats;
  const double ks = params_.stiffness;
  const bool both = params_.use_mesh_to_cloud && params_.use_cloud_to_mesh;
  const double share_mc = both ? 1.0 - params_.cloud_to_mesh_weight : 1.0;
  const double share_cm = both ? params_.cloud_to_mesh_weight : 1.0;
  std::fill(weight_sum_.begin(), weight_sum_.end(), 0.0);
  Eigen::VectorXd& f = output_.forces;

  Eigen::Matrix3Xd& blocks = output_.stiffness_blocks;
  for (const NodePair& pair : node_pairs_) {
    const Eigen::Vector3d r = cloud_.col(pair.point) - p_CN.col(pair.node);
    f.segment<3>(3 * pair.node) += (ks * share_mc) * r;
    weight_sum_[pair.node] += share_mc;
    if (params_.slide_along_surface && r.norm() > 1e-7) {
      blocks.middleCols<3>(3 * pair.node) += (ks * share_mc / r.squaredNorm()) * (r * r.transpose());
    } else {
      blocks.middleCols<3>(3 * pair.node).diagonal().array() += ks * share_mc;
    }
  }
  if (!cloud_pairs_.empty()) {
    // The cloud->mesh pairs share share_cm * (visible nodes) of weight, so
    // the pull does not grow with the density of the cloud.
    const double w =
        share_cm * std::max(1, stats.visible_nodes) / static_cast<double>(cloud_pairs_.size());
    const Eigen::Matrix3Xi& triangles = visibility_.surface().triangles;
    // Each pair's pull, weight and stiffness spread to its triangle's nodes
    // by its barycentric weights; the stiffness isotropic (the blocks'
    // diagonals only) or along the pair.
    auto spread = [&](const CloudPair& pair, const auto& add_stiffness) {
      for (int k = 0; k < 3; ++k) {
        const int j = triangles(k, pair.triangle);
        const double wj = w * pair.bary(k);
        f.segment<3>(3 * j) += (ks * wj) * pair.residual;
        weight_sum_[j] += wj;
        add_stiffness(blocks.middleCols<3>(3 * j), ks * wj);
      }
    };
    if (!params_.slide_along_surface) {
      for (const CloudPair& pair : cloud_pairs_) {
        spread(pair, [](auto block, double k) { block.diagonal().array() += k; });
      }
    } else {
      for (const CloudPair& pair : cloud_pairs_) {
        // Along the pair vector, or for a point on the surface the face normal.
        Eigen::Vector3d d = pair.residual;
        if (d.norm() < 1e-7) {
          const Eigen::Vector3d a = p_CN.col(triangles(0, pair.triangle));
          d = (p_CN.col(triangles(1, pair.triangle)) - a).cross(p_CN.col(triangles(2, pair.triangle)) - a);
        }
        const double norm = d.norm();
        const Eigen::Matrix3d direction =
            norm > 0 ? Eigen::Matrix3d(d * d.transpose() / (norm * norm)) : Eigen::Matrix3d::Zero();
        spread(pair, [&direction](auto block, double k) { block += k * direction; });
      }
    }
  }
  for (int i = 0; i < num_nodes_; ++i) {
    const double ws = weight_sum_[i];
    if (ws <= 0) continue;
    output_.stiffness_diagonal.segment<3>(3 * i).setConstant(ks * ws);
    const double c = params_.damping * std::min(1.0, ws);
    output_.damping(i) = c;
    f.segment<3>(3 * i) -= c * v_CN.col(i);
  }
}

const TrackingOutput& PointCloudTracker::Step(const Eigen::Ref<const Eigen::Matrix3Xd>& p_CN,
                                              const Eigen::Ref<const Eigen::Matrix3Xd>& v_CN,
                                              const Eigen::Ref<const Eigen::Matrix3Xf>& p_CY) {
  if (p_CN.cols() != num_nodes_ || v_CN.cols() != num_nodes_) {
    throw std::invalid_argument("PointCloudTracker::Step: p_CN has " + std::to_string(p_CN.cols()) +
                                " and v_CN " + std::to_string(v_CN.cols()) + " columns, expected " +
                                std::to_string(num_nodes_));
  }
  output_.forces.setZero();
  output_.stiffness_diagonal.setZero();
  output_.stiffness_blocks.setZero();
  output_.damping.setZero();
  output_.stats = TrackingStats{};
  TrackingStats& stats = output_.stats;
  stats.cloud_points_in = static_cast<int>(std::min<Eigen::Index>(p_CY.cols(), 2147483647));
  node_pairs_.clear();
  cloud_pairs_.clear();
  if (!p_CN.allFinite() || !v_CN.allFinite()) {
    stats.model_finite = false;
    return output_;
  }

  visibility_.Compute(p_CN);
  stats.visible_triangles = static_cast<int>(visibility_.visible_triangles().size());
  stats.visible_nodes = static_cast<int>(visibility_.visible_nodes().size());
  Eigen::AlignedBox3d region;
  for (int i : visibility_.visible_triangle_nodes()) region.extend(p_CN.col(i));
  max_edge_ = 0;
  mean_edge_ = 0;
  const Eigen::Matrix3Xi& triangles = visibility_.surface().triangles;
  for (int t : visibility_.visible_triangles()) {
    for (int k = 0; k < 3; ++k) {
      const double e = (p_CN.col(triangles(k, t)) - p_CN.col(triangles((k + 1) % 3, t))).norm();
      max_edge_ = std::max(max_edge_, e);
      mean_edge_ += e;
    }
  }
  if (stats.visible_triangles > 0) mean_edge_ /= 3.0 * stats.visible_triangles;
  if (region.isEmpty()) {
    // Nothing of the model is visible: no pairs; count the cloud anyway.
    region.setEmpty();
    TakeCloud(p_CY, region);
    return output_;
  }
  region.min().array() -= params_.max_distance;
  region.max().array() += params_.max_distance;
  TakeCloud(p_CY, region);

  PrepareSurface(p_CN);
  if (params_.use_mesh_to_cloud) MatchMeshToCloud(p_CN, region);
  if (params_.use_cloud_to_mesh) MatchCloudToMesh(p_CN);
  Accumulate(p_CN, v_CN);
  stats.rms_residual = stats.cloud_to_mesh > 0 ? stats.rms_cloud_to_mesh : stats.rms_mesh_to_cloud;
  return output_;
}

}  // namespace femservo::fem
