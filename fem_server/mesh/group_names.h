#pragma once
/// @file
/// Names of the node groups of TetMesh::node_groups that the FEM core and the
/// controller look for (the paper's partition f, m, c of the nodes; every
/// other node is "other", o). The reference objects in fem_server/objects
/// define them as Gmsh physical groups.

namespace femservo::fem {

/// Nodes fixed in space (paper: static points c, removed from the system).
inline constexpr char kStaticGroup[] = "static";
/// Nodes rigidly attached to the gripper (paper: manipulated points m).
inline constexpr char kManipulatedGroup[] = "manipulated";
/// Nodes whose positions the controller drives (paper: feature points f).
inline constexpr char kFeatureGroup[] = "feature";

}  // namespace femservo::fem
