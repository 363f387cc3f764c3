#include "fem_server/physics/tet_split.h"

#include <algorithm>
#include <numeric>

namespace femservo::fem {

TetSplit SplitTets(const TetMesh& mesh, double fraction) {
  const int ne = mesh.num_tets();
  TetSplit split;
  if (ne == 0) return split;
  int axis = 0;
  (mesh.nodes.rowwise().maxCoeff() - mesh.nodes.rowwise().minCoeff()).maxCoeff(&axis);
  std::vector<double> key(ne, 0.0);
  for (int t = 0; t < ne; ++t) {
    for (int a = 0; a < 4; ++a) key[t] += mesh.nodes(axis, mesh.tets(a, t));
  }
  std::vector<int> order(ne);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  const int cut = static_cast<int>(fraction * ne);
  std::vector<char> side(ne, 0), used(mesh.num_nodes(), 0);
  for (int k = 0; k < ne; ++k) {
    const int t = order[k];
    side[t] = k < cut ? 1 : 2;
    for (int a = 0; a < 4; ++a) used[mesh.tets(a, t)] |= side[t];
  }
  for (int t = 0; t < ne; ++t) {
    bool shared = false;
    for (int a = 0; a < 4; ++a) shared = shared || used[mesh.tets(a, t)] == 3;
    split.groups[shared ? 2 : side[t] - 1].push_back(t);
  }
  return split;
}

}  // namespace femservo::fem
