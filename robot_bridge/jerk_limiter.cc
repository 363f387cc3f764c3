#include "robot_bridge/jerk_limiter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace femservo {
namespace bridge {
namespace {

constexpr double kTol = 1e-9;          // absolute slack of the envelope checks
constexpr int kMaxSubsteps = 2000;     // a stall longer than 2 s uses larger substeps
constexpr int kBisections = 10;

AxisExtremes At(const AxisState& s) { return {s.q, s.q, s.v, s.v}; }

void Widen(double q, double v, AxisExtremes* ex) {
  ex->q_lo = std::min(ex->q_lo, q);
  ex->q_hi = std::max(ex->q_hi, q);
  ex->v_lo = std::min(ex->v_lo, v);
  ex->v_hi = std::max(ex->v_hi, v);
}

bool Inside(const AxisExtremes& ex, const AxisLimits& L) {
  return ex.q_lo >= L.q_lo - kTol && ex.q_hi <= L.q_hi + kTol && ex.v_lo >= -L.v_max - kTol &&
         ex.v_hi <= L.v_max + kTol;
}

// Jerk +-J towards a_target until it is reached, then jerk 0, for h seconds.
void AccelerationStep(double a_target, double h, double j_max, AxisState* s, AxisExtremes* ex) {
  const double da = a_target - s->a;
  const double t1 = std::min(h, std::abs(da) / j_max);
  AdvanceConstantJerk(da >= 0.0 ? j_max : -j_max, t1, s, ex);
  if (t1 >= h) return;
  s->a = a_target;  // exact by construction; removes rounding
  AdvanceConstantJerk(0.0, h - t1, s, ex);
}

// The stop from s stays inside the limits.
bool StopInside(const AxisState& s, const AxisLimits& L) {
  const StopPlan plan = PlanStop(s, L.a_max, L.j_max);
  AxisState copy = s;
  AxisExtremes ex = At(s);
  FollowStop(plan, plan.total_duration(), &copy, &ex);
  return Inside(ex, L);
}

// One substep towards a_target with jerk magnitude j (<= L.j_max); taken
// only if it and the stop from its end stay inside the limits.
bool TryStep(double a_target, double h, double j, const AxisLimits& L, AxisState* s) {
  AxisState next = *s;
  AxisExtremes ex = At(*s);
  AccelerationStep(a_target, h, j, &next, &ex);
  if (!Inside(ex, L) || !StopInside(next, L)) return false;
  *s = next;
  return true;
}

}  // namespace

void AdvanceConstantJerk(double j, double t, AxisState* s, AxisExtremes* ex) {
  if (!(t > 0.0)) return;
  const double q0 = s->q, v0 = s->v, a0 = s->a;
  auto q_at = [&](double tau) {
    return q0 + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0));
  };
  // Interior extremum of v where a(tau) = 0.
  if (j != 0.0) {
    const double tau = -a0 / j;
    if (tau > 0.0 && tau < t) Widen(q_at(tau), v0 + tau * (a0 + tau * j / 2.0), ex);
  }
  // Interior extrema of q where v(tau) = 0.
  if (j != 0.0) {
    const double disc = a0 * a0 - 2.0 * j * v0;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      for (double tau : {(-a0 - r) / j, (-a0 + r) / j}) {
        if (tau > 0.0 && tau < t) Widen(q_at(tau), 0.0, ex);
      }
    }
  } else if (a0 != 0.0) {
    const double tau = -v0 / a0;
    if (tau > 0.0 && tau < t) Widen(q_at(tau), 0.0, ex);
  }
  s->q = q_at(t);
  s->v = v0 + t * (a0 + t * j / 2.0);
  s->a = a0 + j * t;
  Widen(s->q, s->v, ex);
}

