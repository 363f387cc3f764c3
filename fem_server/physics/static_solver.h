#pragma once
/// @file
/// Static equilibrium f(x) = f_p (eq. 3 with f_a from held nodes) of the
/// corotational model by Newton iterations, and the linear (small
/// displacement) solution as one iteration from the rest shape.

#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem {

/// Options of SolveStatic.
struct StaticOptions {
  /// Newton iterations at most; >= 1. The tangent is SOFA's corotational
  /// R Ke R^T (dR/dx ignored), so convergence is linear, not quadratic, under
  /// large rotations.
  int max_iterations = 200;
  /// Stop when |r| <= tolerance * |f_p| (r: free-node force residual). Round-off
  /// floor: ~eps (object size / element size) E A per node, e.g. 3e-5 relative
  /// for a 1 m steel beam with 5 cm elements under 1 N.
  double tolerance = 1e-8;
  /// Exactly one iteration: from the rest shape this is linear elasticity,
  /// u = K0^-1 f_p.
  bool linear = false;
};

/// What SolveStatic did.
struct StaticResult {
  int iterations = 0;
  double residual_norm = 0.0;  ///< |r| at the end, N
  double load_norm = 0.0;      ///< |f_p| on the free nodes, N
  bool converged = false;
};

/// Moves the free nodes of `data` (starting from their current positions) to
/// the equilibrium of f_el(x) = m g + f_ext, the fixed and manipulated nodes
/// held where they are; velocities are zeroed. f_ext is a constant load here
/// (k_ext is not used). Throws std::invalid_argument for bad options and
/// std::runtime_error if K's free block is not positive definite (nothing
/// holds the object) or an iteration produces non-finite positions.
StaticResult SolveStatic(const FemModel& model, FemData* data, const StaticOptions& options = {});

}  // namespace femservo::fem
