#include "perception/hand_eye_calibration.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/vision/vpHandEyeCalibration.h>

namespace femservo::perception {
namespace {

vpHomogeneousMatrix ToVisp(const Eigen::Isometry3d& X) {
  vpHomogeneousMatrix m;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) m[r][c] = X.matrix()(r, c);
  }
  return m;
}

Eigen::Isometry3d ToEigen(const vpHomogeneousMatrix& m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) X.matrix()(r, c) = m[r][c];
  }
  return X;
}

void CheckPairs(const std::vector<Eigen::Isometry3d>& X_BG, const std::vector<Eigen::Isometry3d>& X_CT) {
  if (X_BG.size() != X_CT.size()) {
    throw std::invalid_argument("hand-eye: " + std::to_string(X_BG.size()) + " gripper poses but " +
                                std::to_string(X_CT.size()) + " tag poses");
  }
  if (X_BG.size() < 3) throw std::invalid_argument("hand-eye: need at least 3 pose pairs, got " + std::to_string(X_BG.size()));
  for (size_t i = 0; i < X_BG.size(); ++i) {
    if (!X_BG[i].matrix().allFinite() || !X_CT[i].matrix().allFinite()) {
      throw std::invalid_argument("hand-eye: pose pair " + std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace

HandEyeResult EyeToHandResidual(const std::vector<Eigen::Isometry3d>& X_BG, const std::vector<Eigen::Isometry3d>& X_CT,
                                const Eigen::Isometry3d& X_BC) {
  CheckPairs(X_BG, X_CT);
  const size_t n = X_BG.size();
  std::vector<Eigen::Isometry3d> X_GT(n);
  Eigen::Vector3d t_mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_sum = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    X_GT[i] = X_BG[i].inverse() * X_BC * X_CT[i];
    t_mean += X_GT[i].translation() / static_cast<double>(n);
    R_sum += X_GT[i].linear();
  }
  // Chordal mean rotation: the rotation nearest to the sum (SVD projection).
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R_sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R_mean = svd.matrixU() * svd.matrixV().transpose();
  if (R_mean.determinant() < 0) {
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = -1;
    R_mean = svd.matrixU() * d * svd.matrixV().transpose();
  }
  HandEyeResult r;
  r.X_BC = X_BC;
  r.X_GT.linear() = R_mean;
  r.X_GT.translation() = t_mean;
  r.pairs = static_cast<int>(n);
  double st = 0.0, sr = 0.0;
  for (size_t i = 0; i < n; ++i) {
    st += (X_GT[i].translation() - t_mean).squaredNorm();
    const double angle = Eigen::AngleAxisd(X_GT[i].linear() * R_mean.transpose()).angle();
    sr += angle * angle;
  }
  r.residual_translation_rms = std::sqrt(st / n);
  r.residual_rotation_rms = std::sqrt(sr / n);
  return r;
}

HandEyeResult CalibrateEyeToHand(const std::vector<Eigen::Isometry3d>& X_BG, const std::vector<Eigen::Isometry3d>& X_CT) {
  CheckPairs(X_BG, X_CT);
  std::vector<vpHomogeneousMatrix> cMo, rMe;
  for (size_t i = 0; i < X_BG.size(); ++i) {
    rMe.push_back(ToVisp(X_BG[i].inverse()));  // eye-to-hand: the "robot" is seen from the gripper
    cMo.push_back(ToVisp(X_CT[i]));
  }
  vpHomogeneousMatrix eMc;
  int status = -1;
  // ViSP 3.5 prints its intermediate residuals on std::cout: keep them off
  // the caller's output (the residual is returned instead).
  std::ostringstream visp_log;
  std::streambuf* const cout_buf = std::cout.rdbuf(visp_log.rdbuf());
  try {
    status = vpHandEyeCalibration::calibrate(cMo, rMe, eMc);
  } catch (const std::exception& e) {
    std::cout.rdbuf(cout_buf);
    throw std::runtime_error(std::string("hand-eye: ViSP failed: ") + e.what());
  }
  std::cout.rdbuf(cout_buf);
  const Eigen::Isometry3d X_BC = ToEigen(eMc);
  if (status != 0 || !X_BC.matrix().allFinite()) {
    throw std::runtime_error("hand-eye: ViSP's solver failed (status " + std::to_string(status) +
                             "): are the rotations between poses varied enough?");
  }
  return EyeToHandResidual(X_BG, X_CT, X_BC);
}

}  // namespace femservo::perception
