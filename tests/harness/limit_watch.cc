#include "tests/harness/limit_watch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "procs/robot_bridge/bridge_process_config.h"

namespace femservo::testing {

LimitWatch::LimitWatch(const std::string& bridge_config_path) {
  const BridgeProcessConfig cfg = LoadConfig<BridgeProcessConfig>(bridge_config_path);
  limits_ = bridge::JointLimits::FromMargins(cfg.core.margins);
  workspace_ = cfg.core.workspace;
}

void LimitWatch::Violation(const std::string& what) {
  ++violation_count_;
  if (violations_.size() < 20) violations_.push_back("ROBOT_STATE seq " + std::to_string(current_seq_) + ": " + what);
}

void LimitWatch::Check(const robot_state_t& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++checked_;
  current_seq_ = s.header.seq;
  char text[200];
  for (int i = 0; i < 7; ++i) {
    const double vmax = limits_.dq_max(i);
    peak_v_ = std::max(peak_v_, std::abs(s.dq_cmd[i]) / vmax);
    if (!(std::abs(s.dq_cmd[i]) <= vmax * (1 + 1e-9))) {
      std::snprintf(text, sizeof(text), "joint %d commanded velocity %.4f rad/s beyond %.4f", i + 1, s.dq_cmd[i], vmax);
      Violation(text);
    }
    if (!(std::abs(s.dq[i]) <= 1.05 * vmax)) {
      std::snprintf(text, sizeof(text), "joint %d measured velocity %.4f rad/s beyond 1.05 x %.4f", i + 1, s.dq[i], vmax);
      Violation(text);
    }
    if (!(s.q[i] >= limits_.q_lo(i) && s.q[i] <= limits_.q_hi(i))) {
      std::snprintf(text, sizeof(text), "joint %d at %.4f rad, outside [%.4f, %.4f]", i + 1, s.q[i], limits_.q_lo(i),
                    limits_.q_hi(i));
      Violation(text);
    }
  }
  const Eigen::Vector3d p_BG(s.X_BG[3], s.X_BG[7], s.X_BG[11]);
  if (!workspace_.Contains(p_BG)) {
    std::snprintf(text, sizeof(text), "p_BG (%.4f, %.4f, %.4f) m outside the workspace box (tolerance %.3f m)", p_BG.x(),
                  p_BG.y(), p_BG.z(), workspace_.tolerance);
    Violation(text);
  }
  const double v = std::hypot(s.V_G_C[0], s.V_G_C[1], s.V_G_C[2]);
  const double w = std::hypot(s.V_G_C[3], s.V_G_C[4], s.V_G_C[5]);
  if (!(v <= 1.05 * limits_.v_max && w <= 1.05 * limits_.w_max)) {
    std::snprintf(text, sizeof(text), "gripper speed %.4f m/s, %.4f rad/s beyond 1.05 x (%.3f, %.3f)", v, w,
                  limits_.v_max, limits_.w_max);
    Violation(text);
  }
  // Mean acceleration over >= 10 ms (a state's utime is its publication, its
  // dq_cmd the last tick's, so single pairs would measure publication jitter).
  stale_since_ref_ = std::max(stale_since_ref_, s.period_max);
  if (!have_ref_ || s.header.seq <= ref_.header.seq) {
    ref_ = s;
    have_ref_ = true;
    stale_since_ref_ = s.period_max;
    return;
  }
  const double dt = 1e-6 * static_cast<double>(s.header.utime - ref_.header.utime);
  if (dt < 0.010) return;
  const double allowed_dt = dt + stale_since_ref_ + 0.001;
  for (int i = 0; i < 7; ++i) {
    const double dv = std::abs(s.dq_cmd[i] - ref_.dq_cmd[i]);
    const double amax = limits_.ddq_max(i);
    peak_a_ = std::max(peak_a_, dv / (amax * allowed_dt));
    if (!(dv <= amax * allowed_dt * (1 + 1e-6))) {
      std::snprintf(text, sizeof(text),
                    "joint %d commanded velocity changed %.4f rad/s in %.4f s (allowed %.4f s at %.3f rad/s^2)", i + 1,
                    dv, dt, allowed_dt, amax);
      Violation(text);
    }
  }
  ref_ = s;
  stale_since_ref_ = s.period_max;
}

int64_t LimitWatch::checked() {
  std::lock_guard<std::mutex> lock(mutex_);
  return checked_;
}

std::vector<std::string> LimitWatch::violations() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out = violations_;
  if (violation_count_ > static_cast<int64_t>(out.size())) {
    out.push_back("... " + std::to_string(violation_count_ - static_cast<int64_t>(out.size())) + " more");
  }
  return out;
}

double LimitWatch::peak_velocity_ratio() {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_v_;
}

double LimitWatch::peak_acceleration_ratio() {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_a_;
}

}  // namespace femservo::testing
