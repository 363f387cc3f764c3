#include "fem_server/physics/free_system.h"

namespace femservo::fem {

void MultiplyStiffness(const FemModel& model, const std::vector<double>& k, const Eigen::Matrix3Xd& x,
                       Eigen::Matrix3Xd* y) {
  for (int i = 0; i < model.num_nodes(); ++i) {
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for (int s = model.row_ptr(i); s < model.row_ptr(i + 1); ++s) {
      acc.noalias() += Eigen::Map<const Eigen::Matrix3d>(k.data() + 9 * s) * x.col(model.block_col(s));
    }
    y->col(i) = acc;
  }
}

void MultiplyFreeStiffness(const FemModel& model, const std::vector<double>& k_values, const Eigen::MatrixXd& x,
                           Eigen::MatrixXd* y) {
  for (int u = 0; u < model.num_free_nodes(); ++u) {
    const int i = model.free_node(u);
    Eigen::Matrix<double, 3, 6> acc = Eigen::Matrix<double, 3, 6>::Zero();
    for (int s = model.row_ptr(i); s < model.row_ptr(i + 1); ++s) {
      const int j = model.free_index(model.block_col(s));
      if (j < 0) continue;
      acc.noalias() += Eigen::Map<const Eigen::Matrix3d>(k_values.data() + 9 * s) * x.block<3, 6>(3 * j, 0);
    }
    y->block<3, 6>(3 * u, 0) = acc;
  }
}

void MultiplyMass(const FemModel& model, const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd* y) {
  if (model.params().mass_type == MassType::kLumped) {
    for (int i = 0; i < model.num_nodes(); ++i) y->col(i) = model.lumped_mass(i) * x.col(i);
    return;
  }
  for (int i = 0; i < model.num_nodes(); ++i) {
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for (int s = model.row_ptr(i); s < model.row_ptr(i + 1); ++s) {
      acc += model.mass_coefficient(s) * x.col(model.block_col(s));
    }
    y->col(i) = acc;
  }
}

bool FactorFreeBlock(const FemModel& model, const FemData& data, double c_m, double c_k, double c_e,
                     SupernodalFactor* factor, WorkerThread* worker) {
  return factor->Factorize([&](int s, double* front, int ld) {
    for (const FemModel::FrontEntry* e = model.front_begin(s); e != model.front_end(s); ++e) {
      Eigen::Matrix3d a = c_k * Eigen::Map<const Eigen::Matrix3d>(data.k_values.data() + 9 * e->slot);
      a.diagonal().array() += c_m * model.mass_coefficient(e->slot);
      if (e->node >= 0) a += c_e * data.k_ext.middleCols<3>(3 * e->node);
      double* dst = front + e->offset;
      for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) dst[r + c * ld] += a(r, c);
      }
    }
  }, worker);
}

}  // namespace femservo::fem
