#pragma once
/// @file
/// Internal to femservo::fem_mesh: turns the current gmsh model into a
/// TetMesh. Shared by LoadGmsh and MeshFromSurface.

#include <cstddef>
#include <string>
#include <vector>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem::internal {

/// A mesh read from gmsh, with the gmsh tags of its nodes and tets (for
/// messages that name them as in the file).
struct GmshMeshRead {
  TetMesh mesh;
  std::vector<std::size_t> node_tags;  // gmsh tag of each node
  std::vector<std::size_t> tet_tags;   // gmsh tag of each tet
};

/// Reads the nodes, the 4-node tetrahedra and the physical groups of the
/// current gmsh model, as documented for LoadGmsh (tag order, group names,
/// inverted tets reordered), scaling coordinates by `length_unit_m`. With
/// `drop_unused_nodes`, nodes used by no tet are removed (and from the
/// groups); otherwise they stay, for ValidateMesh to report.
/// Precondition: called inside a GmshSession, with a model holding a mesh.
/// Throws MeshFileError, naming `source`, if there is no tet, another volume
/// element type, or a reference gmsh did not resolve.
GmshMeshRead ReadGmshModel(const std::string& source, double length_unit_m, bool drop_unused_nodes);

}  // namespace femservo::fem::internal
