#pragma once
/// @file
/// Turns what the viewer received (InputSnapshot) into Foxglove messages on
/// the server's channels, all in the camera frame C (the page, or Foxglove
/// with the /femservo/tf/* transforms, shows them in B):
///
///   /femservo/mesh/topology  femservo.MeshTopology   surface triangles, once per topology (latched)
///   /femservo/mesh/nodes     foxglove.PointCloud     node positions + displacement + residual (binary)
///   /femservo/mesh           foxglove.SceneUpdate    the surface as a triangle list (for Foxglove)
///   /femservo/cloud          foxglove.PointCloud     OBJECT_CLOUD, decimated
///   /femservo/features       foxglove.SceneUpdate    measured, model, targets, error arrows
///   /femservo/frames         foxglove.SceneUpdate    gripper axes, camera frustum
///   /femservo/truth          foxglove.SceneUpdate    the true surface (simulation), a ghost
///   /femservo/tf/X_BC, X_CG  foxglove.FrameTransform
///   /femservo/status         femservo.ServoStatus    error, twist, states, fault reasons (plots)
///
/// Displacement is each node's distance from where it was in the first
/// FEM_STATE seen, carried rigidly with the gripper (X_CG now X_CG first^-1);
/// residual is a surface node's distance to the nearest (decimated) cloud point.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "procs/viewer/foxglove_server.h"
#include "procs/viewer/viewer_config.h"
#include "procs/viewer/viewer_inputs.h"

namespace femservo::viewer {

class ScenePublisher {
 public:
  /// Adds the channels to `server` (which must outlive this).
  ScenePublisher(const ViewerConfig& config, FoxgloveServer& server);

  /// Publishes what changed in `s`; `counters` are the viewer's own
  /// (rejected, dropped) for the status. Returns the messages published.
  int Publish(const InputSnapshot& s, int64_t rejected, int64_t dropped);
  /// Forgets the rest state (a log played again from its start).
  void Reset();

 private:
  void PublishMesh(const InputSnapshot& s);
  void PublishFeatures(const InputSnapshot& s);
  void PublishFrames(const InputSnapshot& s);
  void PublishTruth(const InputSnapshot& s);
  void PublishStatus(const InputSnapshot& s, int64_t rejected, int64_t dropped);
  void Send(uint32_t channel, int64_t utime, const std::string& payload);

  const ViewerConfig config_;
  FoxgloveServer& server_;
  uint32_t topology_, nodes_, mesh_, cloud_, features_, frames_, truth_, tf_bc_, tf_cg_, status_;
  std::vector<float> rest_x_;      // first FEM_STATE positions, C
  std::vector<double> rest_X_CG_;  // X_CG then (16, row-major)
  std::vector<float> cloud_xyz_;   // the newest decimated cloud
  int64_t last_truth_utime_ = 0;
  int published_ = 0;
};

}  // namespace femservo::viewer
