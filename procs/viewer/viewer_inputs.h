#pragma once
/// @file
/// What the viewer has received: the newest valid message of each channel it
/// shows, checked like every receiver checks (wire layout, then meaning) and
/// kept for the publisher. Fed by live LCM or by a log being played.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "femservo/control_status_t.hpp"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/fem_state_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/sim_object_truth_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/lcm_node.h"

namespace femservo::viewer {

/// The channels the viewer shows (it only subscribes).
const std::vector<std::string>& ViewedChannels();

/// The newest of each, and whether it changed since the previous Take().
struct InputSnapshot {
  template <class Msg>
  struct Latest {
    std::shared_ptr<const Msg> msg;
    bool changed = false;
  };
  Latest<fem_state_t> fem;
  /// The boundary triangles of the newest FEM_STATE topology, and its node count.
  std::shared_ptr<const std::vector<int32_t>> surface;
  int surface_nodes = 0;
  bool surface_changed = false;
  Latest<point_cloud_t> cloud;
  Latest<feature_points_t> features;
  Latest<task_t> task;  ///< the newest START
  Latest<deformation_model_t> model;
  Latest<control_status_t> status;
  Latest<robot_state_t> robot;
  Latest<sim_object_truth_t> truth;
};

class ViewerInputs {
 public:
  /// Checks and keeps one encoded message of `channel`. Returns "" when kept,
  /// else why it was rejected (the caller counts it).
  std::string Ingest(const std::string& channel, const void* data, size_t size);
  /// The newest of each channel; clears the changed flags.
  InputSnapshot Take();
  /// Forgets everything (a log played from its start again).
  void Clear();

 private:
  std::mutex mutex_;
  InputSnapshot latest_;
};

// The semantic checks, after the wire check (exposed for tests).
ValidationResult CheckFemState(const fem_state_t& m);
ValidationResult CheckCloud(const point_cloud_t& m);
ValidationResult CheckTask(const task_t& m);
ValidationResult CheckStatus(const control_status_t& m);
ValidationResult CheckTruth(const sim_object_truth_t& m);

}  // namespace femservo::viewer
