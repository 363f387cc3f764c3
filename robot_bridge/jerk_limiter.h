#pragma once

#include "robot_bridge/panda_limits.h"

namespace femservo {
namespace bridge {

/// The commanded state of one joint: position (rad), velocity (rad/s),
/// acceleration (rad/s^2).
struct AxisState {
  double q{};
  double v{};
  double a{};
};

/// Limits of one joint (all > 0 except the position interval q_lo < q_hi).
struct AxisLimits {
  double q_lo{};
  double q_hi{};
  double v_max{};
  double a_max{};
  double j_max{};
};

/// Lowest and highest position and velocity seen over a stretch of motion.
struct AxisExtremes {
  double q_lo{}, q_hi{}, v_lo{}, v_hi{};
};

/// Advances `s` by a constant jerk `j` (rad/s^3) for `t` >= 0 seconds (exact
/// polynomial integration) and widens `ex` by the extremes of q and v over it.
void AdvanceConstantJerk(double j, double t, AxisState* s, AxisExtremes* ex);

/// The canonical stop of one joint from `s`: the jerk-limited, time-optimal
/// deceleration to rest (up to 3 phases: jerk -J to peak deceleration p <= A,
/// hold p, jerk +J to a = 0 exactly when v = 0). Its remainder from any
/// state on it is itself, which is what makes it a safe fallback.
struct StopPlan {
  double jerk[3]{};
  double duration[3]{};
  double peak_a{};  // rad/s^2, signed peak acceleration of the stop
  double total_duration() const { return duration[0] + duration[1] + duration[2]; }
};
StopPlan PlanStop(const AxisState& s, double a_max, double j_max);

/// Follows `plan` for `t` seconds from `s` (then holds at rest).
void FollowStop(const StopPlan& plan, double t, AxisState* s, AxisExtremes* ex);

/// Jerk-limited velocity tracker for the 7 Panda joints, with a hard safety
/// envelope. Each tick it moves the commanded state (q, v, a) of every joint
/// towards a velocity target and guarantees, for the whole commanded
/// trajectory (not only the samples):
///   q_lo <= q <= q_hi, |v| <= v_max, |a| <= a_max, |jerk| <= j_max,
/// and that from the end state the canonical stop (PlanStop) stays inside
/// these limits too (position limits respected including braking distance).
///
/// Law. f = v + a|a| / (2 J') is the velocity a joint reaches if it brings
/// its acceleration to zero at jerk J'. Each joint runs a time-optimal
/// S-curve on the gap g = v_target - f: it moves its acceleration at jerk
/// J' towards a_des = sign(g) min(A', sqrt(2 J' |g|), |g| / (2 h)) (the
/// last term, h the substep, removes the discrete-time limit cycle near the
/// target). Unsynchronised, (A', J') = (A, J) per joint. Synchronised (the
/// default), A'_i = alpha |g_i| and J'_i = kappa |g_i| with alpha, kappa the
/// largest values all joints allow, so that all joints follow scaled copies
/// of one S-curve and the joint velocity vector changes along a straight
/// line: the whole change is scaled uniformly when an acceleration or jerk
/// limit binds (a floor of 5 % of A, J lets a joint with a tiny gap shed its
/// acceleration).
///
/// Safety. The step towards a_des is taken only if the trajectory over the
/// substep (exact extremes of q and v) and the canonical stop from its end
/// stay inside the limits. Otherwise the closest acceptable acceleration
/// target between the stop's peak deceleration and a_des is found by
/// bisection; as the last resort the joint follows its canonical stop, which
/// keeps the envelope whenever it held at the start (its remainder from any
/// state on it is itself).
///
/// A tick of dt is integrated in substeps of at most `max_substep` (by
/// elapsed time: a late tick is integrated exactly, never skipped; a stall
/// beyond 2000 substeps uses longer substeps, still exact). Allocates
/// nothing, never throws.
class JerkLimiter {
 public:
  explicit JerkLimiter(const JointLimits& limits, double max_substep = 1e-3,
                       bool synchronised = true);

  /// Sets the commanded state to rest at q (e.g. the measured q at start-up
  /// or after a reflex). Returns false if q is outside the position limits
  /// (the state is still set; Step() then only brakes).
  bool Reset(const Eigen::Ref<const Vector7d>& q);

  /// Advances the commanded trajectory by dt (s, > 0) towards the velocity
  /// target (rad/s; non-finite entries are read as 0 and clamped to
  /// +-v_max). Non-positive or non-finite dt: nothing happens.
  void Step(const Eigen::Ref<const Vector7d>& dq_target, double dt);

  /// Brings every joint to rest along its canonical stop.
  void StepStop(double dt);

  const Vector7d& q() const { return q_; }
  const Vector7d& v() const { return v_; }
  const Vector7d& a() const { return a_; }
  /// True if v and a are exactly zero (reached through the canonical stop).
  bool at_rest() const;
  /// Time (s) the slowest joint needs to come to rest along its stop.
  double TimeToRest() const;
  /// True if the state satisfies the envelope (including stop distance).
  bool InsideEnvelope() const;
  const JointLimits& limits() const { return limits_; }
  /// Number of joint-substeps where the desired step was replaced
  /// (bisection or canonical stop) since construction.
  long interventions() const { return interventions_; }

 private:
  void Substep(const Vector7d& target, double h, bool stop_only);

  JointLimits limits_;
  AxisLimits axis_[7];
  double max_substep_;
  bool synchronised_;
  Vector7d q_, v_, a_;
  Vector7d j_used_;  // jerk scale of the last substep (synchronised law)
  long interventions_{0};
};

}  // namespace bridge
}  // namespace femservo
