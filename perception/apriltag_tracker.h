#pragma once
/// @file
/// AprilTag 36h11 feature points: ViSP's detector on the colour image, each
/// tag centre in 3D from the aligned depth (robust mean of the depth over the
/// central part of the tag, holes ignored, at the image of the tag centre) or,
/// when depth is missing, from the tag pose. ViSP is kept out of this header.

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/name_value.h"
#include "perception/camera_intrinsics.h"
#include "perception/rgbd_image.h"

namespace femservo::perception {

struct AprilTagTrackerOptions {
  double tag_size = 0.03;             ///< m, black border to black border
  std::vector<int> expected_ids;      ///< reported every frame, invalid when not measured
  double quad_decimate = 1.5;         ///< AprilTag quad decimation (>= 1): 1.5 is 10x faster than 1 here, as precise (edges are refined at full resolution)
  int threads = 1;                    ///< detector threads
  double depth_region = 0.8;          ///< side of the centred square sampled for depth, fraction of the tag side
  double min_valid_depth = 0.3;       ///< least fraction of that region with depth for a depth measurement
  int border_margin_px = 3;           ///< a tag this close to the image border is partly seen: invalid
  double min_side_px = 10.0;          ///< smaller tags are too uncertain: invalid
  double max_pose_disagreement = 0.02;  ///< m (and 5 % of z): depth vs tag-pose centre; beyond, invalid
  int search_frames = 30;               ///< frames after a tag was last seen in which a miss is searched for again
  double search_radius = 2.0;           ///< tag sides around where it was last seen, searched at full resolution

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(expected_ids).Doc("36h11 ids reported every frame, invalid when not measured").Range(0, 586));
    a->Check(AllDistinct(expected_ids), "expected_ids", "an id is listed twice");
    a->Visit(FEMSERVO_NVP(tag_size).Doc("m, black border to black border").Range(0.005, 0.5));
    a->Visit(
        FEMSERVO_NVP(quad_decimate).Doc("AprilTag decimation (1.5: 10x faster than 1, as precise)").Range(1.0, 8.0));
    a->Visit(FEMSERVO_NVP(threads).Range(1, 16));
    a->Visit(FEMSERVO_NVP(depth_region).Doc("fraction of the tag side sampled for depth").Range(0.05, 1.0));
    a->Visit(FEMSERVO_NVP(min_valid_depth)
                 .Doc("least fraction of it with depth, else the tag pose is used")
                 .Range(0.01, 1.0));
    a->Visit(
        FEMSERVO_NVP(border_margin_px).Doc("px: a tag this close to the border is partly seen, invalid").Range(0, 100));
    a->Visit(FEMSERVO_NVP(min_side_px).Doc("px: smaller tags are too uncertain, invalid").Range(0.0, 1000.0));
    a->Visit(FEMSERVO_NVP(max_pose_disagreement).Doc("m: depth vs tag-pose centre; beyond, invalid").Range(0.001, 1.0));
    a->Visit(FEMSERVO_NVP(search_frames)
                 .Doc("frames after a tag was last seen in which a miss is searched again at full resolution "
                      "around it (0: never)")
                 .Range(0, 10000));
    a->Visit(FEMSERVO_NVP(search_radius).Doc("tag sides around its last place that are searched").Range(0.5, 20.0));
  }
  /// Throws std::invalid_argument naming the bad value.
  void Validate() const;
  static bool AllDistinct(const std::vector<int>& ids);
};

/// One detected tag.
struct TagDetection {
  int id = -1;
  std::array<Eigen::Vector2d, 4> corners_px;  ///< ViSP's corner order
  Eigen::Vector2d centre_px;                  ///< intersection of the diagonals
  Eigen::Isometry3d X_CT = Eigen::Isometry3d::Identity();  ///< tag pose in C (ViSP's tag frame, origin at the centre)
  bool has_pose = false;
};

/// How a feature point was measured.
enum class FeatureSource { kNone, kDepth, kTagPose };

/// One expected marker's centre (a feature point) measured in one frame, with
/// how it was measured. Named apart from control::FeatureMeasurement, which is
/// a whole FEATURE_POINTS message as the controller receives it (the ids,
/// positions and validity of every point, with their receipt time): perception
/// and the controller are independent cores and share no type; the LCM
/// translators in procs/ turn a list of these into that message.
struct MarkerMeasurement {
  int id = -1;
  Eigen::Vector3d p_C = Eigen::Vector3d::Zero();  ///< m, tag centre in C; meaningless when !valid
  bool valid = false;
  float quality = 0.0f;   ///< [0, 1]: apparent size factor x fraction of valid depth (x 0.5 from the pose alone)
  FeatureSource source = FeatureSource::kNone;
  double valid_depth_fraction = 0.0;
};

class AprilTagTracker {
 public:
  /// Throws std::invalid_argument for bad options.
  explicit AprilTagTracker(const AprilTagTrackerOptions& options);
  ~AprilTagTracker();
  AprilTagTracker(const AprilTagTracker&) = delete;
  AprilTagTracker& operator=(const AprilTagTracker&) = delete;

  /// All tags in an RGB CV_8UC3 image, with their pose for `tag_size` (m)
  /// when tag_size > 0. Tags whose id appears twice are dropped (ambiguous).
  std::vector<TagDetection> Detect(const cv::Mat& rgb, const CameraIntrinsics& intrinsics, double tag_size);

  /// One measurement per expected id, in the order of options().expected_ids.
  /// A tag the decimated pass misses is searched for again at full
  /// resolution around where it was last seen (search_frames,
  /// search_radius). A tag not detected, detected twice, near the border,
  /// too small, without depth and pose, or whose depth and pose disagree is
  /// invalid.
  std::vector<MarkerMeasurement> Track(const RgbdImage& image);

  const AprilTagTrackerOptions& options() const { return options_; }
  /// Tags found by the full-resolution search since construction.
  int64_t found_by_search() const { return found_by_search_; }

 private:
  struct Impl;
  struct LastSeen {
    Eigen::Vector2d centre;
    double side = 0.0;  // px, the longest
    int64_t frame = 0;
  };
  std::vector<TagDetection> Detect(const cv::Mat& rgb, const CameraIntrinsics& intrinsics, double tag_size, bool fine);
  std::optional<TagDetection> SearchNear(int id, const RgbdImage& image);
  MarkerMeasurement Measure(const TagDetection& tag, const RgbdImage& image);

  AprilTagTrackerOptions options_;
  std::unique_ptr<Impl> impl_;
  std::vector<uint16_t> depth_samples_;
  std::map<int, LastSeen> last_seen_;
  int64_t frame_ = 0;
  int64_t found_by_search_ = 0;
};

}  // namespace femservo::perception
