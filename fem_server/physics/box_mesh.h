#pragma once
/// @file
/// Structured tetrahedral mesh of a box, for tests and benchmarks (the real
/// objects come from Gmsh files through femservo::fem::LoadGmsh).

#include <array>

#include <Eigen/Core>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// Meshes the box [origin, origin + size] (mesh rest frame M, m) with
/// cells[0] x cells[1] x cells[2] hexahedral cells, each split into 6
/// positively oriented tetrahedra around the cell diagonal (Kuhn split, so the
/// mesh is conforming). Nodes are numbered x fastest, then y, then z:
/// (cells[0] + 1) (cells[1] + 1) (cells[2] + 1) nodes.
///
/// Node groups: "x_min", "x_max", "y_min", "y_max", "z_min", "z_max" (the
/// nodes of each face) and "all".
///
/// Throws std::invalid_argument if a cell count is < 1 or a size is not > 0.
TetMesh MakeBoxMesh(const std::array<int, 3>& cells, const Eigen::Vector3d& size,
                    const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

}  // namespace femservo::fem
