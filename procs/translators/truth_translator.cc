#include "procs/translators/truth_translator.h"

#include <cmath>
#include <stdexcept>

namespace femservo {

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
