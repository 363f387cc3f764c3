#pragma once
/// @file
/// fem_server.yaml: the model (object), its step, the tracking forces, the
/// start-up alignment and the input checks. Every key is optional.
///
///   object: {...}              # the model's object (procs/fem_common/object_config.h); default foam_block.msh, 50 kPa
///   rate: 30                   # Hz, model steps per second; h = 1 / rate (default: the camera's 30 Hz)
///   object_jacobians: true     # J_D, gamma, J_S of the object alone at the tracked state (a second linearisation)
///   compute_J_S: true          # also the quasi-static Jacobian (eq. 11): the quasi-static law and the controller's feasibility check use it; false sends it all zero (J_S costs about 10 % of the step)
///   tracking:                  # paper III-B; see fem_server/tracking/tracking_params.h for each key
///     stiffness: 20            # N/m per correspondence of weight 1
///     damping: 0.05            # N s/m per tracked node
///     ...
///   alignment:                 # rigid ICP of the model onto the first clouds, before the gripper holds it
///     enabled: true
///     timeout: 3.0             # s: then the model starts where X_GM put it, with a warning
///     max_rms: 0.004           # m: alignment accepted when the pairs' RMS is below this
///     max_distance: 0.06       # m: the largest misplacement it recovers
///     trim_fraction: 0.1       # the longest share of ICP pairs ignored (side faces, depth edges)
///   compensate_cloud_motion: true  # move each cloud with the gripper from its frame's exposure to the step
///   untracked_after: 0.3       # s without a usable cloud: DEFORMATION_MODEL says STATUS_UNTRACKED
///   cloud_max_age: 0.5         # s: a cloud older than the newest ROBOT_STATE by this is stale (sender stamps)
///   cloud_max_points: 400000   # a cloud with more points is rejected (VGA gives at most 307,200)
///   robot_state_timeout: 0.25  # s without ROBOT_STATE: the model holds the gripper still and is invalid
///   max_node_speed: 5.0        # m/s: faster nodes mean the step blew up; the last good state is restored
///   fem_state_rate: 5          # Hz, FEM_STATE (node positions) for viewers and logs

#include "fem_server/tracking/rigid_alignment.h"
#include "fem_server/tracking/tracking_params.h"
#include "procs/fem_common/object_config.h"

namespace femservo {

struct AlignmentConfig {
  bool enabled = true;
  double timeout = 3.0;
  double max_rms = 0.004;
  fem::RigidAlignmentParams icp = PerStepIcp();
  /// ICP runs once per model step while aligning: fewer iterations per
  /// call. Trimming the longest 10 % of pairs: segmented clouds carry points
  /// of grazing side faces and depth edges that the model's visible surface
  /// lacks; untrimmed, they held a 2.9 cm misplacement at 9 mm in the
  /// pipeline test, trimmed it is within 5 mm in 0.1-0.3 s.
  static fem::RigidAlignmentParams PerStepIcp() {
    fem::RigidAlignmentParams p;
    p.max_iterations = 30;
    p.trim_fraction = 0.1;
    return p;
  }
};

struct FemServerConfig {
  ObjectConfig object;
  double rate = 30.0;
  bool compute_J_S = true;
  /// J_D, gamma, J_S of the object alone at the tracked state after each
  /// step (a second linearisation, without the tracking springs), stamped
  /// one step ahead. false: those of the tracking step itself, whose A_D
  /// holds h^2 K_ext: the springs that hold the model to the cloud make a
  /// free object look pinned (J_D of a free block's far feature ~0.1-0.4
  /// instead of ~1), and the dynamic law then ran away in the simulator.
  bool object_jacobians = true;
  /// Where gamma (eq. 22) comes from, with object_jacobians:
  /// "tracking": the tracking step's (its A_D holds the springs, its b_D
  /// their pull toward the cloud); "object": the object alone at the tracked
  /// state (no tracking force at all); "held": the object alone, with the
  /// tracking springs' forces at that state kept as constant loads but not
  /// their stiffness or damping: the cloud's hold on the shape stays (no
  /// phantom return to the softer model's rest shape), the springs do not
  /// pin the object.
  std::string gamma_from = "held";
  fem::TrackingParams tracking;
  AlignmentConfig alignment;
  /// The cloud is ~50-100 ms old when the model steps (exposure, transfer,
  /// segmentation); the gripper has moved on. Moving the cloud rigidly with
  /// the gripper over that time (X_CG(step) X_CG(exposure)^-1, poses from
  /// ROBOT_STATE) removes most of the lag for an object carried by it.
  bool compensate_cloud_motion = true;
  double untracked_after = 0.3;
  double cloud_max_age = 0.5;
  int cloud_max_points = 400000;
  double robot_state_timeout = 0.25;
  double max_node_speed = 5.0;
  double fem_state_rate = 5.0;

  void Read(ConfigNode& n);
  void Validate() const;
};

}  // namespace femservo
