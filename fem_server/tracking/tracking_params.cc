#include "fem_server/tracking/tracking_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace femservo::fem {
namespace {

std::string Describe(const char* field, double value, const char* limit) {
  return std::string("TrackingParams::") + field + " = " + std::to_string(value) + ": must be " +
         limit;
}

void Check(bool ok, const char* field, double value, const char* limit) {
  if (!ok || !std::isfinite(value)) throw std::invalid_argument(Describe(field, value, limit));
}

}  // namespace

void TrackingParams::Validate() const {
  Check(stiffness > 0, "stiffness", stiffness, "> 0 (N/m)");
  Check(cloud_to_mesh_weight >= 0 && cloud_to_mesh_weight <= 1, "cloud_to_mesh_weight",
        cloud_to_mesh_weight, "in [0, 1]");
  if (!use_mesh_to_cloud && !use_cloud_to_mesh) {
    throw std::invalid_argument(
        "TrackingParams::use_mesh_to_cloud and use_cloud_to_mesh are both false: enable at least "
        "one direction");
  }
  Check(outlier_k > 0, "outlier_k", outlier_k, "> 0");
  Check(outlier_min_margin >= 0, "outlier_min_margin", outlier_min_margin, ">= 0 (m)");
  Check(max_distance > 0, "max_distance", max_distance, "> 0 (m)");
  Check(damping >= 0, "damping", damping, ">= 0 (N s/m)");
  Check(max_cloud_points >= 1 && max_cloud_points <= 10000000, "max_cloud_points", max_cloud_points,
        "in [1, 10^7]");
  Check(min_depth > 0, "min_depth", min_depth, "> 0 (m)");
  Check(visibility_resolution_px >= 8 && visibility_resolution_px <= 1024,
        "visibility_resolution_px", visibility_resolution_px, "in [8, 1024]");
  Check(visibility_depth_tolerance > 0, "visibility_depth_tolerance", visibility_depth_tolerance,
        "> 0 (m)");
  Check(min_facing_cos >= 0 && min_facing_cos < 1, "min_facing_cos", min_facing_cos, "in [0, 1)");
}

}  // namespace femservo::fem
