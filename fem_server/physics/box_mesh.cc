#include "fem_server/physics/box_mesh.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace femservo::fem {

TetMesh MakeBoxMesh(const std::array<int, 3>& cells, const Eigen::Vector3d& size,
                    const Eigen::Vector3d& origin) {
  for (int a = 0; a < 3; ++a) {
    if (cells[a] < 1 || !(size[a] > 0.0)) {
      std::ostringstream os;
      os << "MakeBoxMesh: axis " << a << " has " << cells[a] << " cells and size " << size[a]
         << " m (need >= 1 cell and size > 0)";
      throw std::invalid_argument(os.str());
    }
  }
  const int nx = cells[0] + 1, ny = cells[1] + 1, nz = cells[2] + 1;
  TetMesh mesh;
  mesh.nodes.resize(3, nx * ny * nz);
  auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        mesh.nodes.col(id(i, j, k)) =
            origin + Eigen::Vector3d(size.x() * i / cells[0], size.y() * j / cells[1],
                                     size.z() * k / cells[2]);
      }
    }
  }
  // Kuhn split: one tet per permutation of the axes, walking from corner 0 to
  // corner 7 along the edges in that order. Identical in every cell, hence
  // conforming.
  static const int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  mesh.tets.resize(4, 6 * cells[0] * cells[1] * cells[2]);
  int t = 0;
  for (int k = 0; k < cells[2]; ++k) {
    for (int j = 0; j < cells[1]; ++j) {
      for (int i = 0; i < cells[0]; ++i) {
        for (const auto& p : kPerm) {
          int c[3] = {i, j, k};
          Eigen::Vector4i tet;
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          const Eigen::Vector3d e1 = mesh.nodes.col(tet[1]) - mesh.nodes.col(tet[0]);
          const Eigen::Vector3d e2 = mesh.nodes.col(tet[2]) - mesh.nodes.col(tet[0]);
          const Eigen::Vector3d e3 = mesh.nodes.col(tet[3]) - mesh.nodes.col(tet[0]);
          if (e1.dot(e2.cross(e3)) < 0.0) std::swap(tet[2], tet[3]);
          mesh.tets.col(t++) = tet;
        }
      }
    }
  }
  auto& g = mesh.node_groups;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const int n = id(i, j, k);
        g["all"].push_back(n);
        if (i == 0) g["x_min"].push_back(n);
        if (i == nx - 1) g["x_max"].push_back(n);
        if (j == 0) g["y_min"].push_back(n);
        if (j == ny - 1) g["y_max"].push_back(n);
        if (k == 0) g["z_min"].push_back(n);
        if (k == nz - 1) g["z_max"].push_back(n);
      }
    }
  }
  return mesh;
}

}  // namespace femservo::fem
