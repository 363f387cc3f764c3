#pragma once
/// @file
/// Checks that a TetMesh is a valid linear tetrahedral FEM mesh.

#include <cstddef>
#include <string>
#include <vector>

#include "fem_server/mesh/group_names.h"
#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// What ValidateMesh checks beyond the always-on checks, and how it names
/// things in its messages.
struct MeshValidationOptions {
  /// Named in every message: the file path, or "TetMesh" when empty.
  std::string source;
  /// File tag of each node (size num_nodes) and of each tet (size num_tets),
  /// used in messages. When empty, node i and tet e are named i + 1 and
  /// e + 1 with their 0-based index in parentheses.
  std::vector<std::size_t> node_tags;
  std::vector<std::size_t> tet_tags;
  /// A tet with |TetQuality| below this (scale-free: 1 for a regular tet) is
  /// degenerate. Must be in [0, 1).
  double min_tet_quality = 1e-6;
  /// Check that the boundary surface is closed and manifold.
  bool check_surface = true;
  /// Groups that must exist and hold at least one node.
  std::vector<std::string> required_groups;
  /// Groups that must not share a node (a node both static and manipulated
  /// would be both fixed and moved by the gripper). Groups not present are
  /// skipped.
  std::vector<std::string> exclusive_groups = {kStaticGroup, kManipulatedGroup};
};

/// Throws MeshValidationError (its defect() says which check failed) at the
/// first problem found, in this order:
/// - no tets (kNoTetrahedra); a node index outside [0, num_nodes)
///   (kBadNodeIndex); a NaN or infinite coordinate (kNonFiniteNode);
/// - a tet using one node twice (kDuplicateNode); |TetQuality| below
///   min_tet_quality (kDegenerateTet); negative volume (kInvertedTet; the
///   loaders reorder such input, a mesh built in memory must be stored
///   positive);
/// - a node in no tet (kUnusedNode);
/// - a triangle that is a face of three or more tets (kOversharedFace); with
///   check_surface, a boundary edge used by one boundary triangle
///   (kOpenSurface) or by more than two, or a boundary vertex whose triangles
///   do not form one fan (kNonManifoldSurface);
/// - a group index out of range, or a group not sorted and unique
///   (kBadGroup); a node in two exclusive_groups (kOverlappingGroups); a
///   required group missing or empty (kEmptyGroup).
/// The message names options.source, the element or node number (file tags
/// when given, see MeshValidationOptions) and what is wrong.
/// Throws std::invalid_argument if the options are inconsistent (tag vectors
/// of the wrong size, min_tet_quality outside [0, 1)).
void ValidateMesh(const TetMesh& mesh, const MeshValidationOptions& options = {});

}  // namespace femservo::fem
