#pragma once
/// @file
/// Synthetic scenes for the tracking tests: the foam block in front of the
/// camera and clouds sampled from the visible surface of a displaced copy.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fem_server/mesh/gmsh_loader.h"
#include "fem_server/mesh/surface.h"
#include "fem_server/mesh/tet_mesh.h"
#include "fem_server/tracking/surface_visibility.h"
#include "fem_server/tracking/tracking_params.h"
#include "fem_server/tracking/triangle_geometry.h"

namespace femservo::fem::test {

/// The foam block with its top face (z_M = 0.04) toward the camera, the
/// centre of that face on the optical axis at `distance` (m): p_C =
/// R (p_M - (0.05, 0.03, 0.04)) + (0, 0, distance), R = diag(1, -1, -1).
struct BlockScene {
  TetMesh mesh;
  SurfaceMesh surface;
  Eigen::Matrix3Xd p_CN;
};

/// Reference object `name` (fem_server/objects/<name>.msh) placed like the
/// block: the point `top_M` of its top face on the optical axis at
/// `distance`, the top face toward the camera.
inline BlockScene LoadObjectScene(const std::string& name, const Eigen::Vector3d& top_M,
                                  double distance) {
  BlockScene scene;
  scene.mesh = LoadGmsh(std::string(FEMSERVO_SOURCE_DIR) + "/fem_server/objects/" + name + ".msh");
  scene.surface = ExtractSurface(scene.mesh);
  const Eigen::Matrix3d R = Eigen::Vector3d(1, -1, -1).asDiagonal();
  scene.p_CN.resize(3, scene.mesh.num_nodes());
  for (int i = 0; i < scene.mesh.num_nodes(); ++i) {
    scene.p_CN.col(i) = R * (scene.mesh.nodes.col(i) - top_M) + Eigen::Vector3d(0, 0, distance);
  }
  return scene;
}

inline BlockScene LoadBlockScene(double distance = 0.5) {
  return LoadObjectScene("foam_block", Eigen::Vector3d(0.05, 0.03, 0.04), distance);
}

/// `p_CN` with every node moved by `shift` (m).
inline Eigen::Matrix3Xd Shifted(const Eigen::Matrix3Xd& p_CN, const Eigen::Vector3d& shift) {
  return p_CN.colwise() + shift;
}

/// `p_CN` bent: each node moved along +z_C by curvature * x_C^2 (m).
inline Eigen::Matrix3Xd Bend(const Eigen::Matrix3Xd& p_CN, double curvature) {
  Eigen::Matrix3Xd out = p_CN;
  for (int i = 0; i < out.cols(); ++i) out(2, i) += curvature * out(0, i) * out(0, i);
  return out;
}

/// `count` points uniformly (by area) on the part of the surface at p_CN
/// that the camera sees (visible triangles, samples passing the z-buffer
/// test), plus isotropic Gaussian noise of `noise` (m) per axis.
inline Eigen::Matrix3Xf SampleVisibleCloud(const Eigen::Matrix3Xd& p_CN, const SurfaceMesh& surface,
                                           int count, double noise, unsigned seed) {
  SurfaceVisibility visibility(static_cast<int>(p_CN.cols()), surface, TrackingParams{});
  visibility.Compute(p_CN);
  const std::vector<int>& triangles = visibility.visible_triangles();
  std::vector<double> areas;
  for (int t : triangles) {
    const Eigen::Vector3d a = p_CN.col(surface.triangles(0, t));
    const Eigen::Vector3d b = p_CN.col(surface.triangles(1, t));
    const Eigen::Vector3d c = p_CN.col(surface.triangles(2, t));
    areas.push_back(0.5 * (b - a).cross(c - a).norm());
  }
  std::mt19937 rng(seed);
  std::discrete_distribution<int> pick(areas.begin(), areas.end());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, noise > 0 ? noise : 1.0);
  Eigen::Matrix3Xf cloud(3, count);
  int n = 0;
  while (n < count) {
    const int t = triangles[pick(rng)];
    double u = unit(rng);
    double v = unit(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Eigen::Vector3d a = p_CN.col(surface.triangles(0, t));
    const Eigen::Vector3d b = p_CN.col(surface.triangles(1, t));
    const Eigen::Vector3d c = p_CN.col(surface.triangles(2, t));
    Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
    if (!visibility.PassesDepthTest(p)) continue;
    if (noise > 0) p += Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    cloud.col(n++) = p.cast<float>();
  }
  return cloud;
}

/// Distance of p to the surface at positions p_CN (all triangles, brute force), m.
inline double DistanceToSurface(const Eigen::Vector3d& p, const Eigen::Matrix3Xd& p_CN,
                                const SurfaceMesh& surface) {
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < surface.triangles.cols(); ++t) {
    const TrianglePoint q = ClosestPointOnTriangle(p, p_CN.col(surface.triangles(0, t)),
                                                   p_CN.col(surface.triangles(1, t)),
                                                   p_CN.col(surface.triangles(2, t)));
    best = std::min(best, (q.p - p).norm());
  }
  return best;
}

/// The rigid motion (R, t) minimising sum w_i |R p_i + t - q_i|^2 (weighted
/// Kabsch), applied to every column of `x`.
inline void ApplyRigidFit(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& q,
                          const std::vector<double>& w, Eigen::Matrix3Xd* x) {
  double total = 0;
  Eigen::Vector3d cp = Eigen::Vector3d::Zero();
  Eigen::Vector3d cq = Eigen::Vector3d::Zero();
  for (int i = 0; i < p.cols(); ++i) {
    total += w[i];
    cp += w[i] * p.col(i);
    cq += w[i] * q.col(i);
  }
  if (!(total > 0)) return;
  cp /= total;
  cq /= total;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int i = 0; i < p.cols(); ++i) H += w[i] * (p.col(i) - cp) * (q.col(i) - cq).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  const Eigen::Vector3d t = cq - R * cp;
  for (int i = 0; i < x->cols(); ++i) x->col(i) = R * x->col(i) + t;
}

}  // namespace femservo::fem::test
