#pragma once
/// @file
/// The constant part of the FEM model (Pinocchio-style Model/Data split): rest
/// mesh, material, partition f/m/c/o, per-element rest data, masses, the fixed
/// 3x3-block sparsity pattern with the scatter slots of every element, and the
/// symbolic analysis of the free block A_free = [[A_ff, A_fo], [A_of, A_oo]]
/// (eq. 20) shared by every numeric factorisation.

#include <vector>

#include <Eigen/Core>

#include "fem_server/mesh/tet_mesh.h"
#include "fem_server/physics/fem_params.h"
#include "fem_server/physics/supernodal_symbolic.h"
#include "fem_server/physics/tet_element.h"
#include "fem_server/physics/tet_split.h"

namespace femservo::fem {

/// Kind of a node in the paper's partition (eq. 8).
enum class NodeKind : char { kFeature, kManipulated, kFixed, kOther };

/// Immutable FEM model. Frames: rest positions in the mesh frame M (m); the
/// simulated state (FemData) lives in the world frame W, in which gravity is
/// given. Free nodes (f and o) are numbered 0..num_free_nodes()-1 in the fill-
/// reducing order of the factorisation; free DOF = 3 free index + axis.
class FemModel {
 public:
  /// Builds the model. Throws std::invalid_argument on bad parameters
  /// (FemParams::Validate), a bad partition (NodePartition::Validate), node
  /// indices out of range in the tets, or a tet with non-positive rest volume
  /// (the message names the tet).
  FemModel(TetMesh mesh, const FemParams& params, NodePartition partition,
           Ordering ordering = Ordering::kAuto);

  const TetMesh& mesh() const { return mesh_; }
  const FemParams& params() const { return params_; }
  const NodePartition& partition() const { return partition_; }
  /// (lambda, mu), Pa.
  const Eigen::Vector2d& lame() const { return lame_; }
  int num_nodes() const { return mesh_.num_nodes(); }
  int num_tets() const { return mesh_.num_tets(); }
  int num_free_nodes() const { return static_cast<int>(free_nodes_.size()); }
  int num_free_dofs() const { return 3 * num_free_nodes(); }
  int num_features() const { return static_cast<int>(partition_.feature.size()); }
  int num_manipulated() const { return static_cast<int>(partition_.manipulated.size()); }

  NodeKind node_kind(int node) const { return kind_[node]; }
  /// Free index of a mesh node, -1 for m and c nodes.
  int free_index(int node) const { return free_index_[node]; }
  /// Mesh node of a free index.
  int free_node(int free) const { return free_nodes_[free]; }
  /// Free index of the k-th feature node (order of partition().feature).
  int feature_free_index(int k) const { return feature_free_[k]; }
  /// Index in partition().manipulated of a node, -1 if not manipulated.
  int manipulated_index(int node) const { return manip_index_[node]; }

  const TetRest& tet_rest(int t) const { return rest_[t]; }
  /// The rest data of every tet packed for the element kernels
  /// (tet_kernels::kPackedRest doubles per tet).
  const double* packed_rest() const { return packed_rest_.data(); }
  /// The tets split for the two-core element pass.
  const TetSplit& tet_split() const { return tet_split_; }
  /// 0, 1, ..., num_tets() - 1 (the one-thread element pass order).
  const std::vector<int>& tet_order() const { return tet_order_; }
  /// Lumped (row-sum) mass of a node, kg; also the gravity load / g.
  double lumped_mass(int node) const { return lumped_mass_[node]; }
  double total_mass() const { return total_mass_; }

  // The full symmetric block pattern over all nodes (both triangles): block
  // row i holds the slots row_ptr(i) .. row_ptr(i+1)-1 with sorted columns.
  int num_blocks() const { return static_cast<int>(col_.size()); }
  int row_ptr(int i) const { return row_ptr_[i]; }
  int block_col(int slot) const { return col_[slot]; }
  int diag_slot(int i) const { return diag_slot_[i]; }
  /// Slot of block (a, b) of tet t, a, b in 0..3 (row a, column b).
  const int& tet_slot(int t, int a, int b) const { return tet_slots_[16 * t + 4 * a + b]; }
  /// Mass block of a slot is mass_coefficient(slot) * I3 (kg).
  double mass_coefficient(int slot) const { return mass_coef_[slot]; }

  /// Symbolic analysis of the free block (nodes in free-index order).
  const SupernodalSymbolic& symbolic() const { return symbolic_; }
  /// One flag per supernode of symbolic(): on the path from a feature
  /// node's supernode to the root. The backward solve over these alone
  /// gives the solution's feature rows (SupernodalFactor::Solve).
  const std::vector<char>& feature_paths() const { return feature_paths_; }
  /// The same from the free nodes coupled to a manipulated one (coupling()):
  /// outside these, A_um J (eq. 24) is zero and so is its forward solve.
  const std::vector<char>& coupling_paths() const { return coupling_paths_; }

  /// One free-free block of supernode s's columns: A block of `slot` goes at
  /// `offset` of the front; `node` >= 0 for a diagonal block (for K_ext).
  struct FrontEntry {
    int slot;
    int offset;
    int node;
  };
  const FrontEntry* front_begin(int s) const { return front_entries_.data() + front_ptr_[s]; }
  const FrontEntry* front_end(int s) const { return front_entries_.data() + front_ptr_[s + 1]; }

  /// A block coupling a free row node to a manipulated column node (A_free,m).
  struct CouplingEntry {
    int slot;
    int free_dof;  // 3 * free index of the row node
    int manip;     // index in partition().manipulated
  };
  const std::vector<CouplingEntry>& coupling() const { return coupling_; }

 private:
  TetMesh mesh_;
  FemParams params_;
  NodePartition partition_;
  Eigen::Vector2d lame_;
  std::vector<NodeKind> kind_;
  std::vector<int> free_index_, free_nodes_, feature_free_, manip_index_;
  std::vector<TetRest> rest_;
  std::vector<double> packed_rest_;
  TetSplit tet_split_;
  std::vector<int> tet_order_;
  std::vector<double> lumped_mass_;
  double total_mass_ = 0.0;
  std::vector<int> row_ptr_, col_, diag_slot_, tet_slots_;
  std::vector<double> mass_coef_;
  SupernodalSymbolic symbolic_;
  std::vector<char> feature_paths_, coupling_paths_;
  std::vector<int> front_ptr_;
  std::vector<FrontEntry> front_entries_;
  std::vector<CouplingEntry> coupling_;
};

}  // namespace femservo::fem
