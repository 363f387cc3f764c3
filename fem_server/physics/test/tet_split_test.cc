#include "fem_server/physics/tet_split.h"

#include <gtest/gtest.h>

#include "fem_server/physics/box_mesh.h"

namespace femservo::fem {
namespace {

TEST(TetSplit, GroupsShareNoNodeAndCoverEveryTet) {
  const TetMesh mesh = MakeBoxMesh({4, 5, 14}, Eigen::Vector3d(0.04, 0.05, 0.14));
  const TetSplit split = SplitTets(mesh);
  std::vector<int> seen(mesh.num_tets(), 0), node_group(mesh.num_nodes(), -1);
  for (int g = 0; g < 3; ++g) {
    for (int t : split.groups[g]) {
      ++seen[t];
      if (g == 2) continue;
      for (int a = 0; a < 4; ++a) {
        int& owner = node_group[mesh.tets(a, t)];
        EXPECT_TRUE(owner == -1 || owner == g) << "node " << mesh.tets(a, t) << " in groups " << owner << " and " << g;
        owner = g;
      }
    }
  }
  for (int t = 0; t < mesh.num_tets(); ++t) EXPECT_EQ(seen[t], 1) << "tet " << t;
  // Both sides get real work, the layer between them is thin.
  EXPECT_GT(split.groups[0].size(), mesh.num_tets() / 3u);
  EXPECT_GT(split.groups[1].size(), mesh.num_tets() / 3u);
  EXPECT_LT(split.groups[2].size(), mesh.num_tets() / 4u);
}

}  // namespace
}  // namespace femservo::fem
