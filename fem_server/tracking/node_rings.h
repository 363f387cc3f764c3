#pragma once
/// @file
/// The one-ring of each surface node: the boundary triangles it belongs to.

#include <vector>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// CSR lists: the triangles (columns of surface.triangles) of node i are
/// triangles[start[i]] .. triangles[start[i + 1] - 1], in increasing order.
struct NodeRings {
  std::vector<int> start;
  std::vector<int> triangles;
};

/// Rings of every node of a mesh of `num_nodes` nodes (interior nodes get
/// empty rings). Precondition: the surface's indices are in [0, num_nodes).
NodeRings BuildNodeRings(int num_nodes, const SurfaceMesh& surface);

}  // namespace femservo::fem
