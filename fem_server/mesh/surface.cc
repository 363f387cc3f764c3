#include "fem_server/mesh/surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "fem_server/mesh/mesh_error.h"
#include "fem_server/mesh/mesh_geometry.h"

namespace femservo::fem {
namespace {

// Faces of a positively oriented tet (0, 1, 2, 3), each counter-clockwise
// seen from outside; face f is opposite local node f.
constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct FaceRef {
  std::array<int, 3> key;  // sorted node indices
  int id;                  // 4 * tet + local face
};

void CheckSurfaceIndices(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN,
                         const SurfaceMesh& surface) {
  for (int t = 0; t < surface.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v = surface.triangles(k, t);
      if (v < 0 || v >= p_MN.cols()) {
        throw std::invalid_argument(
            "surface triangle " + std::to_string(t) + " refers to node index " + std::to_string(v) +
            ", outside the " + std::to_string(p_MN.cols()) + " given positions");
      }
    }
  }
}

}  // namespace

SurfaceMesh ExtractSurface(const TetMesh& mesh) {
  const int num_tets = mesh.num_tets();
  std::vector<FaceRef> faces;
  faces.reserve(4 * static_cast<size_t>(num_tets));
  for (int e = 0; e < num_tets; ++e) {
    for (int k = 0; k < 4; ++k) {
      const int v = mesh.tets(k, e);
      if (v < 0 || v >= mesh.num_nodes()) {
        throw MeshValidationError(MeshDefect::kBadNodeIndex,
                                  "TetMesh: element " + std::to_string(e + 1) + " (index " +
                                      std::to_string(e) + ") refers to node index " +
                                      std::to_string(v) + ", outside [0, " +
                                      std::to_string(mesh.num_nodes()) + ")");
      }
    }
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> key = {mesh.tets(kTetFaces[f][0], e), mesh.tets(kTetFaces[f][1], e),
                                mesh.tets(kTetFaces[f][2], e)};
      std::sort(key.begin(), key.end());
      faces.push_back({key, 4 * e + f});
    }
  }
  std::sort(faces.begin(), faces.end(), [](const FaceRef& x, const FaceRef& y) {
    return x.key != y.key ? x.key < y.key : x.id < y.id;
  });

  std::vector<int> boundary_ids;
  for (size_t i = 0; i < faces.size();) {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i == 1) boundary_ids.push_back(faces[i].id);
    i = j;
  }
  std::sort(boundary_ids.begin(), boundary_ids.end());

  SurfaceMesh surface;
  surface.triangles.resize(3, static_cast<Eigen::Index>(boundary_ids.size()));
  std::vector<int> nodes;
  nodes.reserve(3 * boundary_ids.size());
  for (size_t t = 0; t < boundary_ids.size(); ++t) {
    const int e = boundary_ids[t] / 4;
    const int f = boundary_ids[t] % 4;
    // Orientation from the geometry, so that an inverted tet still yields an
    // outward triangle.
    const bool inverted = TetSignedVolume(mesh.nodes, mesh, e) < 0.0;
    const int a = mesh.tets(kTetFaces[f][0], e);
    const int b = mesh.tets(kTetFaces[f][inverted ? 2 : 1], e);
    const int c = mesh.tets(kTetFaces[f][inverted ? 1 : 2], e);
    surface.triangles.col(static_cast<Eigen::Index>(t)) << a, b, c;
    nodes.insert(nodes.end(), {a, b, c});
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  surface.surface_nodes = std::move(nodes);
  return surface;
}

Eigen::Matrix3Xd FaceNormals(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN,
                             const SurfaceMesh& surface) {
  CheckSurfaceIndices(p_MN, surface);
  Eigen::Matrix3Xd normals(3, surface.triangles.cols());
  for (int t = 0; t < surface.triangles.cols(); ++t) {
    const Eigen::Vector3d p_a = p_MN.col(surface.triangles(0, t));
    const Eigen::Vector3d n =
        (p_MN.col(surface.triangles(1, t)) - p_a).cross(p_MN.col(surface.triangles(2, t)) - p_a);
    const double norm = n.norm();
    normals.col(t) = norm > 0.0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
  }
  return normals;
}

Eigen::Matrix3Xd VertexNormals(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN,
                               const SurfaceMesh& surface) {
  CheckSurfaceIndices(p_MN, surface);
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, p_MN.cols());
  for (int t = 0; t < surface.triangles.cols(); ++t) {
    const Eigen::Vector3d p_a = p_MN.col(surface.triangles(0, t));
    // |(b - a) x (c - a)| is twice the area: the cross product is the
    // area-weighted normal.
    const Eigen::Vector3d n =
        (p_MN.col(surface.triangles(1, t)) - p_a).cross(p_MN.col(surface.triangles(2, t)) - p_a);
    for (int k = 0; k < 3; ++k) normals.col(surface.triangles(k, t)) += n;
  }
  for (int v = 0; v < normals.cols(); ++v) {
    const double norm = normals.col(v).norm();
    if (norm > 0.0) normals.col(v) /= norm;
  }
  return normals;
}

double SurfaceSignedVolume(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN,
                           const SurfaceMesh& surface) {
  CheckSurfaceIndices(p_MN, surface);
  if (surface.triangles.cols() == 0) return 0.0;
  // Any origin gives the same volume for a closed surface; one on the surface
  // keeps the terms small (less cancellation far from the frame origin).
  const Eigen::Vector3d p_o = p_MN.col(surface.triangles(0, 0));
  double volume = 0.0;
  for (int t = 0; t < surface.triangles.cols(); ++t) {
    const Eigen::Vector3d p_a = p_MN.col(surface.triangles(0, t)) - p_o;
    const Eigen::Vector3d p_b = p_MN.col(surface.triangles(1, t)) - p_o;
    const Eigen::Vector3d p_c = p_MN.col(surface.triangles(2, t)) - p_o;
    volume += p_a.dot(p_b.cross(p_c)) / 6.0;
  }
  return volume;
}

}  // namespace femservo::fem
