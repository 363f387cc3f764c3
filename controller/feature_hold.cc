#include "controller/feature_hold.h"

namespace femservo::control {

void FeatureHold::Reset(int features) { f_.assign(static_cast<size_t>(features), Feature{}); }

void FeatureHold::Measured(int k, double now, const Eigen::Vector3d& x, const Eigen::Vector3d& m) {
  Feature& f = f_.at(static_cast<size_t>(k));
  f.offset = x - m;
  if (!f.seen) f.first_offset = f.offset;
  f.seen = true;
  f.last_seen = now;
}

std::optional<Eigen::Vector3d> FeatureHold::Predict(int k, const Eigen::Vector3d& m) const {
  const Feature& f = f_.at(static_cast<size_t>(k));
  if (!f.seen) return std::nullopt;
  return m + f.offset;
}

double FeatureHold::LostFor(int k, double now) const {
  const Feature& f = f_.at(static_cast<size_t>(k));
  return f.seen ? now - f.last_seen : std::numeric_limits<double>::infinity();
}

double FeatureHold::Drift(int k) const {
  const Feature& f = f_.at(static_cast<size_t>(k));
  return (f.offset - f.first_offset).norm();
}

}  // namespace femservo::control
