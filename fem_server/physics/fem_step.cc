#include "fem_server/physics/fem_step.h"

#include "fem_server/physics/free_system.h"
#include "fem_server/physics/quasi_static_solve.h"

#include <algorithm>

namespace femservo::fem {
namespace {

using Block = Eigen::Map<Eigen::Matrix3d>;
using ConstBlock = Eigen::Map<const Eigen::Matrix3d>;

// out.col(j) += (c_m M + c_k K)_um * in_m.col(j) for the free rows, with the
// manipulated-node input given as 3M x cols.
template <typename In, typename Out>
void AddCoupling(const FemModel& model, const FemData& data, double c_m, double c_k, const In& in,
                 Out* out) {
  for (const FemModel::CouplingEntry& e : model.coupling()) {
    Eigen::Matrix3d a = c_k * ConstBlock(data.k_values.data() + 9 * e.slot);
    a.diagonal().array() += c_m * model.mass_coefficient(e.slot);
    out->template block<3, 6>(e.free_dof, 0).noalias() += a * in.template middleRows<3>(3 * e.manip);
  }
}

}  // namespace

void SetRestState(const FemModel& model, const Eigen::Isometry3d& X_WM, FemData* data) {
  for (int i = 0; i < model.num_nodes(); ++i) data->x.col(i) = X_WM * model.mesh().nodes.col(i);
  data->v.setZero();
  data->linearized = data->jacobians = data->quasi_static = false;
  AttachGripper(model, data->X_WG, data);
}

void AttachGripper(const FemModel& model, const Eigen::Isometry3d& X_WG, FemData* data) {
  data->X_WG = X_WG;
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  for (int k = 0; k < model.num_manipulated(); ++k) {
    data->p_GP.col(k) = X_GW * data->x.col(model.partition().manipulated[k]);
  }
  data->linearized = data->jacobians = data->quasi_static = false;
}

bool Linearize(const FemModel& model, FemData* data, const LinearizeOptions& options) {
  const FemParams& p = model.params();
  const double h = p.time_step;
  EvaluateElasticForcesIfMoved(model, data);
  MultiplyStiffness(model, data->k_values, data->v, &data->kv);
  MultiplyMass(model, data->v, &data->mv);
  // b_D = -h^2 K v^t + h (f_p - f(x^t, v^t)), f = f_el + D v (eq. 18); the
  // constraint forces f_c act on removed rows only.
  for (int i = 0; i < model.num_nodes(); ++i) {
    const Eigen::Vector3d kv_total = data->kv.col(i) + data->k_ext.middleCols<3>(3 * i) * data->v.col(i);
    const Eigen::Vector3d f_p = model.lumped_mass(i) * p.gravity_W + data->f_ext.col(i);
    const Eigen::Vector3d damping = p.rayleigh_mass * data->mv.col(i) + p.rayleigh_stiffness * data->kv.col(i);
    data->b_D.col(i) = -h * h * kv_total + h * (f_p - data->f_el.col(i) - damping);
  }
  // eq. (24) at x^t.
  const Eigen::Vector3d p_WG = data->X_WG.translation();
  for (int k = 0; k < model.num_manipulated(); ++k) {
    const int n = model.partition().manipulated[k];
    data->J.block<3, 3>(3 * k, 0).setIdentity();
    data->J.block<3, 3>(3 * k, 3) = -Skew(data->x.col(n) - p_WG);
  }
  // A_D = (1 + h alpha_M) M + (h alpha_K + h^2) K_el + h^2 K_ext (eq. 17).
  const double c_m = 1.0 + h * p.rayleigh_mass;
  const double c_k = h * p.rayleigh_stiffness + h * h;
  data->linearized = data->jacobians = data->quasi_static = false;
  if (!FactorFreeBlock(model, *data, c_m, c_k, h * h, &data->factor_d, data->worker.get())) return false;
  // Right-hand sides [A_um J | b_u + A_um v_m^t].
  for (int u = 0; u < model.num_free_nodes(); ++u) {
    data->rhs.block<3, 1>(3 * u, 6) = data->b_D.col(model.free_node(u));
  }
  for (const FemModel::CouplingEntry& e : model.coupling()) {
    Eigen::Matrix3d a = c_k * ConstBlock(data->k_values.data() + 9 * e.slot);
    a.diagonal().array() += c_m * model.mass_coefficient(e.slot);
    data->rhs.block<3, 1>(e.free_dof, 6).noalias() += a * data->v.col(model.partition().manipulated[e.manip]);
  }
  data->linearized = true;
  if (options.jacobians) {
    data->rhs.leftCols<6>().setZero();
    AddCoupling(model, *data, c_m, c_k, data->J, &data->rhs);
    // A_um J is zero off the coupled nodes' paths to the root, so is its
    // forward solve; b_u + A_um v_m^t (column 6) is dense.
    SolvePruning pruning;
    pruning.forward_only = model.coupling_paths().data();
    pruning.sparse_cols = 6;
    if (options.feature_rows_only) pruning.backward_only = model.feature_paths().data();
    data->factor_d.Solve(data->rhs.data(), static_cast<int>(data->rhs.rows()), 7, data->worker.get(), pruning);
    for (int k = 0; k < model.num_features(); ++k) {
      const int fd = 3 * model.feature_free_index(k);
      data->J_D.middleRows<3>(3 * k) = -data->rhs.block<3, 6>(fd, 0);
      data->gamma.segment<3>(3 * k) = data->rhs.block<3, 1>(fd, 6) + data->v.col(model.partition().feature[k]);
    }
    data->jacobians = true;
    // Only the feature rows of [Z_J | Z_b] are solutions: nothing to advance with.
    if (options.feature_rows_only) data->linearized = false;
  }
  if (options.quasi_static) {
    // A_S = K_el (eq. 11): the object's static sensitivity. K_ext is left
    // out: the tracking springs are the observer's, not the object's; with
    // them J_S said how the model would settle held to the current cloud,
    // and a free block "needed" 65 cm of gripper motion for a 2 cm move.
    data->rhs_s.setZero();
    AddCoupling(model, *data, 0.0, 1.0, data->J, &data->rhs_s);
    SolveQuasiStatic(model, data, options.quasi_static_solve);
  }
  return true;
}

bool Advance(const FemModel& model, const GripperMotion& motion, FemData* data) {
  if (!data->linearized) return false;
  const FemParams& p = model.params();
  const double h = p.time_step;
  // Free rows of eq. (20), A_uu dv_u = b_u - A_um (J V_G - v_m^t), are linear
  // in V_G: dv_u = Z_b - Z_J V_G with the 7 solutions Linearize kept in rhs
  // (see the file comment), so the step needs no solve of its own; without
  // them, one solve of b_u + A_um v_m^t - (A_um J) V_G.
  if (data->jacobians) {
    const Eigen::MatrixXd& z = data->rhs;
    for (int u = 0; u < model.num_free_nodes(); ++u) {
      data->v.col(model.free_node(u)).noalias() += z.block<3, 1>(3 * u, 6) - z.block<3, 6>(3 * u, 0) * motion.V_WG;
    }
  } else {
    const double c_m = 1.0 + h * p.rayleigh_mass;
    const double c_k = h * p.rayleigh_stiffness + h * h;
    data->rhs_step = data->rhs.col(6);
    for (const FemModel::CouplingEntry& e : model.coupling()) {
      Eigen::Matrix3d a = c_k * ConstBlock(data->k_values.data() + 9 * e.slot);
      a.diagonal().array() += c_m * model.mass_coefficient(e.slot);
      data->rhs_step.segment<3>(e.free_dof).noalias() -= a * (data->J.middleRows<3>(3 * e.manip) * motion.V_WG);
    }
    data->factor_d.Solve(data->rhs_step.data(), static_cast<int>(data->rhs_step.rows()), 1, data->worker.get());
    for (int u = 0; u < model.num_free_nodes(); ++u) data->v.col(model.free_node(u)) += data->rhs_step.segment<3>(3 * u);
  }
  for (int u = 0; u < model.num_free_nodes(); ++u) {
    const int n = model.free_node(u);
    data->x.col(n) += h * data->v.col(n);  // eq. (13)
  }
  for (int k = 0; k < model.num_manipulated(); ++k) {
    const int n = model.partition().manipulated[k];
    data->v.col(n) = data->J.middleRows<3>(3 * k) * motion.V_WG;  // eq. (23)
    data->x.col(n) = motion.X_WG_next * data->p_GP.col(k);
  }
  for (int n : model.partition().fixed) data->v.col(n).setZero();
  data->X_WG = motion.X_WG_next;
  data->linearized = data->jacobians = data->quasi_static = false;
  return true;
}

bool Step(const FemModel& model, const GripperMotion& motion, FemData* data, bool quasi_static) {
  return Linearize(model, data, quasi_static) && Advance(model, motion, data);
}

bool Simulate(const FemModel& model, const GripperMotion& motion, FemData* data) {
  return Linearize(model, data, AdvanceOnly()) && Advance(model, motion, data);
}

double KineticEnergy(const FemModel& model, const FemData& data) {
  double e = 0.0;
  for (int i = 0; i < model.num_nodes(); ++i) {
    for (int s = model.row_ptr(i); s < model.row_ptr(i + 1); ++s) {
      e += model.mass_coefficient(s) * data.v.col(i).dot(data.v.col(model.block_col(s)));
    }
  }
  return 0.5 * e;
}

double ElasticEnergy(const FemModel& model, const FemData& data) {
  double e = 0.0;
  TetState st;
  Eigen::Matrix<double, 3, 4> xe;
  const Eigen::Vector2d& lame = model.lame();
  for (int t = 0; t < model.num_tets(); ++t) {
    for (int a = 0; a < 4; ++a) xe.col(a) = data.x.col(model.mesh().tets(a, t));
    const TetRest& rest = model.tet_rest(t);
    EvaluateTet(rest, xe, lame, model.params().rotation, &st);
    Eigen::Matrix3d ds;
    for (int k = 0; k < 3; ++k) ds.col(k) = xe.col(k + 1) - xe.col(0);
    const Eigen::Matrix3d rtf = st.rotation.transpose() * ds * rest.dm_inv;
    Eigen::Matrix3d eps = 0.5 * (rtf + rtf.transpose());
    eps.diagonal().array() -= 1.0;
    e += rest.volume * (lame[1] * eps.squaredNorm() + 0.5 * lame[0] * eps.trace() * eps.trace());
  }
  return e;
}

double GravityEnergy(const FemModel& model, const FemData& data) {
  double e = 0.0;
  for (int i = 0; i < model.num_nodes(); ++i) {
    e -= model.lumped_mass(i) * model.params().gravity_W.dot(data.x.col(i));
  }
  return e;
}

}  // namespace femservo::fem
