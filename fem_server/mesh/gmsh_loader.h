#pragma once
/// @file
/// Loading Gmsh .msh files into a TetMesh (through libgmsh).

#include <string>
#include <vector>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// How LoadGmsh reads and checks a file.
struct MeshLoadOptions {
  /// Length of one file unit in metres: 1 for a file in metres (the
  /// default), 1e-3 for a file in millimetres. Must be finite and > 0.
  double length_unit_m = 1.0;
  /// Groups that must exist and be non-empty (e.g. {"manipulated"}).
  std::vector<std::string> required_groups;
  /// See MeshValidationOptions::min_tet_quality; in [0, 1).
  double min_tet_quality = 1e-6;
  /// gmsh's General.Verbosity; 0 prints nothing.
  int gmsh_verbosity = 0;

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void Validate() const;
};

/// Loads a Gmsh mesh file, format 2.2 or 4.1, ASCII or binary.
///
/// - Volume elements must all be 4-node tetrahedra (Gmsh type 4); elements of
///   lower dimension (points, lines, triangles) only define groups.
/// - Nodes are numbered 0..N-1 in increasing order of their file tags, so a
///   file with tags 1..N has node index = tag - 1; tets come in the order
///   gmsh returns them (the file order within each volume entity).
/// - Every physical group, of any dimension, becomes the node group of the
///   same name (the nodes of its elements); groups with the same name in
///   several dimensions are merged. An unnamed group is called
///   "physical_<dim>_<tag>".
/// - Coordinates are multiplied by options.length_unit_m; the result is in
///   the rest frame M of the file, metres.
/// - A tet with negative orientation is reordered (its last two nodes
///   swapped); then the mesh goes through ValidateMesh (with
///   options.required_groups and the default exclusive groups), naming nodes
///   and elements by their file tags.
///
/// Throws std::invalid_argument for bad options; MeshFileError if the file
/// is missing, unreadable, rejected by gmsh (e.g. an element refers to a
/// node that does not exist: the message quotes gmsh's, with the node tag),
/// has no tetrahedra or has other volume elements (the message names the
/// element tag and its type); MeshValidationError if ValidateMesh rejects it.
/// Thread-safe (serialised through GmshSession).
TetMesh LoadGmsh(const std::string& path, const MeshLoadOptions& options = {});

/// Rewrites the mesh file `input_path` as `output_path` in MSH format
/// `version` (2.2 or 4.1), binary or ASCII, through gmsh (elements that
/// belong to no physical group are dropped if the file has physical
/// groups, as gmsh does). For tests and for users of old tools.
/// Throws std::invalid_argument for another version, MeshFileError if gmsh
/// cannot read or write the files.
void ConvertGmshFile(const std::string& input_path, const std::string& output_path, double version,
                     bool binary);

}  // namespace femservo::fem
