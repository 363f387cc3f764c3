#pragma once
/// @file
/// Natural frequencies and mode shapes of the linearised model: the
/// generalized eigenproblem K phi = omega^2 M phi on the free DOFs, with the
/// fixed and manipulated nodes clamped.

#include <Eigen/Core>

#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem {

/// The lowest modes, sorted by increasing frequency.
struct ModalResult {
  Eigen::VectorXd frequencies_hz;  ///< omega / (2 pi), Hz
  Eigen::MatrixXd shapes;          ///< 3N x modes, M-normalised, 0 on clamped nodes
  int iterations = 0;              ///< subspace iterations used
};

/// Subspace iteration with the sparse Cholesky factor of K's free block
/// (Bathe): Y = K^-1 M X, Rayleigh-Ritz on span(Y), until the requested
/// eigenvalues change by less than 1e-12 relative. K is taken at the current
/// positions of `data` (rest shape: linear elasticity). Throws
/// std::invalid_argument if num_modes < 1 or > the free DOFs, and
/// std::runtime_error if K's free block is singular (nothing clamps the
/// object) or the iteration does not converge in 300 iterations.
ModalResult ComputeModes(const FemModel& model, FemData* data, int num_modes);

}  // namespace femservo::fem
