#include "perception/apriltag_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/detection/vpDetectorAprilTag.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "common/field_check.h"

namespace femservo::perception {
namespace {

constexpr double kPixelCentre = 0.5;

Eigen::Isometry3d ToEigen(const vpHomogeneousMatrix& m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) X.matrix()(r, c) = m[r][c];
  }
  return X;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Intersection of the diagonals 0-2 and 1-3: the image of the tag centre.
Eigen::Vector2d DiagonalCentre(const std::array<Eigen::Vector2d, 4>& c) {
  const Eigen::Vector2d d1 = c[2] - c[0], d2 = c[3] - c[1];
  const double den = Cross(d1, d2);
  if (std::abs(den) < 1e-9) return 0.25 * (c[0] + c[1] + c[2] + c[3]);
  const double t = Cross(c[1] - c[0], d2) / den;
  return c[0] + t * d1;
}

bool InsideConvexQuad(const std::array<Eigen::Vector2d, 4>& q, const Eigen::Vector2d& p) {
  int sign = 0;
  for (int i = 0; i < 4; ++i) {
    const double s = Cross(q[(i + 1) % 4] - q[i], p - q[i]);
    const int si = s > 0 ? 1 : (s < 0 ? -1 : 0);
    if (si == 0) continue;
    if (sign == 0) sign = si;
    else if (si != sign) return false;
  }
  return true;
}

/// The tag's pose from its corners through a distorted lens: the corners
/// undistorted to normalised points, then OpenCV's IPPE for squares (ViSP's
/// pose knows no Brown-Conrady lens). IPPE's square has corner 0 at
/// (-s/2, s/2, 0), then (s/2, s/2), (s/2, -s/2), (-s/2, -s/2) in ViSP's
/// corner order; ViSP's tag frame is that one turned half a turn about x.
bool PoseThroughLens(const std::array<Eigen::Vector2d, 4>& normalised, double size, Eigen::Isometry3d* X_CT) {
  const double h = 0.5 * size;
  const std::vector<cv::Point3d> object{{-h, h, 0.0}, {h, h, 0.0}, {h, -h, 0.0}, {-h, -h, 0.0}};
  std::vector<cv::Point2d> image;
  for (const Eigen::Vector2d& n : normalised) {
    if (!n.allFinite()) return false;
    image.emplace_back(n.x(), n.y());
  }
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object, image, cv::Matx33d::eye(), cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE)) {
    return false;
  }
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  X_CT->setIdentity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X_CT->matrix()(r, c) = R(r, c);
    X_CT->matrix()(r, 3) = tvec.at<double>(r);
  }
  X_CT->linear() = X_CT->linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return X_CT->matrix().allFinite();
}

}  // namespace

void AprilTagTrackerOptions::Validate() const { CheckFields(*this); }

bool AprilTagTrackerOptions::AllDistinct(const std::vector<int>& ids) {
  for (size_t i = 0; i < ids.size(); ++i) {
    if (std::count(ids.begin(), ids.begin() + static_cast<long>(i), ids[i]) > 0) return false;
  }
  return true;
}

struct AprilTagTracker::Impl {
  vpDetectorAprilTag detector{vpDetectorAprilTag::TAG_36h11, vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS};
  vpDetectorAprilTag fine{vpDetectorAprilTag::TAG_36h11, vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS};  // decimation 1
  vpImage<unsigned char> gray;
  cv::Mat gray_cv;
};

AprilTagTracker::AprilTagTracker(const AprilTagTrackerOptions& options)
    : options_((options.Validate(), options)), impl_(std::make_unique<Impl>()) {
  impl_->detector.setAprilTagQuadDecimate(static_cast<float>(options_.quad_decimate));
  impl_->detector.setAprilTagNbThreads(options_.threads);
  impl_->detector.setDisplayTag(false);
  impl_->fine.setAprilTagQuadDecimate(1.0f);
  impl_->fine.setAprilTagNbThreads(1);
  impl_->fine.setDisplayTag(false);
}

AprilTagTracker::~AprilTagTracker() = default;

std::vector<TagDetection> AprilTagTracker::Detect(const cv::Mat& rgb, const CameraIntrinsics& k, double tag_size) {
  return Detect(rgb, k, tag_size, false);
}

