#include "fem_server/physics/static_solver.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/free_system.h"

namespace femservo::fem {

StaticResult SolveStatic(const FemModel& model, FemData* data, const StaticOptions& options) {
  if (options.max_iterations < 1 || !(options.tolerance > 0.0)) {
    std::ostringstream os;
    os << "SolveStatic: max_iterations = " << options.max_iterations << " (need >= 1), tolerance = "
       << options.tolerance << " (need > 0)";
    throw std::invalid_argument(os.str());
  }
  StaticResult result;
  const int nu = model.num_free_nodes();
  Eigen::VectorXd r(3 * nu);
  for (int u = 0; u < nu; ++u) {
    const int n = model.free_node(u);
    r.segment<3>(3 * u) = model.lumped_mass(n) * model.params().gravity_W + data->f_ext.col(n);
  }
  result.load_norm = r.norm();
  data->v.setZero();
  const int iterations = options.linear ? 1 : options.max_iterations;
  for (int it = 0; it <= iterations; ++it) {
    EvaluateElasticForces(model, data);
    for (int u = 0; u < nu; ++u) {
      const int n = model.free_node(u);
      r.segment<3>(3 * u) =
          model.lumped_mass(n) * model.params().gravity_W + data->f_ext.col(n) - data->f_el.col(n);
    }
    result.residual_norm = r.norm();
    result.converged = result.residual_norm <= options.tolerance * std::max(result.load_norm, 1e-300);
    if (result.converged || it == iterations) break;
    if (!FactorFreeBlock(model, *data, 0.0, 1.0, 0.0, &data->factor_s)) {
      throw std::runtime_error(
          "SolveStatic: the free block of K is not positive definite (no fixed or manipulated nodes "
          "hold the object, or elements are inverted)");
    }
    data->factor_s.Solve(r.data(), 3 * nu, 1);
    for (int u = 0; u < nu; ++u) data->x.col(model.free_node(u)) += r.segment<3>(3 * u);
    if (!data->x.allFinite()) throw std::runtime_error("SolveStatic: non-finite positions (diverged)");
    result.iterations = it + 1;
  }
  if (options.linear) result.converged = true;
  data->linearized = data->quasi_static = false;
  return result;
}

}  // namespace femservo::fem
