#pragma once
/// @file
/// fem_server.yaml: the model (object), its step, the tracking forces, the
/// start-up alignment and the input checks. Every key is optional;
/// `femservo_fem_server --print-config` prints them all with their defaults,
/// docs and bounds.

#include "common/name_value.h"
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

  /// The ICP's keys (max_iterations, ...) stand beside the others.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(enabled).Doc("rigid ICP of the model onto the first clouds"));
    a->Visit(FEMSERVO_NVP(timeout).Doc("s: then the model starts where X_GM put it, with a warning").Range(0.0, 60.0));
    a->Visit(FEMSERVO_NVP(max_rms).Doc("m: accepted when the pairs' RMS is below this").Range(1e-4, 0.05));
    icp.Serialize(a);
  }
};

struct FemServerConfig {
  ObjectConfig object;
  double rate = 30.0;
  /// 1, or 2: FemData's helper thread runs half the element pass and one
  /// lane of each factorisation and solve (fem_data.h), for a host that
  /// gives fem_server a second core. On a host whose other core is busy, 2
  /// only adds hand-over waits.
  int threads = 1;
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

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(FEMSERVO_NVP(object).Doc("the model's object"));
    a->Visit(FEMSERVO_NVP(rate).Doc("Hz, model steps per second; h = 1 / rate").Range(1.0, 1000.0));
    a->Visit(FEMSERVO_NVP(threads).Doc("1, or 2 for a helper thread on a second free core").Range(1, 2));
    a->Visit(FEMSERVO_NVP(compute_J_S).Doc("the quasi-static Jacobian (eq. 11) too (false: sent all zero)"));
    a->Visit(FEMSERVO_NVP(object_jacobians).Doc("J_D, gamma, J_S of the object alone at the tracked state"));
    a->Visit(FEMSERVO_NVP(gamma_from).Doc("where gamma (eq. 22) comes from").OneOf({"tracking", "object", "held"}));
    a->Visit(FEMSERVO_NVP(tracking).Doc("the tracking forces (paper III-B)"));
    a->Visit(FEMSERVO_NVP(alignment).Doc("before the gripper holds the object"));
    a->Visit(
        FEMSERVO_NVP(compensate_cloud_motion).Doc("move each cloud with the gripper from its exposure to the step"));
    a->Visit(FEMSERVO_NVP(untracked_after).Doc("s without a usable cloud: STATUS_UNTRACKED").Range(0.01, 10.0));
    a->Visit(FEMSERVO_NVP(cloud_max_age)
                 .Doc("s: a cloud older than the newest ROBOT_STATE by this is stale")
                 .Range(0.01, 10.0));
    a->Visit(FEMSERVO_NVP(cloud_max_points).Doc("a cloud with more points is rejected").Range(10, 1e7));
    a->Visit(FEMSERVO_NVP(robot_state_timeout).Doc("s without ROBOT_STATE: the model is invalid").Range(0.01, 10.0));
    a->Visit(FEMSERVO_NVP(max_node_speed).Doc("m/s: faster nodes mean the step blew up").Range(0.01, 1000.0));
    a->Visit(FEMSERVO_NVP(fem_state_rate).Doc("Hz, FEM_STATE (node positions) for viewers and logs").Range(0.0, 100.0));
  }
};

}  // namespace femservo
