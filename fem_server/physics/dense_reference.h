#pragma once
/// @file
/// The paper's dense Schur-complement formulas (eq. 11, 21-22, 25), as the
/// slow reference of the sparse path in tests and benchmarks.

#include <Eigen/Core>

#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"

namespace femservo::fem {

/// J_D, gamma and J_S from dense matrices.
struct DenseJacobians {
  MatrixX6d J_D;          ///< 3F x 6
  Eigen::VectorXd gamma;  ///< 3F
  MatrixX6d J_S;          ///< 3F x 6
};

/// Forms A_D (eq. 17) and A_S = K densely from the element pass stored in
/// `data` (after Linearize or EvaluateElasticForces + the b_D of Linearize),
/// partitions it with S_f, S_m, S_o (eq. 8, 20) and evaluates
///   A_f = A_ff - A_fo A_oo^-1 A_of,  A_m = A_fm - A_fo A_oo^-1 A_om,
///   J_D = -A_f^-1 A_m J,  gamma = A_f^-1 (b_f - A_fo A_oo^-1 b_o + A_m v_m^t) + v_f^t
/// and the same A_f, A_m from K for J_S (eq. 11). Dense LLT solves; O(N^3).
/// Precondition: Linearize(model, data) succeeded (data->b_D and data->J current).
DenseJacobians DenseSchurReference(const FemModel& model, const FemData& data);

/// Dense A_D of all 3N DOFs (eq. 17) from the current element pass, N/m s^2.
Eigen::MatrixXd DenseSystemMatrix(const FemModel& model, const FemData& data, double c_m, double c_k,
                                  double c_e);

}  // namespace femservo::fem
