#include "procs/translators/feature_translator.h"

#include "procs/translators/frame_lineage.h"

namespace femservo {

feature_points_t FeaturesToMessage(const std::vector<perception::MarkerMeasurement>& features,
                                   const perception::RgbdImage& source, int64_t seq) {
  feature_points_t m;
  StampFromFrame(source, seq, &m);
  m.n = static_cast<int32_t>(features.size());
  m.n3 = 3 * m.n;
  for (const perception::MarkerMeasurement& f : features) {
    m.ids.push_back(f.id);
    const Eigen::Vector3d p = f.valid ? f.p_C : Eigen::Vector3d::Zero();
    m.p_C.insert(m.p_C.end(), {p.x(), p.y(), p.z()});
    m.valid.push_back(f.valid);
    m.quality.push_back(f.valid ? f.quality : 0.0f);
  }
  return m;
}

}  // namespace femservo
