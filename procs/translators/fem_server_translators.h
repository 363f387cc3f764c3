#pragma once
/// @file
/// The fem_server's edge: ROBOT_STATE and OBJECT_CLOUD in (checks, and the
/// samples the tracked model steps on), DEFORMATION_MODEL and FEM_STATE out.
/// The wire check (fingerprint, lengths, finite numbers) has already run in
/// LcmNode; these are the semantic checks on top of it.

#include <cstdint>

#include "femservo/deformation_model_t.hpp"
#include "femservo/fem_state_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "procs/fem_server/tracked_model.h"
#include "procs/runtime/lcm_node.h"
#include "procs/translators/message_checks.h"

namespace femservo {

/// The sample of a checked ROBOT_STATE, received at `received` (s, this
/// process's clock).
RobotSample RobotSampleFromMessage(const robot_state_t& m, double received);

/// Fills `out` (reusing its storage) from a checked cloud received at
/// `received`.
void CloudSampleFromMessage(const point_cloud_t& m, double received, CloudSample* out);

/// The wire's deformation_model_t::STATUS_* of a model status.
int8_t StatusToWire(ModelStatus status);

/// Fills `m` (its header's seq and utime excepted) from the last step.
/// J_D, gamma, J_S, x_f and X_CG are all of the step's start state (the
/// state it was linearised at; stamp the header with the step's time). A step that is not valid sends zeros in J_D,
/// gamma and J_S, never a non-finite number.
void DeformationModelToMessage(const TrackedModel& model, const StepReport& report, const RobotSample& robot,
                               double step_time, deformation_model_t* m);

/// Fills `m` (header seq and utime excepted) with the node positions and
/// velocities; the tetrahedra too when `with_tets`.
void FemStateToMessage(const TrackedModel& model, bool with_tets, fem_state_t* m);

}  // namespace femservo
