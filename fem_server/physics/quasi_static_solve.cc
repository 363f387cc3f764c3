#include "fem_server/physics/quasi_static_solve.h"

#include <array>

#include "fem_server/physics/block_pcg.h"
#include "fem_server/physics/free_system.h"

namespace femservo::fem {
namespace {

constexpr int kCols = 6;

bool SolveDirect(const FemModel& model, FemData* data) {
  ++data->quasi_static_direct;
  data->quasi_static_iterations = -1;
  data->js_warm = false;
  if (!FactorFreeBlock(model, *data, 0.0, 1.0, 0.0, &data->factor_s, data->worker.get())) return false;
  data->js_x = data->rhs_s;
  data->factor_s.Solve(data->js_x.data(), static_cast<int>(data->js_x.rows()), kCols, data->worker.get());
  if (!data->js_x.allFinite()) return false;
  data->js_warm = true;
  return true;
}

// Preconditioned CG on K X = B from X = js_x, one system per column, the
// active columns' products and preconditioner solves batched. False if a
// column did not converge (or K showed a direction of non-positive curvature).
bool SolvePcg(const FemModel& model, FemData* data, const QuasiStaticSolveOptions& options) {
  std::array<double, kBlockPcgMaxCols> scale{};
  for (int c = 0; c < kCols; ++c) scale[c] = data->rhs_s.col(c).norm();
  const BlockPcgResult result = BlockPcg(
      data->rhs_s, scale, options.tolerance, options.max_iterations,
      [&](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::Ref<Eigen::MatrixXd> out) {
        MultiplyFreeStiffness(model, data->k_values, in, out);
      },
      [&](Eigen::Ref<Eigen::MatrixXd> z) {
        data->factor_d.Solve(z.data(), static_cast<int>(z.outerStride()), static_cast<int>(z.cols()),
                             data->worker.get());
      },
      &data->js_x, &data->js_ws);
  data->quasi_static_iterations = result.iterations;
  return result.converged;
}

}  // namespace

bool SolveQuasiStatic(const FemModel& model, FemData* data, const QuasiStaticSolveOptions& options) {
  data->quasi_static = false;
  bool ok = false;
  if (options.warm_start && data->js_warm && data->factor_d.valid()) ok = SolvePcg(model, data, options);
  if (!ok && !SolveDirect(model, data)) return false;
  for (int k = 0; k < model.num_features(); ++k) {
    data->J_S.middleRows<3>(3 * k) = -data->js_x.block<3, 6>(3 * model.feature_free_index(k), 0);
  }
  data->quasi_static = true;
  return true;
}

}  // namespace femservo::fem
