#include "procs/translators/cloud_translator.h"

#include "procs/translators/frame_lineage.h"

namespace femservo {

point_cloud_t CloudToMessage(const std::vector<Eigen::Vector3f>& points_C, const perception::RgbdImage& source,
                             int64_t seq) {
  point_cloud_t m;
  StampFromFrame(source, seq, &m);
  m.n = static_cast<int32_t>(points_C.size());
  m.n3 = 3 * m.n;
  m.xyz.resize(static_cast<size_t>(m.n3));
  for (size_t i = 0; i < points_C.size(); ++i) {
    m.xyz[3 * i] = points_C[i].x();
    m.xyz[3 * i + 1] = points_C[i].y();
    m.xyz[3 * i + 2] = points_C[i].z();
  }
  return m;
}

std::vector<Eigen::Vector3f> CloudFromMessage(const point_cloud_t& m) {
  std::vector<Eigen::Vector3f> out(static_cast<size_t>(m.n));
  for (int i = 0; i < m.n; ++i) out[i] = Eigen::Vector3f(m.xyz[3 * i], m.xyz[3 * i + 1], m.xyz[3 * i + 2]);
  return out;
}

}  // namespace femservo
