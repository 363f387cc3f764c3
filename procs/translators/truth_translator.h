#pragma once
/// @file
/// SIM_OBJECT_TRUTH (sim_object_truth_t) <-> perception::SceneTruth.

#include <cstdint>
#include <optional>
#include <string>

#include "femservo/sim_object_truth_t.hpp"
#include "perception/scene_truth.h"
#include "procs/translators/message_checks.h"

namespace femservo {

/// Converts a truth message. Throws std::invalid_argument with
/// CheckSimObjectTruth's error.
perception::SceneTruth SceneTruthFromMessage(const sim_object_truth_t& msg);

/// The message of a scene (header frame "C"), e.g. for fake publishers in tests.
sim_object_truth_t SceneTruthToMessage(const perception::SceneTruth& scene, int64_t seq, int64_t utime);

}  // namespace femservo
