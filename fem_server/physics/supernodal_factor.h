#pragma once
/// @file
/// Numeric supernodal multifrontal Cholesky A = L L^T on a fixed
/// SupernodalSymbolic structure. All memory (panels of L, the frontal
/// workspaces, the update matrices, solve buffers) is allocated by the
/// constructor; Factorize and Solve allocate nothing.
///
/// With a WorkerThread the two independent lanes of the symbolic's schedule
/// (the subtrees under the top separators) run on two threads, then the top
/// lane on the caller's; without, the same order on one thread.

#include <type_traits>
#include <vector>

#include "fem_server/physics/supernodal_symbolic.h"
#include "fem_server/physics/worker_thread.h"

namespace femservo::fem {

/// The parts of a Solve that may be skipped, each given by one flag per
/// supernode on a set closed under parent (paths to the root; null: none
/// skipped).
struct SolvePruning {
  /// The first sparse_cols columns of B are zero outside the flagged
  /// supernodes' rows: their forward half (L y = b) runs over those only,
  /// since a supernode's y takes contributions from its descendants alone,
  /// which are unflagged too where it is (y is zero there).
  const char* forward_only = nullptr;
  int sparse_cols = 0;
  /// The backward half (L^T x = y) runs over the flagged supernodes only: x
  /// of a supernode needs x of its ancestors alone, so x is exact in their
  /// DOFs, and the other rows hold y (for solutions read at a few rows, e.g.
  /// J_D's feature rows, eq. 25).
  const char* backward_only = nullptr;
};

/// Cholesky factor of one matrix with a given symbolic structure. Several
/// factors (e.g. of A_D and of K, eq. 11 and 17) may share one symbolic.
class SupernodalFactor {
 public:
  /// symbolic must outlive this object. max_rhs: most right-hand sides per Solve.
  SupernodalFactor(const SupernodalSymbolic& symbolic, int max_rhs);

  /// Numeric factorisation. assemble(s, front, ld) must add, into the zeroed
  /// column-major num_rows x num_cols panel of supernode s (leading dimension
  /// ld), the entries of A in the columns of s (rows at or below the diagonal,
  /// whole 3x3 diagonal blocks allowed; see SupernodalSymbolic::Target); with
  /// a worker it is called from two threads at once (for different s).
  /// Returns false, leaving the factor invalid, if A is not positive definite.
  /// Never throws nor allocates.
  template <typename AssembleFn>
  bool Factorize(AssembleFn&& assemble, WorkerThread* worker = nullptr) {
    valid_ = false;
    using Fn = std::remove_reference_t<AssembleFn>;
    struct Task {
      SupernodalFactor* self;
      Fn* assemble;
      bool ok;
    };
    Task task{this, &assemble, true};
    bool ok = true;
    if (worker != nullptr && symbolic_->parallel()) {
      worker->Start([](void* p) {
        Task* t = static_cast<Task*>(p);
        t->ok = t->self->RunLane(1, *t->assemble);
      }, &task);
      ok = RunLane(0, assemble);
      worker->Wait();
    } else {
      ok = RunLane(0, assemble) && RunLane(1, assemble);
    }
    if (!ok || !task.ok || !RunLane(SupernodalSymbolic::kTopLane, assemble)) return false;
    valid_ = true;
    return true;
  }

  /// Solves A X = B in place for the k <= max_rhs columns of x (num_dofs x k,
  /// column-major, leading dimension ldx, DOFs in the symbolic's new order).
  /// pruning: the parts to skip (SolvePruning). Precondition: the last
  /// Factorize succeeded.
  void Solve(double* x, int ldx, int k, WorkerThread* worker = nullptr, const SolvePruning& pruning = {});

  bool valid() const { return valid_; }
  const SupernodalSymbolic& symbolic() const { return *symbolic_; }
  /// The panel of L of supernode s (num_rows x num_cols, ld num_rows, rows
  /// symbolic().rows(s); lower triangle), after a successful Factorize.
  const double* panel(int s) const { return l_.data() + symbolic_->l_offset(s); }

  /// Fronts of at least this many rows go through the system BLAS/LAPACK,
  /// smaller ones through the register-tiled kernels of front_kernels.h.
  /// Global (all factors); for benchmarks, not thread-safe.
  static void SetBlasMinRows(int rows);
  static int BlasMinRows();

 private:
  // A lane's supernodes take turns in its two update workspaces, so that
  // when the next one is the parent, it finds the update where it was made
  // (update_in_place_) and the copy to the update stack is saved.
  template <typename Fn>
  bool RunLane(int lane, Fn& assemble) {
    double* pair = front_.data() + (lane == 1 ? 2 * front_stride_ : 0);
    const std::vector<int>& sns = symbolic_->lane_supernodes(lane);
    for (size_t i = 0; i < sns.size(); ++i) {
      double* f22 = pair + (i % 2 == 0 ? 0 : front_stride_);
      const double* previous = pair + (i % 2 == 0 ? front_stride_ : 0);
      double* front = BeginFront(sns[i], previous);
      assemble(sns[i], front, symbolic_->num_rows(sns[i]));
      if (!EndFront(sns[i], previous, f22)) return false;
    }
    return true;
  }
  double* BeginFront(int s, const double* previous);
  bool EndFront(int s, const double* previous, double* f22);
  // Adds columns [b_begin, b_end) of child c's update u into the front of
  // its parent s (panel lp or update block f22).
  void ExtendAdd(int c, const double* u, int b_begin, int b_end, int s, double* lp, double* f22) const;
  // Where child c's update is: in previous (the lane's last update
  // workspace) or on the update stack.
  const double* UpdateOf(int c, const double* previous) const;
  // One lane of the forward (L y = b) or backward (L^T x = y) solve. In the
  // forward solve of lane 1 with top != nullptr, contributions to top-lane
  // rows go to top (num_top_dofs x k) instead of x.
  void ForwardLane(int lane, double* x, int ldx, int k, double* g, double* top, const SolvePruning& pruning);
  void BackwardLane(int lane, double* x, int ldx, int k, double* g, const char* only);

  const SupernodalSymbolic* symbolic_;
  int max_rhs_;
  std::vector<double> l_;
  std::vector<double> front_;  // two update workspaces for lanes 0 and top, two for lane 1; front_stride_ apart
  long front_stride_ = 0;
  std::vector<double> updates_;
  // Per supernode c: 1 if the next supernode of its lane is its parent.
  std::vector<char> update_in_place_;
  // Per child c: how many of its update's rows fall in its parent's panel
  // columns (the first ones: its rows are sorted).
  std::vector<int> panel_rows_;
  std::vector<double> gather_;  // two solve workspaces, gather_stride_ apart
  long gather_stride_ = 0;
  std::vector<double> top_rhs_;
  bool valid_ = false;
};

}  // namespace femservo::fem
