#pragma once
/// @file
/// The volumetric mesh of an object: the contract between the mesh loaders,
/// the FEM core, the tracker and the renderers.
///
/// Frames and units: node positions are in the mesh rest frame M, metres.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace femservo::fem {

/// Linear tetrahedral mesh with named node groups.
///
/// Tetrahedra are stored with positive orientation: for tet (a, b, c, d),
/// (x_b - x_a) . ((x_c - x_a) x (x_d - x_a)) > 0. Loaders reorder inverted
/// input elements and reject degenerate ones.
struct TetMesh {
  /// 3 x N node positions in M, m.
  Eigen::Matrix3Xd nodes;
  /// 4 x E node indices (0-based) of each tetrahedron.
  Eigen::Matrix4Xi tets;
  /// Named node sets, e.g. "static", "manipulated", "feature" (Gmsh physical
  /// groups of any dimension are turned into the set of their nodes).
  /// Indices are 0-based, sorted, unique.
  std::map<std::string, std::vector<int>> node_groups;

  int num_nodes() const { return static_cast<int>(nodes.cols()); }
  int num_tets() const { return static_cast<int>(tets.cols()); }
};

/// Boundary surface of a tetrahedral mesh: triangles of faces that belong to
/// exactly one tetrahedron, oriented with outward normals (counter-clockwise
/// seen from outside). Vertices index the TetMesh nodes.
struct SurfaceMesh {
  /// 3 x T node indices of each boundary triangle.
  Eigen::Matrix3Xi triangles;
  /// Sorted unique node indices on the surface.
  std::vector<int> surface_nodes;
};

}  // namespace femservo::fem
