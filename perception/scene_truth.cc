#include "perception/scene_truth.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace femservo::perception {

void SurfaceMesh::Validate() const {
  const int n = static_cast<int>(vertices_C.size());
  for (size_t i = 0; i < vertices_C.size(); ++i) {
    if (!vertices_C[i].allFinite()) throw std::invalid_argument("vertex " + std::to_string(i) + " is not finite");
  }
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int idx = triangles[t][k];
      if (idx < 0 || idx >= n) {
        throw std::invalid_argument("triangle " + std::to_string(t) + " has vertex index " + std::to_string(idx) +
                                    " outside [0, " + std::to_string(n) + ")");
      }
    }
  }
}

void SceneTruth::Validate() const {
  mesh.Validate();
  if (!markers.empty() && !(std::isfinite(marker_size) && marker_size > 0.0)) {
    throw std::invalid_argument("marker_size " + std::to_string(marker_size) + " m must be > 0");
  }
  for (const MarkerTruth& m : markers) {
    if (!m.p_CM.allFinite() || !m.n_C.allFinite() || std::abs(m.n_C.norm() - 1.0) > 1e-3) {
      throw std::invalid_argument("marker " + std::to_string(m.id) + " has a non-finite position or a non-unit normal");
    }
  }
}

}  // namespace femservo::perception
