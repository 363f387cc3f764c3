#pragma once
/// @file
/// The semantic checks of the messages that need no core to judge (for
/// LcmNode::Subscribe): frames, sizes that agree, indices in range, rigid
/// poses, unit normals. The wire check (fingerprint, lengths, finite
/// numbers) has run before. Shared by every process that reads these
/// messages, the viewer included; each returns the error, or nullopt.

#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/sim_object_truth_t.hpp"
#include "procs/runtime/lcm_node.h"

namespace femservo {

/// FEATURE_POINTS: frame C, n in [0, 1000], ids, valid and quality of n.
ValidationResult CheckFeaturePoints(const feature_points_t& m);

/// DEFORMATION_MODEL: frame C, n_features in [0, 1000], a known status, h in (0, 1) s.
ValidationResult CheckDeformationModel(const deformation_model_t& m);

/// ROBOT_STATE: frame B, X_CG and X_BG rigid.
ValidationResult CheckRobotState(const robot_state_t& m);

/// OBJECT_CLOUD: frame C, 1 to `max_points` points, n3 = 3 n.
ValidationResult CheckPointCloud(const point_cloud_t& m, int max_points);

/// SIM_OBJECT_TRUTH: lengths consistent (n3 = 3 n_vertices, ...), indices in
/// range, unit marker normals, 36h11 ids, marker_size in (0, 1) m when there
/// are markers.
ValidationResult CheckSimObjectTruth(const sim_object_truth_t& m);

}  // namespace femservo
