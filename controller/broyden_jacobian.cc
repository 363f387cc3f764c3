#include "controller/broyden_jacobian.h"

#include <stdexcept>
#include <string>

namespace femservo::control {

BroydenJacobian::BroydenJacobian(double rate, double min_motion) : rate_(rate), min_motion_(min_motion) {
  if (!(rate > 0.0 && rate <= 1.0)) throw std::invalid_argument("Broyden rate must be in (0, 1], got " + std::to_string(rate));
  if (!(min_motion >= 0.0)) throw std::invalid_argument("Broyden min_motion must be >= 0");
}

void BroydenJacobian::Reset(const Eigen::Ref<const Eigen::MatrixXd>& J0) {
  if (J0.cols() != 6 || J0.rows() == 0 || J0.rows() % 3 != 0 || !J0.allFinite()) {
    throw std::invalid_argument("Broyden: J0 must be a finite 3F x 6 matrix");
  }
  J_ = J0;
  residual_.resize(J0.rows());
}

bool BroydenJacobian::Update(const Eigen::Ref<const Eigen::VectorXd>& dx, const Eigen::Ref<const Eigen::VectorXd>& dr) {
  if (J_.size() == 0 || dx.size() != J_.rows() || dr.size() != 6 || !dx.allFinite() || !dr.allFinite()) return false;
  const double n2 = dr.squaredNorm();
  if (n2 < min_motion_ * min_motion_) return false;
  residual_.noalias() = dx - J_ * dr;
  J_.noalias() += (rate_ / n2) * residual_ * dr.transpose();
  return true;
}

}  // namespace femservo::control
