#pragma once
/// @file
/// Task features through short losses. While a feature is measured, its
/// offset from the model's feature node (measured - model, in C) is kept;
/// when it is not, the model's node plus that offset stands in for it. The
/// offset's drift from its value when the task began is how far the model has
/// stopped following the object at that feature.

#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace femservo::control {

class FeatureHold {
 public:
  /// Forgets everything; `features` features.
  void Reset(int features);
  /// Feature k measured at `now` at x while the model puts its node at m.
  void Measured(int k, double now, const Eigen::Vector3d& x, const Eigen::Vector3d& m);
  /// Feature k's stand-in for a model node at m; nullopt when it was never measured.
  std::optional<Eigen::Vector3d> Predict(int k, const Eigen::Vector3d& m) const;
  /// s since feature k was last measured (0 while it is; +inf if never).
  double LostFor(int k, double now) const;
  /// m, |offset now - offset when first measured|.
  double Drift(int k) const;

 private:
  struct Feature {
    double last_seen = -std::numeric_limits<double>::infinity();
    bool seen = false;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d first_offset = Eigen::Vector3d::Zero();
  };
  std::vector<Feature> f_;
};

}  // namespace femservo::control
