#pragma once
/// @file
/// Selecting mesh nodes by region, to build node groups ("static",
/// "manipulated", "feature") for a mesh that has none, from configuration.
///
/// Frames and units: every point, box and plane is in the mesh rest frame M,
/// metres (the frame of TetMesh::nodes). Results are 0-based node indices,
/// sorted and unique, as TetMesh::node_groups holds them.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fem_server/mesh/tet_mesh.h"

namespace femservo::fem {

/// One selection rule, as read from configuration (a plain struct; reading
/// YAML into it is the config code's job). Only the fields of `kind` are
/// used.
struct NodeSelection {
  enum class Kind {
    kBox,      ///< nodes with box_min <= p <= box_max (component-wise)
    kPlane,    ///< nodes with |n . (p - plane_point)| <= plane_tolerance
    kNearest,  ///< for each of `points`, the nearest node
    kIds,      ///< the nodes `ids`
  };
  Kind kind = Kind::kIds;
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();        ///< m, in M
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();        ///< m, in M
  Eigen::Vector3d plane_point = Eigen::Vector3d::Zero();    ///< m, in M
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();  ///< any length > 0
  double plane_tolerance = 1e-6;                            ///< m, >= 0
  Eigen::Matrix3Xd points;                                  ///< 3 x P query points, m, in M
  /// 0-based node indices (for a Gmsh file with tags 1..N: tag - 1).
  std::vector<int> ids;
  /// Keep only nodes of the boundary surface (for kNearest: search among
  /// them only), e.g. for feature points that must be visible markers.
  bool surface_only = false;

  /// Throws std::invalid_argument naming the field if the rule is nonsense
  /// (box_min > box_max, zero normal, negative tolerance, no points).
  void Validate() const;
};

/// A named group built as the union of the nodes of its rules.
struct NodeGroupSpec {
  std::string name;
  std::vector<NodeSelection> selections;
};

/// Nodes of `mesh` within the closed box [box_min, box_max] (m, in M).
/// Throws std::invalid_argument if box_min > box_max in some component.
std::vector<int> SelectNodesInBox(const TetMesh& mesh,
                                  const Eigen::Ref<const Eigen::Vector3d>& box_min,
                                  const Eigen::Ref<const Eigen::Vector3d>& box_max);

/// Nodes whose signed distance to the plane through `point` with normal
/// `normal` (normalised here) is within [-tolerance, tolerance], m.
/// Throws std::invalid_argument if normal is zero or tolerance < 0.
std::vector<int> SelectNodesOnPlane(const TetMesh& mesh,
                                    const Eigen::Ref<const Eigen::Vector3d>& point,
                                    const Eigen::Ref<const Eigen::Vector3d>& normal,
                                    double tolerance);

/// For each column of `points` (3 x P, m, in M) the nearest node among
/// `candidates` (all nodes when empty); ties go to the lowest index. Several
/// points may share a node: the result is sorted and unique.
/// Throws std::invalid_argument if the mesh has no node, or a candidate index
/// is out of range.
std::vector<int> SelectNearestNodes(const TetMesh& mesh,
                                    const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                                    const std::vector<int>& candidates = {});

/// Applies one rule (validated first).
/// Throws std::invalid_argument for a bad rule or an id out of range.
std::vector<int> SelectNodes(const TetMesh& mesh, const NodeSelection& selection);

/// Builds each group of `specs` as the union of its rules and stores it in
/// mesh->node_groups[name], replacing a group of that name. Run ValidateMesh
/// afterwards to check overlaps and empty groups.
/// Throws std::invalid_argument for an empty name or a bad rule (naming the
/// group and the rule's position).
void AddNodeGroups(const std::vector<NodeGroupSpec>& specs, TetMesh* mesh);

}  // namespace femservo::fem