StopPlan PlanStop(const AxisState& s, double a_max, double j_max) {
  // Mirror so that the joint has to decelerate (f >= 0).
  const double f = s.v + s.a * std::abs(s.a) / (2.0 * j_max);
  const double sigma = f >= 0.0 ? 1.0 : -1.0;
  const double v = sigma * s.v;
  const double a = std::clamp(sigma * s.a, -a_max, a_max);
  double p = std::sqrt(std::max(0.0, j_max * v + 0.5 * a * a));
  p = std::max(p, -a);
  StopPlan plan;
  plan.jerk[0] = -sigma * j_max;
  plan.jerk[1] = 0.0;
  plan.jerk[2] = sigma * j_max;
  if (p > a_max) {
    plan.duration[0] = (a + a_max) / j_max;
    plan.duration[1] = std::max(0.0, (v + a * a / (2.0 * j_max) - a_max * a_max / j_max) / a_max);
    plan.duration[2] = a_max / j_max;
    p = a_max;
  } else {
    plan.duration[0] = (a + p) / j_max;
    plan.duration[2] = p / j_max;
  }
  plan.duration[0] = std::max(0.0, plan.duration[0]);
  plan.peak_a = -sigma * p;
  return plan;
}

void FollowStop(const StopPlan& plan, double t, AxisState* s, AxisExtremes* ex) {
  for (int k = 0; k < 3 && t > 0.0; ++k) {
    const double d = std::min(t, plan.duration[k]);
    if (k == 1) s->a = plan.peak_a;  // the hold phase is at the peak exactly
    AdvanceConstantJerk(plan.jerk[k], d, s, ex);
    t -= d;
  }
  if (t > 0.0 || (t == 0.0 && plan.total_duration() == 0.0)) {
    // The plan is complete: the joint is at rest up to rounding.
    s->v = 0.0;
    s->a = 0.0;
  }
}

JerkLimiter::JerkLimiter(const JointLimits& limits, double max_substep, bool synchronised)
    : limits_(limits), max_substep_(max_substep), synchronised_(synchronised) {
  for (int i = 0; i < 7; ++i) {
    axis_[i] = {limits.q_lo(i), limits.q_hi(i), limits.dq_max(i), limits.ddq_max(i),
                limits.dddq_max(i)};
  }
  q_ = 0.5 * (limits.q_lo + limits.q_hi);
  j_used_ = limits.dddq_max;
  v_.setZero();
  a_.setZero();
}

bool JerkLimiter::Reset(const Eigen::Ref<const Vector7d>& q) {
  q_ = q;
  j_used_ = limits_.dddq_max;
  v_.setZero();
  a_.setZero();
  return InsideEnvelope();
}

bool JerkLimiter::at_rest() const {
  // Exact: the canonical stop ends at exactly zero (FollowStop), so a state
  // that reads as "at rest" can be reset without a jump in v or a.
  return v_.isZero(0.0) && a_.isZero(0.0);
}

double JerkLimiter::TimeToRest() const {
  double t = 0.0;
  for (int i = 0; i < 7; ++i) {
    const StopPlan plan = PlanStop({q_(i), v_(i), a_(i)}, axis_[i].a_max, axis_[i].j_max);
    t = std::max(t, plan.total_duration());
  }
  return t;
}

bool JerkLimiter::InsideEnvelope() const {
  for (int i = 0; i < 7; ++i) {
    const AxisState s{q_(i), v_(i), a_(i)};
    if (!Inside(At(s), axis_[i]) || std::abs(s.a) > axis_[i].a_max + kTol ||
        !StopInside(s, axis_[i])) {
      return false;
    }
  }
  return true;
}

void JerkLimiter::Step(const Eigen::Ref<const Vector7d>& dq_target, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  Vector7d target;
  for (int i = 0; i < 7; ++i) {
    const double t = std::isfinite(dq_target(i)) ? dq_target(i) : 0.0;
    target(i) = std::clamp(t, -axis_[i].v_max, axis_[i].v_max);
  }
  const int n = std::min(kMaxSubsteps, static_cast<int>(std::ceil(dt / max_substep_ - 1e-9)));
  const double h = dt / std::max(1, n);
  for (int k = 0; k < std::max(1, n); ++k) Substep(target, h, false);
}

