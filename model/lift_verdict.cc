#include "model/lift_verdict.h"

#include <cmath>
#include <cstdio>

namespace dynlift {

const char* toString(LiftVerdictClass c) {
  switch (c) {
    case LiftVerdictClass::succeeds: return "succeeds";
    case LiftVerdictClass::partial: return "partial";
    case LiftVerdictClass::held_short: return "held_short";
    case LiftVerdictClass::unsupported: return "unsupported";
    case LiftVerdictClass::zmp_outside: return "zmp_outside";
    case LiftVerdictClass::falls_back: return "falls_back";
    case LiftVerdictClass::hops: return "hops";
    case LiftVerdictClass::invalid: return "invalid";
  }
  return "?";
}

double calcGraspRise(const Vec2& C, double phi_A, double theta) {
  const double d = phi_A - theta;
  return C.x() * std::sin(d) + C.y() * std::cos(d) - C.y();
}

LiftVerdict calcLiftVerdict(const LiftEvidence& e) {
  LiftVerdict v;
  v.foot_impulse = e.foot_impulse;
  v.zmp_inside_support = e.zmp_inside_support;
  v.constraints_hold = e.constraints_hold;
  v.held_angle = e.final_angle;
  v.box_rise = e.box_rise;
  v.design_rise = e.design_rise;
  if (!e.ran) {
    v.verdict = LiftVerdictClass::invalid;
    v.reasons.push_back(e.failure);
    return v;
  }
  const bool impulse_pulls = e.foot_impulse.y() < -kHopFraction * e.impulse_scale;
  v.hops = impulse_pulls || e.left_floor;
  v.reached_upright = !e.fell_back && e.final_angle <= kReachedFraction * e.phi_A;
  const bool short_of_height = e.box_rise < (1 - kReachedFraction) * e.design_rise;
  char buf[160];
  // Worst first: the first reason names the verdict.
  if (impulse_pulls) {
    std::snprintf(buf, sizeof buf, "hops: the floor's impulse on the foot at the impact pulls down (J_z = %.4g N s)",
                  e.foot_impulse.y());
    v.reasons.push_back(buf);
  }
  if (e.left_floor) {
    std::snprintf(buf, sizeof buf, "hops: the robot leaves the floor at t = %.4g s (the floor would have to pull)", e.left_floor_time);
    v.reasons.push_back(buf);
  }
  if (e.fell_back) v.reasons.push_back("falls back: it turns back with its CoM ahead of the toe");
  if (!e.zmp_inside_support) v.reasons.push_back("zmp outside: the ZMP leaves the support");
  if (!e.constraints_hold) v.reasons.push_back("unsupported: no hand force meets (15)-(20) at some instants");
  if (!e.fell_back && !e.left_floor && !v.reached_upright) {
    std::snprintf(buf, sizeof buf, "held short: held %.3g deg short of upright", e.final_angle * 180 / M_PI);
    v.reasons.push_back(buf);
  }
  if (!e.fell_back && !e.left_floor && short_of_height) {
    std::snprintf(buf, sizeof buf, "partial: the box rose %.4g m of the designed %.4g m", e.box_rise, e.design_rise);
    v.reasons.push_back(buf);
  }
  v.verdict = v.hops                    ? LiftVerdictClass::hops
              : e.fell_back             ? LiftVerdictClass::falls_back
              : !e.zmp_inside_support   ? LiftVerdictClass::zmp_outside
              : !e.constraints_hold     ? LiftVerdictClass::unsupported
              : !v.reached_upright      ? LiftVerdictClass::held_short
              : short_of_height         ? LiftVerdictClass::partial
                                        : LiftVerdictClass::succeeds;
  v.success = v.verdict == LiftVerdictClass::succeeds;
  return v;
}

}  // namespace dynlift
