#pragma once
/// @file
/// Numeric supernodal multifrontal Cholesky A = L L^T on a fixed
/// SupernodalSymbolic structure. All memory (panels of L, the frontal
/// workspace, the update stack, solve buffers) is allocated by the
/// constructor; Factorize and Solve allocate nothing.

#include <vector>

#include "fem_server/physics/supernodal_symbolic.h"

namespace femservo::fem {

/// Cholesky factor of one matrix with a given symbolic structure. Several
/// factors (e.g. of A_D and of K, eq. 11 and 17) may share one symbolic.
class SupernodalFactor {
 public:
  /// symbolic must outlive this object. max_rhs: most right-hand sides per Solve.
  SupernodalFactor(const SupernodalSymbolic& symbolic, int max_rhs);

  /// Numeric factorisation. assemble(s, front, ld) must add, into the zeroed
  /// column-major num_rows x num_cols panel of supernode s (leading dimension
  /// ld), the entries of A in the columns of s (rows at or below the diagonal,
  /// whole 3x3 diagonal blocks allowed; see SupernodalSymbolic::Target). Returns false, leaving the factor invalid,
  /// if A is not positive definite. Never throws nor allocates.
  template <typename AssembleFn>
  bool Factorize(AssembleFn&& assemble) {
    valid_ = false;
    stack_top_ = 0;
    for (int s = 0; s < symbolic_->num_supernodes(); ++s) {
      double* front = BeginFront(s);
      assemble(s, front, symbolic_->num_rows(s));
      if (!EndFront(s)) return false;
    }
    valid_ = true;
    return true;
  }

  /// Solves A X = B in place for the k <= max_rhs columns of x (num_dofs x k,
  /// column-major, leading dimension ldx, DOFs in the symbolic's new order).
  /// Precondition: the last Factorize succeeded.
  void Solve(double* x, int ldx, int k);

  bool valid() const { return valid_; }
  const SupernodalSymbolic& symbolic() const { return *symbolic_; }

 private:
  double* BeginFront(int s);
  bool EndFront(int s);

  const SupernodalSymbolic* symbolic_;
  int max_rhs_;
  std::vector<double> l_;
  std::vector<double> front_;
  std::vector<double> stack_;
  std::vector<double> gather_;
  long stack_top_ = 0;
  bool valid_ = false;
};

}  // namespace femservo::fem
