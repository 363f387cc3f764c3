#pragma once
/// @file
/// Symbolic analysis of a sparse symmetric positive definite matrix made of
/// 3x3 blocks (one block row/column per mesh node), for the supernodal
/// multifrontal Cholesky of SupernodalFactor. Done once per model: the
/// ordering, elimination tree, supernodes, front row lists and the relative
/// indices of every extend-add are fixed, so each numeric factorisation only
/// runs dense kernels on preallocated memory.

#include <vector>

#include <Eigen/Core>

namespace femservo::fem {

/// Fill-reducing orderings of the node graph.
enum class Ordering {
  /// kAmd below 1,500 nodes, kNestedDissection from there (measured on box
  /// meshes, bench/fem: AMD 6.6 vs ND 7.1 ms at 1,000 nodes; ND 24 vs 29 ms at
  /// 2,000, 119 vs 179 at 5,000, 451 vs 951 at 10,000).
  kAuto,
  kAmd,                ///< approximate minimum degree (Eigen's AMD)
  kNestedDissection,   ///< geometric nested dissection by coordinate bisection
  kNatural,            ///< no reordering (tests)
};

/// Ordering, elimination tree and supernodal structure of a block matrix.
/// Immutable after construction. Node indices in the "new" (factor) order are
/// what the factor, the fronts and the solves use; DOF = 3 node + axis.
class SupernodalSymbolic {
 public:
  /// adjacency[i]: the nodes j != i coupled to node i (symmetric, any order).
  /// coords (3 x n, m) are used by kNestedDissection only. Throws
  /// std::invalid_argument on an out-of-range or asymmetric adjacency.
  SupernodalSymbolic(const std::vector<std::vector<int>>& adjacency, Ordering ordering,
                     const Eigen::Matrix3Xd& coords);

  int num_nodes() const { return static_cast<int>(new_of_old_.size()); }
  int num_dofs() const { return 3 * num_nodes(); }
  /// new_of_old()[old node] = its position in the factor order.
  const std::vector<int>& new_of_old() const { return new_of_old_; }
  int num_supernodes() const { return static_cast<int>(first_node_.size()) - 1; }

  // Per supernode s (0 <= s < num_supernodes, children before parents).
  int first_dof(int s) const { return 3 * first_node_[s]; }
  int num_cols(int s) const { return 3 * (first_node_[s + 1] - first_node_[s]); }
  int num_rows(int s) const { return row_ptr_[s + 1] - row_ptr_[s]; }
  /// Sorted DOF rows of the front: its num_cols columns, then the rows below.
  const int* rows(int s) const { return rows_.data() + row_ptr_[s]; }
  int parent(int s) const { return parent_[s]; }
  /// Children of s in increasing order.
  const int* children_begin(int s) const { return children_.data() + child_ptr_[s]; }
  const int* children_end(int s) const { return children_.data() + child_ptr_[s + 1]; }
  /// For child c: positions of its rows below in its parent's front.
  const int* relative_rows(int c) const { return rel_.data() + rel_ptr_[c]; }
  /// Offset of the num_rows x num_cols column-major panel of L for s.
  long l_offset(int s) const { return l_offset_[s]; }
  long l_size() const { return l_offset_.back(); }
  int max_front() const { return max_front_; }
  int max_below() const { return max_below_; }

  // Two-core schedule. Lanes 0 and 1 are disjoint sets of whole subtrees
  // (none updates the other) with about equal flops; the top lane holds
  // their ancestors. Each lane lists its supernodes in increasing order.
  static constexpr int kTopLane = 2;
  int lane(int s) const { return lane_[s]; }
  const std::vector<int>& lane_supernodes(int lane) const { return lane_supernodes_[lane]; }
  /// True if lanes 0 and 1 are both non-empty.
  bool parallel() const { return !lane_supernodes_[0].empty() && !lane_supernodes_[1].empty(); }
  /// Offset of the num_below x num_below update matrix of s in the update
  /// buffer of update_size() scalars.
  long update_offset(int s) const { return update_offset_[s]; }
  long update_size() const { return update_size_; }
  /// Index of a DOF among the columns of the top lane, -1 outside it.
  int top_index(int dof) const { return top_index_[dof]; }
  int num_top_dofs() const { return num_top_dofs_; }

  /// Where the 3x3 block (row, col) of A (new order, row >= col) goes: its
  /// supernode and the offset of its (0,0) entry in that front (ld = num_rows).
  struct BlockTarget {
    int supernode;
    int offset;
  };
  BlockTarget Target(int row_node, int col_node) const;

  /// Scalar nonzeros of L (supernodal storage, including amalgamation zeros).
  long nnz_l() const;
  /// Floating point operations of one numeric factorisation.
  double factor_flops() const;

 private:
  void SplitLanes();

  std::vector<int> new_of_old_;
  std::vector<int> first_node_;  // size num_supernodes + 1
  std::vector<int> node_to_sn_;
  std::vector<int> row_ptr_, rows_;
  std::vector<int> parent_;
  std::vector<int> child_ptr_, children_;
  std::vector<int> rel_ptr_, rel_;
  std::vector<long> l_offset_;
  int max_front_ = 0;
  int max_below_ = 0;
  std::vector<int> lane_;
  std::vector<int> lane_supernodes_[3];
  std::vector<long> update_offset_;
  long update_size_ = 0;
  std::vector<int> top_index_;
  int num_top_dofs_ = 0;
};

}  // namespace femservo::fem
