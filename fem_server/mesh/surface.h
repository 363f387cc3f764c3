#pragma once
/// @file
/// The boundary surface of a tetrahedral mesh, and its normals and volume.
///
/// Frames and units: positions `p_MN` are 3 x num_nodes node positions in one
/// frame (the rest frame M, or the current deformed positions in the same
/// frame), metres; normals are unit vectors in that frame.

#include <Eigen/Core>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// The boundary of `mesh`: every face that belongs to exactly one tet, as a
/// triangle ordered counter-clockwise seen from outside (its normal
/// (b - a) x (c - a) points out of the tet it bounds). The orientation is
/// taken from each tet's geometry, so it is outward even for a tet stored
/// inverted. Triangles come in the order of their tets (then of the tet's
/// faces), so the result is deterministic.
///
/// Faces shared by more than two tets are not boundary faces and are
/// dropped here; ValidateMesh reports them.
/// Preconditions: node indices in range (ValidateMesh); throws
/// MeshValidationError (kBadNodeIndex) if not.
SurfaceMesh ExtractSurface(const TetMesh& mesh);

/// Unit outward normal of each triangle of `surface` at positions `p_MN`
/// (3 x T). A triangle of zero area gets a zero normal.
/// Throws std::invalid_argument if an index of `surface` is not a column of
/// `p_MN`.
Eigen::Matrix3Xd FaceNormals(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN,
                             const SurfaceMesh& surface);

/// Unit outward normal at each node (3 x num_nodes, the columns of `p_MN`):
/// the area-weighted mean of the normals of its triangles, normalised. Nodes
/// not on the surface get a zero column.
/// Throws std::invalid_argument like FaceNormals.
Eigen::Matrix3Xd VertexNormals(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN,
                               const SurfaceMesh& surface);

/// Volume enclosed by a closed, outward-oriented surface (divergence theorem:
/// sum over triangles of a . (b x c) / 6), m^3. Equals the sum of the tet
/// volumes for the boundary of a valid mesh; negative if inward-oriented.
/// Throws std::invalid_argument like FaceNormals.
double SurfaceSignedVolume(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN,
                           const SurfaceMesh& surface);

}  // namespace femservo::fem