void JerkLimiter::StepStop(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  const Vector7d zero = Vector7d::Zero();
  const int n = std::min(kMaxSubsteps, static_cast<int>(std::ceil(dt / max_substep_ - 1e-9)));
  const double h = dt / std::max(1, n);
  for (int k = 0; k < std::max(1, n); ++k) Substep(zero, h, true);
}

void JerkLimiter::Substep(const Vector7d& target, double h, bool stop_only) {
  // Law (see the header): per joint, a time-optimal S-curve on the gap
  // g = target - f under limits (A', J'). Unsynchronised, (A', J') = (A, J).
  // Synchronised, A'_i = alpha |g_i| and J'_i = kappa |g_i| with alpha,
  // kappa the largest values every joint allows: all joints then follow
  // scaled copies of one S-curve, so the change of the joint velocity
  // vector keeps its direction. A floor of kFloor (A, J) keeps a joint with
  // a tiny gap able to shed its acceleration.
  constexpr double kFloor = 0.05;
  double a_lim[7], j_lim[7], gap[7];
  double alpha = std::numeric_limits<double>::infinity(), kappa = alpha;
  // The gaps are measured with the jerk scale of the previous substep, so
  // that a motion that is already a scaled copy stays one.
  for (int i = 0; i < 7; ++i) {
    const AxisLimits& L = axis_[i];
    const double f = v_(i) + a_(i) * std::abs(a_(i)) / (2.0 * j_used_(i));
    const double g = std::abs(target(i) - f);
    if (g > 1e-12) {
      alpha = std::min(alpha, L.a_max / g);
      kappa = std::min(kappa, L.j_max / g);
    }
  }
  for (int i = 0; i < 7; ++i) {
    const AxisLimits& L = axis_[i];
    a_lim[i] = L.a_max;
    j_lim[i] = L.j_max;
    if (synchronised_ && std::isfinite(alpha)) {
      const double f = v_(i) + a_(i) * std::abs(a_(i)) / (2.0 * j_used_(i));
      const double g = std::abs(target(i) - f);
      a_lim[i] = std::clamp(alpha * g, kFloor * L.a_max, L.a_max);
      j_lim[i] = std::clamp(kappa * g, kFloor * L.j_max, L.j_max);
    }
    const double f = v_(i) + a_(i) * std::abs(a_(i)) / (2.0 * j_lim[i]);
    gap[i] = target(i) - f;
    j_used_(i) = j_lim[i];
  }
  for (int i = 0; i < 7; ++i) {
    const AxisLimits& L = axis_[i];
    AxisState s{q_(i), v_(i), a_(i)};
    const StopPlan plan = PlanStop(s, L.a_max, L.j_max);
    if (stop_only) {
      AxisExtremes ex = At(s);
      FollowStop(plan, h, &s, &ex);
    } else {
      // Time-optimal S-curve acceleration, and at most gap / (2 h) so that
      // one substep cannot overshoot the gap (no limit cycle of size J h).
      const double g = std::abs(gap[i]);
      const double a_mag = std::min({a_lim[i], std::sqrt(2.0 * j_lim[i] * g), g / (2.0 * h)});
      const double a_des = std::copysign(a_mag, gap[i]);
      if (!TryStep(a_des, h, j_lim[i], L, &s)) {
        ++interventions_;
        // Largest step towards a_des from the stop's own peak that stays inside.
        AxisState probe = s;
        if (TryStep(plan.peak_a, h, L.j_max, L, &probe)) {
          double lo = 0.0, hi = 1.0;
          AxisState best = probe;
          for (int k = 0; k < kBisections; ++k) {
            const double mid = 0.5 * (lo + hi);
            AxisState trial = s;
            if (TryStep(plan.peak_a + mid * (a_des - plan.peak_a), h, L.j_max, L, &trial)) {
              lo = mid;
              best = trial;
            } else {
              hi = mid;
            }
          }
          s = best;
        } else {
          AxisExtremes ex = At(s);
          FollowStop(plan, h, &s, &ex);
        }
      }
    }
    q_(i) = s.q;
    v_(i) = s.v;
    a_(i) = s.a;
  }
}

}  // namespace bridge
}  // namespace femservo
