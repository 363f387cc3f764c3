#include "procs/translators/truth_translator.h"

#include <cmath>
#include <stdexcept>

namespace femservo {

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

perception::SceneTruth SceneTruthFromMessage(const sim_object_truth_t& m) {
  if (std::optional<std::string> err = CheckSimObjectTruth(m)) throw std::invalid_argument(*err);
  perception::SceneTruth s;
  s.mesh.vertices_C.resize(static_cast<size_t>(m.n_vertices));
  for (int i = 0; i < m.n_vertices; ++i) {
    s.mesh.vertices_C[i] = Eigen::Vector3f(m.vertices[3 * i], m.vertices[3 * i + 1], m.vertices[3 * i + 2]);
  }
  s.mesh.triangles.resize(static_cast<size_t>(m.n_triangles));
  for (int t = 0; t < m.n_triangles; ++t) {
    s.mesh.triangles[t] = Eigen::Vector3i(m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]);
  }
  for (int i = 0; i < m.n_markers; ++i) {
    perception::MarkerTruth mk;
    mk.id = m.marker_ids[i];
    mk.p_CM = Eigen::Vector3d(m.markers_C[3 * i], m.markers_C[3 * i + 1], m.markers_C[3 * i + 2]);
    mk.n_C = Eigen::Vector3d(m.marker_normals_C[3 * i], m.marker_normals_C[3 * i + 1], m.marker_normals_C[3 * i + 2]);
    s.markers.push_back(mk);
  }
  s.marker_size = m.marker_size;
  return s;
}

sim_object_truth_t SceneTruthToMessage(const perception::SceneTruth& s, int64_t seq, int64_t utime) {
  sim_object_truth_t m;
  m.header.utime = utime;
  m.header.seq = seq;
  m.header.frame = "C";
  m.n_vertices = static_cast<int32_t>(s.mesh.vertices_C.size());
  m.n3 = 3 * m.n_vertices;
  for (const Eigen::Vector3f& v : s.mesh.vertices_C) m.vertices.insert(m.vertices.end(), {v.x(), v.y(), v.z()});
  m.n_triangles = static_cast<int32_t>(s.mesh.triangles.size());
  m.n_tri3 = 3 * m.n_triangles;
  for (const Eigen::Vector3i& t : s.mesh.triangles) m.triangles.insert(m.triangles.end(), {t[0], t[1], t[2]});
  m.n_markers = static_cast<int32_t>(s.markers.size());
  m.nm3 = 3 * m.n_markers;
  for (const perception::MarkerTruth& mk : s.markers) {
    m.marker_ids.push_back(mk.id);
    m.markers_C.insert(m.markers_C.end(), {mk.p_CM.x(), mk.p_CM.y(), mk.p_CM.z()});
    m.marker_normals_C.insert(m.marker_normals_C.end(), {mk.n_C.x(), mk.n_C.y(), mk.n_C.z()});
  }
  m.marker_size = s.marker_size;
  return m;
}

}  // namespace femservo
