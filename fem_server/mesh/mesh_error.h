#pragma once
/// @file
/// Exceptions of the mesh library: one flat hierarchy under MeshError.
///
/// Every message names its source (the file path, or "TetMesh" for a mesh
/// built in memory), the element or node concerned by its number as in the
/// file (1-based Gmsh tags; for a mesh built in memory, index + 1 with the
/// 0-based index given too), and what is wrong.

#include <stdexcept>
#include <string>

namespace femservo::fem {

/// Base of all mesh errors; catch this to handle any of them.
class MeshError : public std::runtime_error {
 public:
  explicit MeshError(const std::string& message) : std::runtime_error(message) {}
};

/// A file cannot be read: missing, unreadable, not a mesh gmsh understands,
/// or holding elements this library does not support (anything other than
/// 4-node tetrahedra as volume elements).
class MeshFileError : public MeshError {
 public:
  using MeshError::MeshError;
};

/// Gmsh failed to build a volume mesh from a surface (MeshFromSurface).
class MeshGenerationError : public MeshError {
 public:
  using MeshError::MeshError;
};

/// What ValidateMesh found wrong, so callers and tests can tell the checks
/// apart without parsing the message.
enum class MeshDefect {
  kNoTetrahedra,        ///< the mesh has no volume elements
  kBadNodeIndex,        ///< a tet refers to a node that does not exist
  kNonFiniteNode,       ///< a node coordinate is NaN or infinite
  kDuplicateNode,       ///< a tet uses the same node twice
  kDegenerateTet,       ///< a tet has (relatively) zero volume
  kInvertedTet,         ///< a tet has negative orientation
  kUnusedNode,          ///< a node belongs to no tet
  kOversharedFace,      ///< a triangle is a face of more than two tets
  kNonManifoldSurface,  ///< a boundary edge or vertex is non-manifold
  kOpenSurface,         ///< a boundary edge has a single boundary triangle
  kBadGroup,            ///< a group holds a bad index or is not sorted/unique
  kOverlappingGroups,   ///< a node is in two mutually exclusive groups
  kEmptyGroup,          ///< a requested group is missing or empty
};

/// A mesh that is not a valid linear tetrahedral FEM mesh (ValidateMesh).
class MeshValidationError : public MeshError {
 public:
  MeshValidationError(MeshDefect defect, const std::string& message)
      : MeshError(message), defect_(defect) {}
  MeshDefect defect() const { return defect_; }

 private:
  MeshDefect defect_;
};

}  // namespace femservo::fem
