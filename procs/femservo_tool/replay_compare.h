#pragma once
/// @file
/// `femservo replay --rerun`: the outputs of freshly started processes, fed
/// the recorded session's inputs, compared with the outputs recorded in it.
///
/// Pairing says which fresh message answers which recorded one:
/// - GRIPPER_CMD (controller): same FEATURE_POINTS seq, same
///   DEFORMATION_MODEL seq and same task step = the same inputs. The controller is a function of
///   its inputs and task, so these pairs must be identical to the bit; they
///   are the "exact" part of the check. With fem_server re-run too, the model
///   seqs are the fresh fem_server's, so commands pair by FEATURE_POINTS seq
///   and order instead and are compared within tolerance.
/// - DEFORMATION_MODEL (fem_server): same OBJECT_CLOUD seq and the nearest
///   ROBOT_STATE stamp. The fresh model steps at other instants than the
///   recorded one (its tick phase and the cloud arrival times differ), so it
///   is compared within tolerance: feature positions, J_D, gamma, status.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "femservo/deformation_model_t.hpp"
#include "femservo/gripper_cmd_t.hpp"

namespace femservo::tool {

/// The messages of the compared channels, in order, decoded after the wire check.
struct ReplayOutputs {
  std::vector<gripper_cmd_t> commands;
  std::vector<deformation_model_t> models;
  std::map<int64_t, int32_t> steps;  ///< CONTROL_STATUS seq -> task step (same seq as its GRIPPER_CMD)
  int64_t rejected = 0;  ///< messages on those channels that failed the wire check

  /// Adds one raw message (other channels are ignored).
  void Add(const std::string& channel, const void* data, size_t size);
};

/// Reads the compared channels of an LCM log. Returns "" or why not.
std::string ReadReplayOutputs(const std::string& path, ReplayOutputs* out);

struct ReplayTolerance {
  double feature_m = 0.003;      ///< |x_f fresh - recorded|, max over features, p95 over pairs
  double jacobian_rel = 0.10;    ///< ||J_D fresh - recorded||_F / ||J_D recorded||_F, p95
  /// Commanded gripper path: max over the run of |sum (v fresh - v recorded) dt|
  /// (when not exact). Twists themselves differ more: gamma (eq. 22), a model
  /// velocity, changes by mm/s with the instant the model steps at.
  double path_m = 0.006;
  double min_paired = 0.5;       ///< fraction of the recorded messages that must find a pair
};

struct ChannelComparison {
  std::string channel;
  int recorded = 0;
  int fresh = 0;
  int paired = 0;             ///< fresh messages with a recorded counterpart
  int same_inputs = 0;        ///< pairs with exactly the same inputs (see above)
  int identical = 0;          ///< of those, bit-identical outputs
  int flag_mismatch = 0;      ///< pairs whose stop flag / status differ
  double p50 = 0, p95 = 0, max = 0;        ///< main deviation (m or m/s)
  double jacobian_p95 = 0;                 ///< DEFORMATION_MODEL only
  double path_max = 0;                     ///< GRIPPER_CMD: commanded path deviation, m
  double path_length = 0;                  ///< GRIPPER_CMD: length of the recorded commanded path, m
  bool exact_expected = false;             ///< same_inputs pairs must be identical
  std::vector<std::string> failures;       ///< empty: passed
};

/// GRIPPER_CMD pairs; `exact` when the models are the recorded ones (only the
/// controller re-run).
ChannelComparison CompareCommands(const ReplayOutputs& recorded, const ReplayOutputs& fresh, bool exact,
                                  const ReplayTolerance& tol);

/// DEFORMATION_MODEL pairs (fem_server re-run). Models still aligning (the
/// first second of either run) are left out.
ChannelComparison CompareModels(const std::vector<deformation_model_t>& recorded,
                                const std::vector<deformation_model_t>& fresh, const ReplayTolerance& tol);

/// One line per comparison, then the verdict; returns whether all passed.
bool PrintComparisons(const std::vector<ChannelComparison>& comparisons);

}  // namespace femservo::tool
