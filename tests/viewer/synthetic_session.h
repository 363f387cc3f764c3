#pragma once
/// @file
/// A synthetic session for the viewer's tests: a 450-node box mesh (9 x 10 x 5
/// nodes, 5 tetrahedra per cell) bending over time, a cloud of its top face,
/// two features with targets, the model's features, CONTROL_STATUS and
/// ROBOT_STATE — every channel the viewer shows, with known sizes.

#include <cstdint>
#include <string>

#include "femservo/control_status_t.hpp"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/fem_state_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/task_t.hpp"

namespace femservo::testing {

struct SyntheticSession {
  static constexpr int kNodes = 450;
  int cloud_points = 12000;

  fem_state_t FemState(int64_t utime, int64_t seq, bool with_tets) const;
  point_cloud_t Cloud(int64_t utime, int64_t seq) const;
  feature_points_t Features(int64_t utime, int64_t seq) const;
  task_t Task(int64_t utime) const;
  deformation_model_t Model(int64_t utime, int64_t seq) const;
  control_status_t Status(int64_t utime, int64_t seq) const;
  robot_state_t Robot(int64_t utime, int64_t seq) const;

  /// Writes `seconds` of the session to an .lcmlog (FEM_STATE and clouds at
  /// 30 Hz, the rest at 30-100 Hz); throws std::runtime_error when it cannot.
  void WriteLog(const std::string& path, double seconds) const;
};

/// Encodes any LCM message.
template <class Msg>
std::string EncodeMessage(const Msg& m) {
  std::string b(static_cast<size_t>(m.getEncodedSize()), '\0');
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

}  // namespace femservo::testing
