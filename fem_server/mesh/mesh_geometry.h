#pragma once
/// @file
/// Volumes and shape measures of linear tetrahedra.
///
/// Frames and units: positions in any one frame (normally the mesh rest frame
/// M), metres; volumes in m^3.

#include <Eigen/Core>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// Signed volume of tet (a, b, c, d): (b - a) . ((c - a) x (d - a)) / 6, m^3.
/// Positive for the orientation TetMesh stores.
double TetSignedVolume(const Eigen::Ref<const Eigen::Vector3d>& p_a,
                       const Eigen::Ref<const Eigen::Vector3d>& p_b,
                       const Eigen::Ref<const Eigen::Vector3d>& p_c,
                       const Eigen::Ref<const Eigen::Vector3d>& p_d);

/// Signed volume of tet `e` of `mesh` at positions `p_MN` (3 x num_nodes), m^3.
/// Preconditions: 0 <= e < num_tets, node indices of tet e valid, p_MN has
/// num_nodes columns (not checked: this is used in loops).
double TetSignedVolume(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN, const TetMesh& mesh, int e);

/// Scale-free size of a tet: 6 sqrt(2) V / l_rms^3, with V the signed volume
/// and l_rms the root mean square of its six edge lengths. It is 1 for a
/// regular tet, 0 for a flat one and negative for an inverted one; a zero
/// edge length gives 0. ValidateMesh calls a tet degenerate when
/// |quality| < MeshValidationOptions::min_tet_quality.
double TetQuality(const Eigen::Ref<const Eigen::Vector3d>& p_a,
                  const Eigen::Ref<const Eigen::Vector3d>& p_b,
                  const Eigen::Ref<const Eigen::Vector3d>& p_c,
                  const Eigen::Ref<const Eigen::Vector3d>& p_d);

/// Sum of the signed volumes of all tets of `mesh` at its rest positions, m^3.
/// Precondition: valid node indices (ValidateMesh).
double MeshVolume(const TetMesh& mesh);

}  // namespace femservo::fem
