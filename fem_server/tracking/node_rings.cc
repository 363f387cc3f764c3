#include "fem_server/tracking/node_rings.h"

namespace femservo::fem {

NodeRings BuildNodeRings(int num_nodes, const SurfaceMesh& surface) {
  NodeRings rings;
  const int num_triangles = static_cast<int>(surface.triangles.cols());
  rings.start.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (int t = 0; t < num_triangles; ++t) {
    for (int k = 0; k < 3; ++k) ++rings.start[static_cast<size_t>(surface.triangles(k, t)) + 1];
  }
  for (int i = 0; i < num_nodes; ++i) rings.start[i + 1] += rings.start[i];
  rings.triangles.resize(static_cast<size_t>(rings.start[static_cast<size_t>(num_nodes)]));
  std::vector<int> fill(rings.start.begin(), rings.start.end() - 1);
  for (int t = 0; t < num_triangles; ++t) {
    for (int k = 0; k < 3; ++k) rings.triangles[static_cast<size_t>(fill[surface.triangles(k, t)]++)] = t;
  }
  return rings;
}

}  // namespace femservo::fem
