#pragma once
/// @file
/// Writers of node positions and displacements: CSV and legacy VTK
/// unstructured grid (opens in ParaView and Gmsh).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// A named per-node vector field (3 x N) written with the points.
struct NodeField {
  std::string name;
  Eigen::Matrix3Xd values;
};

/// CSV with header "node,x,y,z,ux,uy,uz": current positions x (3 x N, m)
/// and displacements x - rest. Throws std::runtime_error if the file cannot
/// be written, std::invalid_argument on size mismatch.
void WriteNodeCsv(const std::string& path, const TetMesh& mesh, const Eigen::Matrix3Xd& x);

/// Legacy ASCII VTK (version 3.0) unstructured grid of the tets at positions
/// x, with point data "displacement" (x - rest) and the extra fields.
/// Throws as WriteNodeCsv.
void WriteVtk(const std::string& path, const TetMesh& mesh, const Eigen::Matrix3Xd& x,
              const std::vector<NodeField>& extra = {});

}  // namespace femservo::fem
