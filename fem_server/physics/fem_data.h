#pragma once
/// @file
/// The mutable workspace of the FEM model (Pinocchio-style Data): the state,
/// the inputs of a step, its outputs (J_D, gamma, J_S) and every buffer the
/// step uses, all sized once by the constructor.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/eigen_types.h"
#include "fem_server/physics/block_pcg.h"
#include "fem_server/physics/fem_model.h"
#include "fem_server/physics/free_factor.h"
#include "fem_server/physics/worker_thread.h"

namespace femservo::fem {

using MatrixX6d = Eigen::Matrix<double, Eigen::Dynamic, 6>;

/// State, inputs, outputs and workspace of one FemModel. Frames: everything in
/// the world frame W (the paper's camera frame C), SI units. Public fields as
/// in Pinocchio's Data; sizes are fixed by the constructor and must not change.
struct FemData {
  /// Allocates for `model` (which must outlive this object) and sets the
  /// state at rest with X_WM = X_WG = identity (SetRestState, AttachGripper).
  /// num_threads: 1, or 2 for a helper thread (started here) on which the
  /// factorisation and the solves of Linearize run their second lane.
  explicit FemData(const FemModel& model, int num_threads = 1);

  // --- State -----------------------------------------------------------
  Eigen::Matrix3Xd x;  ///< node positions p_WN, m (3 x N)
  Eigen::Matrix3Xd v;  ///< node velocities, m/s (3 x N)
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  ///< gripper pose
  /// Positions of the manipulated nodes in the gripper frame G (3 x M), m.
  Eigen::Matrix3Xd p_GP;

  // --- Inputs ----------------------------------------------------------
  /// External nodal forces (e.g. tracking springs), N (3 x N), part of f_p.
  Eigen::Matrix3Xd f_ext;
  /// Their stiffness K_ext = -d f_ext / d x, one 3x3 block per node
  /// (3 x 3N, block i in columns 3i..3i+2), N/m. Added to K in A_D and b_D (not in A_S: J_S is the object's own sensitivity).
  Eigen::Matrix<double, 3, Eigen::Dynamic> k_ext;

  // --- Outputs of Linearize ----------------------------------------------
  /// Deformation Jacobian J_D (eq. 25), 3F x 6, columns (v_G, omega_G).
  MatrixX6d J_D;
  /// Feed-forward term gamma (eq. 22), 3F, m/s.
  Eigen::VectorXd gamma;
  /// Quasi-static Jacobian J_S = -A_f^-1 A_m J with A_S = K (eq. 11), 3F x 6.
  MatrixX6d J_S;
  /// Number of elements with det F <= 0 at the last evaluation.
  int num_inverted = 0;
  bool linearized = false;    ///< the factor of A_D is current (Advance may run)
  bool jacobians = false;     ///< J_D and gamma are current, and rhs holds [Z_J | Z_b] (feature rows only:
                              ///< LinearizeOptions::feature_rows_only)
  bool quasi_static = false;  ///< J_S is current

  // --- Workspace ---------------------------------------------------------
  std::vector<Eigen::Matrix3d> rotations;  ///< per-tet R (M to W)
  std::vector<char> inverted;              ///< per-tet det F <= 0
  Eigen::Matrix3Xd x_elements;             ///< x at the last element pass
  bool elements_current = false;           ///< f_el, k_values, rotations are of x_elements
  Eigen::Matrix3Xd f_el;                   ///< internal elastic force f(x), N
  std::vector<double> k_values;            ///< 3x3 blocks of K_el, column-major
  Eigen::Matrix3Xd kv;                     ///< K_el v^t
  Eigen::Matrix3Xd mv;                     ///< M v^t
  Eigen::Matrix3Xd b_D;                    ///< b_D of eq. (18), all nodes, N s
  MatrixX6d J;                             ///< eq. (24), 3M x 6, at x^t
  /// free DOFs x 7: [A_um J | b_u + A_um v_m^t], after Linearize with
  /// jacobians the solutions [Z_J | Z_b] that Advance reuses; without, column
  /// 6 holds b_u + A_um v_m^t and Advance solves its one column.
  Eigen::MatrixXd rhs;
  Eigen::VectorXd rhs_step;                ///< free DOFs: Advance's own solve
  Eigen::MatrixXd rhs_s;                   ///< free DOFs x 6: K_um J, the right-hand sides of J_S
  /// The last J_S solution X of K_uu X = K_um J (free DOFs x 6), which the
  /// next one starts from (quasi_static_solve.h), and its CG workspace.
  Eigen::MatrixXd js_x;
  BlockPcgWorkspace js_ws;
  bool js_warm = false;                    ///< js_x holds a solution to start from
  /// CG iterations of the last J_S (0: the start was within tolerance; -1: the factor of K).
  int quasi_static_iterations = 0;
  long quasi_static_direct = 0;            ///< J_S solved with the factor of K, since construction
  FreeFactor factor_d;                     ///< A_D free block (supernodal or CHOLMOD, by size)
  FreeFactor factor_s;                     ///< K free block (the same backend)
  OptionalWorker worker;                   ///< the second thread, if any
};

}  // namespace femservo::fem
