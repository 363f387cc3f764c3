#pragma once
/// @file
/// Small in-memory meshes for the mesh tests.

#include <utility>

#include "fem_server/mesh/mesh_geometry.h"
#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem::test {

/// The box [0, size]^3 (m) cut into n^3 cubes, each split into the 6 Kuhn
/// tetrahedra (conforming), stored positively oriented. (n + 1)^3 nodes,
/// 6 n^3 tets, node (i, j, k) has index i + (n + 1) (j + (n + 1) k).
inline TetMesh KuhnCube(int n, double size = 1.0) {
  TetMesh mesh;
  const int m = n + 1;
  mesh.nodes.resize(3, m * m * m);
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i < m; ++i) {
        mesh.nodes.col(i + m * (j + m * k)) << size * i / n, size * j / n, size * k / n;
      }
    }
  }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const int stride[3] = {1, m, m * m};
  mesh.tets.resize(4, 6 * n * n * n);
  int e = 0;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        for (const auto& p : perms) {
          int v = i + m * (j + m * k);
          mesh.tets(0, e) = v;
          for (int a = 0; a < 3; ++a) {
            v += stride[p[a]];
            mesh.tets(a + 1, e) = v;
          }
          if (TetSignedVolume(mesh.nodes, mesh, e) < 0) std::swap(mesh.tets(2, e), mesh.tets(3, e));
          ++e;
        }
      }
    }
  }
  return mesh;
}

/// One tet on the unit corner: nodes 0, x, y, z; volume 1/6.
inline TetMesh UnitTet() {
  TetMesh mesh;
  mesh.nodes.resize(3, 4);
  mesh.nodes << 0, 1, 0, 0,
                0, 0, 1, 0,
                0, 0, 0, 1;
  mesh.tets.resize(4, 1);
  mesh.tets << 0, 1, 2, 3;
  return mesh;
}

}  // namespace femservo::fem::test