std::vector<TagDetection> AprilTagTracker::Detect(const cv::Mat& rgb, const CameraIntrinsics& k, double tag_size,
                                                  bool fine) {
  Impl& m = *impl_;
  vpDetectorAprilTag& detector = fine ? m.fine : m.detector;
  cv::cvtColor(rgb, m.gray_cv, cv::COLOR_RGB2GRAY);
  m.gray.resize(static_cast<unsigned>(m.gray_cv.rows), static_cast<unsigned>(m.gray_cv.cols));
  for (int y = 0; y < m.gray_cv.rows; ++y) std::memcpy(m.gray[y], m.gray_cv.ptr(y), static_cast<size_t>(m.gray_cv.cols));
  std::vector<TagDetection> out;
  if (!detector.detect(m.gray)) return out;
  const std::vector<int> ids = detector.getTagsId();
  std::map<int, int> count;
  for (int id : ids) count[id]++;
  // The AprilTag library puts pixel centres at (i + 0.5, j + 0.5); femservo
  // (as OpenCV) at (i, j). Corners are shifted back, and ViSP's pose, which
  // uses the library's corners, gets the principal point shifted alike.
  const vpCameraParameters cam(k.fx_px, k.fy_px, k.cx_px + kPixelCentre, k.cy_px + kPixelCentre);
  for (size_t i = 0; i < detector.getNbObjects() && i < ids.size(); ++i) {
    if (count[ids[i]] != 1) continue;
    const std::vector<vpImagePoint>& poly = detector.getPolygon(i);
    if (poly.size() != 4) continue;
    TagDetection t;
    t.id = ids[i];
    for (int c = 0; c < 4; ++c) {
      t.corners_px[c] = Eigen::Vector2d(poly[c].get_u() - kPixelCentre, poly[c].get_v() - kPixelCentre);
    }
    if (k.HasDistortion()) {
      // Straight lines of the tag are straight only without the lens: the
      // diagonals meet at the centre's image in normalised coordinates.
      std::array<Eigen::Vector2d, 4> n;
      for (int c = 0; c < 4; ++c) n[c] = k.Normalize(t.corners_px[c].x(), t.corners_px[c].y());
      const Eigen::Vector2d centre = DiagonalCentre(n);
      if (!centre.allFinite()) continue;
      t.centre_px = k.Project(Eigen::Vector3d(centre.x(), centre.y(), 1.0));
      if (tag_size > 0.0) t.has_pose = PoseThroughLens(n, tag_size, &t.X_CT);
      out.push_back(t);
      continue;
    }
    t.centre_px = DiagonalCentre(t.corners_px);
    if (tag_size > 0.0) {
      vpHomogeneousMatrix cMo;
      if (detector.getPose(i, tag_size, cam, cMo)) {
        t.X_CT = ToEigen(cMo);
        t.has_pose = t.X_CT.matrix().allFinite();
      }
    }
    out.push_back(t);
  }
  return out;
}

