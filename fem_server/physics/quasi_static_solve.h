#pragma once
/// @file
/// The quasi-static Jacobian J_S (eq. 11) without a factorisation of its own.
///
/// J_S = -(X)_f with K_uu X = K_um J: the object's static response to a
/// gripper twist. K changes little from one step to the next, so the last
/// step's X is a close start, and A_D = c_m M + c_k K (+ c_e K_ext), whose
/// factor the step has just computed, is a good preconditioner for K: the
/// eigenvalues of c_k A_D^-1 K are c_k w^2 / (c_m + c_k w^2) over the free
/// modes w, bounded away from 0 by the lowest mode (from zero, CG reaches a
/// 1e-4 residual in about 3 iterations on foam_arch). From the last X it
/// needs one iteration per step, whose solve with that factor takes only the
/// columns not yet within tolerance (foam_arch in bench/fem_server, tracking
/// a moving object: 1.02 iterations per step to a 1e-6 residual, 3 of the 6
/// columns; the factor of K that this replaces took 0.35-0.47 ms and its
/// 6-RHS solve 0.15 ms; a block product with K takes about 0.05 ms). The
/// first call, and any call whose CG has not converged in max_iterations,
/// use the factorisation of K, so J_S always meets the same tolerance.

#include <Eigen/Core>

#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem {

struct QuasiStaticSolveOptions {
  /// Converged when |K X_c - B_c| <= tolerance |B_c| for each column c. The
  /// relative error of J_S is then of the same order (measured: 5e-5 at a
  /// 1e-4 residual, 2e-2 at 1e-2).
  double tolerance = 1e-6;
  /// CG iterations before the direct fallback (each: one block product with
  /// K and one solve with A_D's factor of the columns still active).
  int max_iterations = 6;
  /// Off: always the factorisation of K (the reference path).
  bool warm_start = true;
};

/// J_S at the linearised state from B = K_um J (free rows, in data->rhs_s):
/// X by CG warm-started from data->js_x, else by the factor of K. Requires
/// Linearize's element pass and factor of A_D (data->factor_d) at this
/// state. Sets data->J_S, data->js_x and data->quasi_static; returns false
/// (J_S not computed) if K's free block is not positive definite. Allocates
/// nothing.
bool SolveQuasiStatic(const FemModel& model, FemData* data, const QuasiStaticSolveOptions& options);

}  // namespace femservo::fem
