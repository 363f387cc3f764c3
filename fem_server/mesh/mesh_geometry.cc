#include "fem_server/mesh/mesh_geometry.h"

#include <Eigen/Geometry>
#include <cmath>

namespace femservo::fem {

double TetSignedVolume(const Eigen::Ref<const Eigen::Vector3d>& p_a,
                       const Eigen::Ref<const Eigen::Vector3d>& p_b,
                       const Eigen::Ref<const Eigen::Vector3d>& p_c,
                       const Eigen::Ref<const Eigen::Vector3d>& p_d) {
  const Eigen::Vector3d ab = p_b - p_a;
  const Eigen::Vector3d ac = p_c - p_a;
  const Eigen::Vector3d ad = p_d - p_a;
  return ab.dot(ac.cross(ad)) / 6.0;
}

double TetSignedVolume(const Eigen::Ref<const Eigen::Matrix3Xd>& p_MN, const TetMesh& mesh, int e) {
  return TetSignedVolume(p_MN.col(mesh.tets(0, e)), p_MN.col(mesh.tets(1, e)),
                         p_MN.col(mesh.tets(2, e)), p_MN.col(mesh.tets(3, e)));
}

double TetQuality(const Eigen::Ref<const Eigen::Vector3d>& p_a,
                  const Eigen::Ref<const Eigen::Vector3d>& p_b,
                  const Eigen::Ref<const Eigen::Vector3d>& p_c,
                  const Eigen::Ref<const Eigen::Vector3d>& p_d) {
  const double sum_l2 = (p_b - p_a).squaredNorm() + (p_c - p_a).squaredNorm() +
                        (p_d - p_a).squaredNorm() + (p_c - p_b).squaredNorm() +
                        (p_d - p_b).squaredNorm() + (p_d - p_c).squaredNorm();
  const double l_rms = std::sqrt(sum_l2 / 6.0);
  if (!(l_rms > 0.0)) return 0.0;
  // A regular tet of edge l has volume l^3 / (6 sqrt(2)).
  return 6.0 * std::sqrt(2.0) * TetSignedVolume(p_a, p_b, p_c, p_d) / (l_rms * l_rms * l_rms);
}

double MeshVolume(const TetMesh& mesh) {
  double volume = 0.0;
  for (int e = 0; e < mesh.num_tets(); ++e) {
    volume += TetSignedVolume(mesh.nodes, mesh, e);
  }
  return volume;
}

}  // namespace femservo::fem
