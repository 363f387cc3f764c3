#include "procs/viewer/scene_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace femservo::viewer {

std::vector<int32_t> SurfaceTriangles(const std::vector<int32_t>& tets, const std::vector<float>& xyz) {
  if (tets.size() % 4 != 0)
    throw std::invalid_argument("tets: " + std::to_string(tets.size()) + " indices, not 4 per tetrahedron");
  const int64_t n_nodes = static_cast<int64_t>(xyz.size() / 3);
  for (int32_t i : tets) {
    if (i < 0 || i >= n_nodes) {
      throw std::invalid_argument("tets: node index " + std::to_string(i) + " outside [0, " + std::to_string(n_nodes) +
                                  ")");
    }
  }
  // Each face keyed by its sorted nodes; the value: how often seen, and the
  // face with the fourth node of its (first) tetrahedron.
  struct Face {
    int count = 0;
    std::array<int32_t, 4> abcd{};
  };
  std::map<std::array<int32_t, 3>, Face> faces;
  static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
  for (size_t t = 0; t < tets.size(); t += 4) {
    for (const auto& f : kFaces) {
      std::array<int32_t, 3> key{tets[t + f[0]], tets[t + f[1]], tets[t + f[2]]};
      std::sort(key.begin(), key.end());
      Face& face = faces[key];
      if (face.count++ == 0) face.abcd = {tets[t + f[0]], tets[t + f[1]], tets[t + f[2]], tets[t + f[3]]};
    }
  }
  std::vector<int32_t> out;
  for (const auto& kv : faces) {
    if (kv.second.count != 1) continue;
    std::array<int32_t, 4> f = kv.second.abcd;
    auto P = [&](int32_t i, int k) { return static_cast<double>(xyz[static_cast<size_t>(3 * i + k)]); };
    double e1[3], e2[3], out_dir[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = P(f[1], k) - P(f[0], k);
      e2[k] = P(f[2], k) - P(f[0], k);
      out_dir[k] = P(f[0], k) - P(f[3], k);
    }
    const double nx = e1[1] * e2[2] - e1[2] * e2[1], ny = e1[2] * e2[0] - e1[0] * e2[2],
                 nz = e1[0] * e2[1] - e1[1] * e2[0];
    if (nx * out_dir[0] + ny * out_dir[1] + nz * out_dir[2] < 0) std::swap(f[1], f[2]);
    out.insert(out.end(), {f[0], f[1], f[2]});
  }
  return out;
}

int DecimationStride(int n, int max_points) {
  if (n <= max_points || max_points <= 0) return 1;
  return (n + max_points - 1) / max_points;
}

int DecimatedCount(int n, int max_points) {
  if (n <= 0) return 0;
  const int k = DecimationStride(n, max_points);
  return (n + k - 1) / k;
}

Pose PoseFromRowMajor(const double* X) {
  Pose pose;
  pose.p = {X[3], X[7], X[11]};
  const double m00 = X[0], m01 = X[1], m02 = X[2], m10 = X[4], m11 = X[5], m12 = X[6], m20 = X[8], m21 = X[9],
               m22 = X[10];
  const double tr = m00 + m11 + m22;
  double x, y, z, w;
  if (tr > 0) {
    const double s = std::sqrt(tr + 1.0) * 2;
    w = 0.25 * s, x = (m21 - m12) / s, y = (m02 - m20) / s, z = (m10 - m01) / s;
  } else if (m00 > m11 && m00 > m22) {
    const double s = std::sqrt(1.0 + m00 - m11 - m22) * 2;
    w = (m21 - m12) / s, x = 0.25 * s, y = (m01 + m10) / s, z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const double s = std::sqrt(1.0 + m11 - m00 - m22) * 2;
    w = (m02 - m20) / s, x = (m01 + m10) / s, y = 0.25 * s, z = (m12 + m21) / s;
  } else {
    const double s = std::sqrt(1.0 + m22 - m00 - m11) * 2;
    w = (m10 - m01) / s, x = (m02 + m20) / s, y = (m12 + m21) / s, z = 0.25 * s;
  }
  const double norm = std::sqrt(x * x + y * y + z * z + w * w);
  pose.q = {x / norm, y / norm, z / norm, w / norm};
  return pose;
}

std::array<double, 16> ComposeWithInverse(const double* A, const double* C) {
  // inv(C) = [R^T, -R^T t]; out = A inv(C).
  double inv[16] = {0};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) inv[4 * r + c] = C[4 * c + r];
    inv[4 * r + 3] = -(C[r] * C[3] + C[4 + r] * C[7] + C[8 + r] * C[11]);
  }
  inv[15] = 1;
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += A[4 * r + k] * inv[4 * k + c];
      out[static_cast<size_t>(4 * r + c)] = s;
    }
  }
  return out;
}

std::array<double, 4> QuaternionFromXTo(const std::array<double, 3>& d) {
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(n > 0)) return {0, 0, 0, 1};
  const double ux = d[0] / n, uy = d[1] / n, uz = d[2] / n;
  // Rotation from (1,0,0) to u: axis (1,0,0) x u = (0, -uz, uy), half-angle form.
  const double w = 1.0 + ux;
  if (w < 1e-9) return {0, 0, 1, 0};  // u = -x: half a turn about z
  const double qx = 0, qy = -uz, qz = uy;
  const double m = std::sqrt(qx * qx + qy * qy + qz * qz + w * w);
  return {qx / m, qy / m, qz / m, w / m};
}

}  // namespace femservo::viewer
