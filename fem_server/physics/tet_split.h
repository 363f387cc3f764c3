#pragma once
/// @file
/// A split of the tetrahedra for the two-core element pass: two groups that
/// share no node (so their scatters into the K blocks and nodal forces never
/// meet), and the tets between them, done after both.

#include <array>
#include <vector>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// groups[0] and groups[1] touch disjoint node sets; groups[2] holds the
/// remaining tets (a layer around the cut). Every tet is in exactly one.
struct TetSplit {
  std::array<std::vector<int>, 3> groups;
};

/// Cuts the mesh by a plane normal to the longest side of its bounding box
/// (tet centroids; `fraction` of them below), then moves every tet touching a
/// node used on both sides to groups[2].
TetSplit SplitTets(const TetMesh& mesh, double fraction = 0.47);

}  // namespace femservo::fem
