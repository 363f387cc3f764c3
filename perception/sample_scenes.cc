#include "perception/sample_scenes.h"

#include <cmath>
#include <stdexcept>

namespace femservo::perception {

SurfaceMesh MakeUvSphere(const Eigen::Vector3d& p_CO, double radius, int n_lat, int n_lon) {
  if (n_lat < 2 || n_lon < 3) throw std::invalid_argument("MakeUvSphere: need n_lat >= 2 and n_lon >= 3");
  SurfaceMesh mesh;
  // Poles are vertices 0 (north, -y) and 1 (south, +y); ring r (1..n_lat-1) has n_lon vertices.
  mesh.vertices_C.push_back((p_CO + Eigen::Vector3d(0, -radius, 0)).cast<float>());
  mesh.vertices_C.push_back((p_CO + Eigen::Vector3d(0, radius, 0)).cast<float>());
  for (int r = 1; r < n_lat; ++r) {
    const double theta = M_PI * r / n_lat;
    for (int s = 0; s < n_lon; ++s) {
      const double phi = 2.0 * M_PI * s / n_lon;
      const Eigen::Vector3d d(std::sin(theta) * std::cos(phi), -std::cos(theta), std::sin(theta) * std::sin(phi));
      mesh.vertices_C.push_back((p_CO + radius * d).cast<float>());
    }
  }
  auto ring = [n_lon](int r, int s) { return 2 + (r - 1) * n_lon + (s % n_lon); };
  for (int s = 0; s < n_lon; ++s) {
    mesh.triangles.emplace_back(0, ring(1, s), ring(1, s + 1));
    mesh.triangles.emplace_back(1, ring(n_lat - 1, s + 1), ring(n_lat - 1, s));
    for (int r = 1; r < n_lat - 1; ++r) {
      mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  }
  // Orient every triangle outwards (the winding above depends on the axes' handedness).
  for (Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices_C[t[0]].cast<double>(), b = mesh.vertices_C[t[1]].cast<double>(),
                          c = mesh.vertices_C[t[2]].cast<double>();
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - p_CO) < 0.0) std::swap(t[1], t[2]);
  }
  return mesh;
}

SurfaceMesh MakeBox(const Eigen::Vector3d& p_CO, const Eigen::Vector3d& half_size, int n) {
  if (n < 1) throw std::invalid_argument("MakeBox: need n >= 1");
  SurfaceMesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      const int base = static_cast<int>(mesh.vertices_C.size());
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          Eigen::Vector3d p = p_CO;
          p[axis] += sign * half_size[axis];
          p[a1] += half_size[a1] * (2.0 * i / n - 1.0);
          p[a2] += half_size[a2] * (2.0 * j / n - 1.0);
          mesh.vertices_C.push_back(p.cast<float>());
        }
      }
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const int v00 = base + i * (n + 1) + j, v10 = v00 + n + 1;
          Eigen::Vector3i t1(v00, v10, v10 + 1), t2(v00, v10 + 1, v00 + 1);
          if (sign < 0) {
            std::swap(t1[1], t1[2]);
            std::swap(t2[1], t2[2]);
          }
          mesh.triangles.push_back(t1);
          mesh.triangles.push_back(t2);
        }
      }
    }
  }
  return mesh;
}

SceneTruth MakeSphereScene(const Eigen::Vector3d& p_CO, double radius, const std::vector<Eigen::Vector3d>& directions_C,
                           const std::vector<int>& ids, double marker_size, int n_lat, int n_lon) {
  if (directions_C.size() != ids.size()) throw std::invalid_argument("MakeSphereScene: one id per direction");
  SceneTruth scene;
  scene.mesh = MakeUvSphere(p_CO, radius, n_lat, n_lon);
  scene.marker_size = marker_size;
  for (size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d n = directions_C[i].normalized();
    scene.markers.push_back({ids[i], p_CO + radius * n, n});
  }
  return scene;
}

}  // namespace femservo::perception
