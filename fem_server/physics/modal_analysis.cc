#include "fem_server/physics/modal_analysis.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "fem_server/physics/fem_step.h"
#include "fem_server/physics/free_system.h"

namespace femservo::fem {
namespace {

// Applies K or M (as a 3N operator) to free-DOF columns.
Eigen::MatrixXd Apply(const FemModel& model, const FemData& data, const Eigen::MatrixXd& x, bool stiffness) {
  Eigen::Matrix3Xd full = Eigen::Matrix3Xd::Zero(3, model.num_nodes()), out(3, model.num_nodes());
  Eigen::MatrixXd y(x.rows(), x.cols());
  for (int c = 0; c < x.cols(); ++c) {
    for (int u = 0; u < model.num_free_nodes(); ++u) full.col(model.free_node(u)) = x.block<3, 1>(3 * u, c);
    if (stiffness) {
      MultiplyStiffness(model, data.k_values, full, &out);
    } else {
      MultiplyMass(model, full, &out);
    }
    for (int u = 0; u < model.num_free_nodes(); ++u) y.block<3, 1>(3 * u, c) = out.col(model.free_node(u));
  }
  return y;
}

}  // namespace

ModalResult ComputeModes(const FemModel& model, FemData* data, int num_modes) {
  const int n = model.num_free_dofs();
  if (num_modes < 1 || num_modes > n) {
    std::ostringstream os;
    os << "ComputeModes: num_modes = " << num_modes << " must be in [1, " << n << "] (free DOFs)";
    throw std::invalid_argument(os.str());
  }
  EvaluateElasticForces(model, data);
  if (!FactorFreeBlock(model, *data, 0.0, 1.0, 0.0, &data->factor_s)) {
    throw std::runtime_error(
        "ComputeModes: the free block of K is not positive definite (no fixed or manipulated nodes clamp "
        "the object)");
  }
  const int p = std::min(n, std::max(2 * num_modes, num_modes + 8));
  std::srand(1);
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(n, p);
  Eigen::VectorXd previous = Eigen::VectorXd::Constant(p, -1.0);
  ModalResult result;
  for (int it = 1; it <= 300; ++it) {
    Eigen::MatrixXd y = Apply(model, *data, x, false);
    for (int c = 0; c < p; c += 7) {
      const int k = std::min(7, p - c);
      data->factor_s.Solve(y.col(c).data(), n, k);
    }
    const Eigen::MatrixXd kr = y.transpose() * Apply(model, *data, y, true);
    const Eigen::MatrixXd mr = y.transpose() * Apply(model, *data, y, false);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (kr + kr.transpose()),
                                                                        0.5 * (mr + mr.transpose()));
    x = y * eig.eigenvectors();
    const Eigen::VectorXd lambda = eig.eigenvalues();
    const double change =
        ((lambda.head(num_modes) - previous.head(num_modes)).array().abs() / lambda.head(num_modes).array())
            .maxCoeff();
    previous = lambda;
    result.iterations = it;
    if (change < 1e-12) {
      result.frequencies_hz = lambda.head(num_modes).cwiseSqrt() / (2.0 * M_PI);
      result.shapes = Eigen::MatrixXd::Zero(3 * model.num_nodes(), num_modes);
      for (int m = 0; m < num_modes; ++m) {
        for (int u = 0; u < model.num_free_nodes(); ++u) {
          result.shapes.block<3, 1>(3 * model.free_node(u), m) = x.block<3, 1>(3 * u, m);
        }
      }
      return result;
    }
  }
  throw std::runtime_error("ComputeModes: subspace iteration did not converge in 300 iterations");
}

}  // namespace femservo::fem
