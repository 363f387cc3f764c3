#include "procs/translators/message_checks.h"

#include <cmath>
#include <string>

#include "common/rigid_transform.h"

namespace femservo {
namespace {

std::string Str(int64_t v) { return std::to_string(v); }

ValidationResult CheckPose(const double X[16], const char* name) {
  const Eigen::Matrix4d m = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(X);
  if (const std::optional<std::string> defect = RigidTransformDefect(m)) return std::string(name) + ": " + *defect;
  return std::nullopt;
}

}  // namespace

ValidationResult CheckFeaturePoints(const feature_points_t& m) {
  if (m.header.frame != "C") return "frame '" + m.header.frame + "', expected C";
  if (m.n < 0 || m.n > 1000) return "n = " + Str(m.n) + " outside [0, 1000]";
  if (m.n3 != 3 * m.n) return "n3 = " + Str(m.n3) + " but n = " + Str(m.n);
  if (static_cast<int>(m.ids.size()) != m.n || static_cast<int>(m.valid.size()) != m.n ||
      static_cast<int>(m.quality.size()) != m.n) {
    return "array sizes disagree with n";
  }
  return std::nullopt;
}

ValidationResult CheckDeformationModel(const deformation_model_t& m) {
  if (m.header.frame != "C") return "frame '" + m.header.frame + "', expected C";
  if (m.n_features < 0 || m.n_features > 1000) return "n_features = " + Str(m.n_features) + " outside [0, 1000]";
  if (m.n3 != 3 * m.n_features) return "n3 = " + Str(m.n3) + " but n_features = " + Str(m.n_features);
  if (static_cast<int>(m.feature_ids.size()) != m.n_features) return "feature_ids size disagrees";
  if (m.status < deformation_model_t::STATUS_TRACKED || m.status > deformation_model_t::STATUS_INVALID) {
    return "status " + Str(m.status) + " unknown";
  }
  if (!(m.h > 0.0 && m.h < 1.0)) return "h = " + std::to_string(m.h) + " s outside (0, 1)";
  return std::nullopt;
}

ValidationResult CheckRobotState(const robot_state_t& m) {
  if (m.header.frame != "B") return "frame '" + m.header.frame + "', expected B";
  if (ValidationResult e = CheckPose(m.X_CG, "X_CG")) return e;
  return CheckPose(m.X_BG, "X_BG");
}

ValidationResult CheckPointCloud(const point_cloud_t& m, int max_points) {
  if (m.header.frame != "C") return "frame '" + m.header.frame + "', expected C";
  if (m.n < 1) return std::string("empty cloud");
  if (m.n > max_points)
    return std::to_string(m.n) + " points, more than cloud_max_points = " + std::to_string(max_points);
  if (m.n3 != 3 * m.n || static_cast<int64_t>(m.xyz.size()) != m.n3) return std::string("n3 != 3 n");
  return std::nullopt;
}

std::optional<std::string> CheckSimObjectTruth(const sim_object_truth_t& m) {
  if (m.n_vertices < 0 || m.n3 != 3 * m.n_vertices || m.n_triangles < 0 || m.n_tri3 != 3 * m.n_triangles ||
      m.n_markers < 0 || m.nm3 != 3 * m.n_markers) {
    return std::string("inconsistent lengths (n3 != 3 n_vertices, n_tri3 != 3 n_triangles or nm3 != 3 n_markers)");
  }
  for (int32_t idx : m.triangles) {
    if (idx < 0 || idx >= m.n_vertices) {
      return "triangle vertex index " + std::to_string(idx) + " outside [0, " + std::to_string(m.n_vertices) + ")";
    }
  }
  for (int i = 0; i < m.n_markers; ++i) {
    const double n = std::sqrt(m.marker_normals_C[3 * i] * m.marker_normals_C[3 * i] +
                               m.marker_normals_C[3 * i + 1] * m.marker_normals_C[3 * i + 1] +
                               m.marker_normals_C[3 * i + 2] * m.marker_normals_C[3 * i + 2]);
    if (std::abs(n - 1.0) > 1e-3) return "marker " + std::to_string(m.marker_ids[i]) + " normal is not unit";
    if (m.marker_ids[i] < 0 || m.marker_ids[i] > 586)
      return "marker id " + std::to_string(m.marker_ids[i]) + " is not a 36h11 id";
  }
  if (m.n_markers > 0 && !(m.marker_size > 0.0 && m.marker_size < 1.0))
    return std::string("marker_size outside (0, 1) m");
  return std::nullopt;
}

}  // namespace femservo
