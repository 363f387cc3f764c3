#pragma once
/// @file
/// One backward-Euler step with a single linearisation (paper eq. 12-18) and
/// the deformation Jacobian J_D and feed-forward gamma (eq. 21-25), plus the
/// quasi-static Jacobian J_S (eq. 11), all from sparse Cholesky factors of the
/// free block (never forming Schur complements).
///
/// With the free nodes u = [f, o] and A_D = M + h D + h^2 K,
/// D = alpha_M M + alpha_K K, eq. (20) restricted to the free rows reads
///   A_uu dv_u = b_u - A_um dv_m,   dv_m = J V_G - v_m^t      (eq. 24)
/// so v_u^{t+h} = v_u^t + Z_b - Z_J V_G with
///   A_uu [Z_J | Z_b] = [A_um J | b_u + A_um v_m^t],
/// and reading the f rows:  J_D = -(Z_J)_f,  gamma = (Z_b)_f + v_f^t.
/// Block elimination of o shows these equal the paper's
/// J_D = -A_f^-1 A_m J and gamma = A_f^-1 (b_f - A_fo A_oo^-1 b_o + A_m v_m^t) + v_f^t
/// (eq. 21-22); DenseSchurReference checks it.

#include <Eigen/Geometry>

#include "fem_server/physics/element_pass.h"
#include "fem_server/physics/fem_data.h"
#include "fem_server/physics/fem_model.h"
#include "fem_server/physics/gripper_motion.h"
#include "fem_server/physics/quasi_static_solve.h"

namespace femservo::fem {

/// Places the nodes at the rest shape moved by X_WM (p_WN = X_WM p_MN), with
/// zero velocity, and re-attaches the manipulated nodes to the current X_WG.
void SetRestState(const FemModel& model, const Eigen::Isometry3d& X_WM, FemData* data);

/// Sets the gripper pose and attaches the manipulated nodes rigidly to it at
/// their current positions (p_GP = X_WG^-1 p_WP).
void AttachGripper(const FemModel& model, const Eigen::Isometry3d& X_WG, FemData* data);

/// What Linearize computes besides the factor of A_D that Advance needs.
struct LinearizeOptions {
  /// J_D and gamma (7 solves, which Advance then reuses). Off: Advance does
  /// one solve of its own; for a step whose Jacobians nobody reads (a
  /// simulated truth, an observer's tracking step).
  bool jacobians = true;
  /// With jacobians: the 7 solutions only where J_D and gamma read them
  /// (eq. 25): the backward half of the solve runs over the supernodes on
  /// the feature nodes' paths to the root (FemModel::feature_paths), a
  /// third of L for the shipped objects. No Advance may follow
  /// (data->linearized stays false; the factor of A_D stays valid for J_S):
  /// for a linearisation nobody steps from, fem_server's object
  /// linearisation after its tracking step.
  bool feature_rows_only = false;
  /// J_S too (eq. 11): by CG from the last J_S, preconditioned by A_D's
  /// factor (about one solve of half the columns per step), or the factor of
  /// K and 6 solves.
  bool quasi_static = false;
  QuasiStaticSolveOptions quasi_static_solve;
};

/// Options of a step whose Jacobians nobody reads (a simulated truth, an
/// observer's tracking step): no J_D, gamma or J_S.
inline LinearizeOptions AdvanceOnly() {
  LinearizeOptions options;
  options.jacobians = false;
  return options;
}

/// Linearises at the current state (x^t, v^t): element pass (skipped when the
/// last one was at these very positions), A_D and b_D (eq. 17-18), numeric
/// factorisation of A_D's free block, and as `options` say: 7 solves for J_D
/// and gamma; with quasi_static also J_S (eq. 11): by CG on K from the last
/// J_S, preconditioned by this factor of A_D (one iteration per step of a
/// moving model), or by a factor of K's free block (same symbolic
/// analysis) and 6 solves the first time or when CG does not converge
/// (quasi_static_solve.h). J_S is off by default: only the controller's
/// feasibility check and the paper's quasi-static baseline law read it.
/// Returns false (data->linearized = false) if A_D's free block is not
/// positive definite; data->quasi_static tells whether J_S was computed
/// (K's free block is singular when nothing holds the free nodes). Allocates,
/// logs and throws nothing. With FemData's helper thread, the element pass,
/// the factorisations and the solves use two cores.
bool Linearize(const FemModel& model, FemData* data, const LinearizeOptions& options);

/// Linearize with J_D and gamma, and J_S if quasi_static.
inline bool Linearize(const FemModel& model, FemData* data, bool quasi_static = false) {
  LinearizeOptions options;
  options.quasi_static = quasi_static;
  return Linearize(model, data, options);
}

/// Completes the step linearised by Linearize: imposes v_m^{t+h} = J V_G
/// (eq. 24) and v_c = 0, takes the free velocities of eq. (20) as
/// v_u^t + Z_b - Z_J V_G from Linearize's solutions (no solve; without
/// jacobians, one solve with the factor), then
/// x^{t+h} = x^t + h v^{t+h} (eq. 13)
/// for free nodes and x_m = X_WG_next p_GP. Returns false if the last
/// Linearize did not succeed. Allocates nothing.
bool Advance(const FemModel& model, const GripperMotion& motion, FemData* data);

/// Linearize then Advance.
bool Step(const FemModel& model, const GripperMotion& motion, FemData* data, bool quasi_static = false);

/// One step without J_D or gamma (Linearize with jacobians off, then
/// Advance): the same motion as Step to round-off, 6 fewer solves.
bool Simulate(const FemModel& model, const GripperMotion& motion, FemData* data);

/// Kinetic energy 1/2 v^T M v, J.
double KineticEnergy(const FemModel& model, const FemData& data);
/// Corotational elastic energy sum V (mu eps:eps + lambda/2 tr(eps)^2), J.
double ElasticEnergy(const FemModel& model, const FemData& data);
/// Gravity potential -sum m_i g . x_i, J.
double GravityEnergy(const FemModel& model, const FemData& data);

}  // namespace femservo::fem
