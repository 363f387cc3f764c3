#pragma once
/// @file
/// The corotational linear tetrahedron (SOFA TetrahedronFEMForceField,
/// "polar" and "large"): rest data, element rotation, elastic force and the
/// rotated stiffness blocks that enter K = df/dx of eq. (4), (14).

#include <Eigen/Core>

#include "fem_server/physics/fem_params.h"

namespace femservo::fem {

/// Rest-shape data of one tetrahedron (mesh rest frame M).
struct TetRest {
  /// Inverse of the rest edge matrix Dm = [X1 - X0, X2 - X0, X3 - X0], 1/m.
  Eigen::Matrix3d dm_inv;
  /// Rest edge matrix Dm, m (used by the Gram-Schmidt rotation).
  Eigen::Matrix3d dm;
  /// Columns: gradients b_i of the 4 linear shape functions, 1/m; they sum to 0.
  Eigen::Matrix<double, 3, 4> grad;
  /// Rest volume, m^3; > 0.
  double volume = 0.0;
};

/// Builds the rest data from the 4 rest node positions (columns of x_rest, m).
/// Throws std::invalid_argument if the volume is not positive.
TetRest MakeTetRest(const Eigen::Ref<const Eigen::Matrix<double, 3, 4>>& x_rest);

/// Result of one element evaluation.
struct TetState {
  /// Rotation from the rest frame M to the current frame W.
  Eigen::Matrix3d rotation;
  /// Internal elastic force on the 4 nodes in W (f of eq. 1, so that
  /// M a = f_e - f), N.
  Eigen::Matrix<double, 3, 4> force;
  /// Rotated gradients c_i = R b_i, 1/m (the stiffness blocks are built from them).
  Eigen::Matrix<double, 3, 4> rotated_grad;
  /// det F <= 0: the element is inverted (flat or turned inside out).
  bool inverted = false;
};

/// Rotation of the polar decomposition F = R S (R proper orthogonal).
/// For det F > 0 a scaled Newton iteration (Higham); for det F <= 0 or slow
/// convergence, the SVD with the sign of the smallest singular direction
/// flipped, so that R stays a rotation (inversion-safe).
Eigen::Matrix3d PolarRotation(const Eigen::Matrix3d& deformation_gradient);

/// Rotation from the Gram-Schmidt frames of the first two edges, rest dm and
/// current ds: R = G(ds) G(dm)^T.
Eigen::Matrix3d GramSchmidtRotation(const Eigen::Matrix3d& ds, const Eigen::Matrix3d& dm);

/// Evaluates the corotational element: rotation R, strain
/// eps = sym(R^T F) - I, stress sigma = lambda tr(eps) I + 2 mu eps, and
/// nodal forces f_i = V R sigma b_i. x is the 3x4 matrix of current node
/// positions in W (m); lame = (lambda, mu) in Pa.
void EvaluateTet(const TetRest& rest, const Eigen::Ref<const Eigen::Matrix<double, 3, 4>>& x,
                 const Eigen::Vector2d& lame, RotationMethod method, TetState* state);

/// Stiffness block K_ij = V (lambda c_i c_j^T + mu c_j c_i^T + mu (c_i . c_j) I)
/// of the rotated element (R Ke R^T), N/m, from the rotated gradients.
inline Eigen::Matrix3d TetStiffnessBlock(const Eigen::Matrix<double, 3, 4>& c, int i, int j,
                                         double volume, const Eigen::Vector2d& lame) {
  Eigen::Matrix3d k = lame[0] * c.col(i) * c.col(j).transpose() +
                      lame[1] * c.col(j) * c.col(i).transpose();
  k.diagonal().array() += lame[1] * c.col(i).dot(c.col(j));
  return volume * k;
}

}  // namespace femservo::fem