MarkerMeasurement AprilTagTracker::Measure(const TagDetection& tag, const RgbdImage& image) {
  MarkerMeasurement f;
  f.id = tag.id;
  const CameraIntrinsics& k = image.intrinsics;
  const double margin = options_.border_margin_px;
  double side = 1e9;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& c = tag.corners_px[i];
    if (c.x() < margin || c.y() < margin || c.x() > k.width_px - 1 - margin || c.y() > k.height_px - 1 - margin) {
      return f;  // partly out of the image
    }
    side = std::min(side, (tag.corners_px[(i + 1) % 4] - c).norm());
  }
  if (side < options_.min_side_px) return f;
  // Depth samples in the quad shrunk about its centre; median over the valid ones.
  std::array<Eigen::Vector2d, 4> inner;
  for (int i = 0; i < 4; ++i) inner[i] = tag.centre_px + options_.depth_region * (tag.corners_px[i] - tag.centre_px);
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  for (const Eigen::Vector2d& c : inner) {
    u0 = std::min(u0, c.x()), u1 = std::max(u1, c.x()), v0 = std::min(v0, c.y()), v1 = std::max(v1, c.y());
  }
  depth_samples_.clear();
  int total = 0;
  for (int v = std::max(0, static_cast<int>(std::ceil(v0))); v <= std::min(k.height_px - 1, static_cast<int>(v1)); ++v) {
    const uint16_t* d = image.depth.ptr<uint16_t>(v);
    for (int u = std::max(0, static_cast<int>(std::ceil(u0))); u <= std::min(k.width_px - 1, static_cast<int>(u1)); ++u) {
      if (!InsideConvexQuad(inner, Eigen::Vector2d(u, v))) continue;
      ++total;
      if (d[u] != 0) depth_samples_.push_back(d[u]);
    }
  }
  f.valid_depth_fraction = total > 0 ? static_cast<double>(depth_samples_.size()) / total : 0.0;
  const double size_factor = std::min(1.0, side / 30.0);
  if (total > 0 && f.valid_depth_fraction >= options_.min_valid_depth) {
    // Median-centred interquartile mean: as robust as the median to holes and
    // flying pixels, and not stuck on the depth quantisation steps.
    std::sort(depth_samples_.begin(), depth_samples_.end());
    const size_t n = depth_samples_.size(), lo = n / 4, hi = std::max(lo + 1, n - n / 4);
    double sum = 0.0;
    for (size_t i = lo; i < hi; ++i) sum += depth_samples_[i];
    const double z = image.depth_scale * sum / static_cast<double>(hi - lo);
    f.p_C = k.BackProject(tag.centre_px.x(), tag.centre_px.y(), z);
    f.source = FeatureSource::kDepth;
    f.quality = static_cast<float>(size_factor * f.valid_depth_fraction);
    if (tag.has_pose) {
      const double gap = (tag.X_CT.translation() - f.p_C).norm();
      if (gap > std::max(options_.max_pose_disagreement, 0.05 * z)) return MarkerMeasurement{tag.id};
    }
    f.valid = true;
  } else if (tag.has_pose) {
    f.p_C = tag.X_CT.translation();
    f.source = FeatureSource::kTagPose;
    f.quality = static_cast<float>(0.5 * size_factor);
    f.valid = true;
  }
  return f;
}

std::optional<TagDetection> AprilTagTracker::SearchNear(int id, const RgbdImage& image) {
  const auto seen = last_seen_.find(id);
  if (seen == last_seen_.end() || frame_ - seen->second.frame > options_.search_frames) return std::nullopt;
  // A square about where the tag was, search_radius tag sides each way, at
  // full resolution: small and far tags the decimated pass misses.
  const double half = options_.search_radius * seen->second.side + 8.0;
  const cv::Rect roi =
      cv::Rect(static_cast<int>(seen->second.centre.x() - half), static_cast<int>(seen->second.centre.y() - half),
               static_cast<int>(2 * half), static_cast<int>(2 * half)) &
      cv::Rect(0, 0, image.color.cols, image.color.rows);
  if (roi.width < 16 || roi.height < 16) return std::nullopt;
  CameraIntrinsics k = image.intrinsics;  // the crop's: the principal point moves, the lens stays
  k.cx_px -= roi.x;
  k.cy_px -= roi.y;
  k.width_px = roi.width;
  k.height_px = roi.height;
  for (TagDetection t : Detect(image.color(roi).clone(), k, options_.tag_size, true)) {
    if (t.id != id) continue;
    const Eigen::Vector2d shift(roi.x, roi.y);
    for (Eigen::Vector2d& c : t.corners_px) c += shift;
    t.centre_px += shift;
    ++found_by_search_;
    return t;
  }
  return std::nullopt;
}

std::vector<MarkerMeasurement> AprilTagTracker::Track(const RgbdImage& image) {
  ++frame_;
  const std::vector<TagDetection> tags = Detect(image.color, image.intrinsics, options_.tag_size);
  std::vector<MarkerMeasurement> out;
  out.reserve(options_.expected_ids.size());
  for (int id : options_.expected_ids) {
    const auto it = std::find_if(tags.begin(), tags.end(), [id](const TagDetection& t) { return t.id == id; });
    std::optional<TagDetection> tag;
    if (it != tags.end()) tag = *it;
    else if (options_.search_frames > 0) tag = SearchNear(id, image);
    if (!tag) {
      MarkerMeasurement lost;
      lost.id = id;
      out.push_back(lost);
      continue;
    }
    double side = 0.0;
    for (int c = 0; c < 4; ++c) side = std::max(side, (tag->corners_px[(c + 1) % 4] - tag->corners_px[c]).norm());
    last_seen_[id] = {tag->centre_px, side, frame_};
    out.push_back(Measure(*tag, image));
  }
  return out;
}

}  // namespace femservo::perception
