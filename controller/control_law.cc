#include "controller/control_law.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace femservo::control {

const char* LawName(Law law) {
  switch (law) {
    case Law::kDynamic: return "dynamic";
    case Law::kQuasiStatic: return "quasi_static";
    case Law::kBroyden: return "broyden";
  }
  return "?";
}

Law LawFromName(const std::string& name) {
  for (Law l : {Law::kDynamic, Law::kQuasiStatic, Law::kBroyden}) {
    if (name == LawName(l)) return l;
  }
  throw std::invalid_argument("unknown control law '" + name + "' (dynamic, quasi_static, broyden)");
}

void ControlLawParams::Validate() const {
  gain.Validate();
  if (!(max_linear_speed > 0.0) || !(max_angular_speed > 0.0)) {
    throw std::invalid_argument("control law: speed limits must be > 0, got " + std::to_string(max_linear_speed) +
                                " m/s and " + std::to_string(max_angular_speed) + " rad/s");
  }
  if (!(sigma_threshold >= 0.0) || !(mu_max >= 0.0)) {
    throw std::invalid_argument("control law: sigma_threshold and mu_max must be >= 0");
  }
}

ControlLaw::ControlLaw(const ControlLawParams& params)
    : params_(params), pinv_(params.sigma_threshold, params.mu_max) {
  params_.Validate();
}

const ControlOutput& ControlLaw::Compute(const ControlInput& in) {
  const Eigen::Index n = in.x_f.size();
  if (n == 0 || n % 3 != 0) throw std::invalid_argument("control law: x_f has " + std::to_string(n) + " rows, need 3F");
  const Eigen::Index F = n / 3;
  if (in.J.rows() != n || in.J.cols() != 6) {
    throw std::invalid_argument("control law: J is " + std::to_string(in.J.rows()) + "x" +
                                std::to_string(in.J.cols()) + ", need " + std::to_string(n) + "x6");
  }
  if (in.x_star.size() != n) throw std::invalid_argument("control law: x_star size differs from x_f");
  const bool use_gamma = params_.law == Law::kDynamic && in.gamma.size() > 0;
  if (use_gamma && in.gamma.size() != n) throw std::invalid_argument("control law: gamma size differs from x_f");
  if (in.weights.size() != 0 && in.weights.size() != F) throw std::invalid_argument("control law: need F weights");
  if (!in.J.allFinite() || !in.x_f.allFinite() || !in.x_star.allFinite() || (use_gamma && !in.gamma.allFinite())) {
    throw std::invalid_argument("control law: non-finite input");
  }
  if (in.weights.size() != 0 && !(in.weights.minCoeff() > 0.0)) throw std::invalid_argument("control law: weights must be > 0");

  out_.error.resize(n);
  out_.error.noalias() = in.x_f - in.x_star;
  out_.error_norm = out_.error.norm();
  out_.max_feature_error = 0.0;
  for (Eigen::Index i = 0; i < F; ++i) {
    out_.max_feature_error = std::max(out_.max_feature_error, out_.error.segment<3>(3 * i).norm());
  }
  out_.gain = params_.gain(out_.error_norm);

  // Weighted least squares: rows of feature i scaled by sqrt(w_i).
  weighted_J_.resize(n, 6);
  rhs_.resize(n);
  rhs_.noalias() = out_.gain * out_.error;
  if (use_gamma) rhs_ += in.gamma;  // eq. 26: lambda e + gamma
  weighted_J_ = in.J;
  if (in.weights.size() != 0) {
    for (Eigen::Index i = 0; i < F; ++i) {
      const double s = std::sqrt(in.weights(i));
      weighted_J_.middleRows<3>(3 * i) *= s;
      rhs_.segment<3>(3 * i) *= s;
    }
  }
  const PseudoInverse& p = pinv_.Compute(weighted_J_);
  out_.condition_number = p.condition_number;
  out_.damping = p.damping;
  out_.V_G_C.noalias() = -(p.inverse * rhs_);

  // Saturation that keeps the direction of the whole twist.
  const double v = out_.V_G_C.head<3>().norm();
  const double w = out_.V_G_C.tail<3>().norm();
  double scale = 1.0;
  if (v > params_.max_linear_speed) scale = std::min(scale, params_.max_linear_speed / v);
  if (w > params_.max_angular_speed) scale = std::min(scale, params_.max_angular_speed / w);
  out_.saturation_scale = scale;
  out_.V_G_C *= scale;
  return out_;
}

}  // namespace femservo::control
