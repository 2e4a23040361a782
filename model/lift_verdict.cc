#include "model/lift_verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dynlift {
namespace {

std::string fmt3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// A value, or the range of values over the judges, at 3 significant digits.
std::string range3(double lo, double hi, double scale) {
  const std::string a = fmt3(lo * scale), b = fmt3(hi * scale);
  return a == b ? a : a + "–" + b;
}

// Lengths in mm, with nothing below the models' resolution (a rigid contact's 1e-9 m is 0).
std::string mm(double lo, double hi) {
  constexpr double kResolution = 1e-5;  // m: 0.01 mm
  if (hi < kResolution) return "0";
  return range3(std::max(lo, 0.0), hi, 1e3);
}

LiftCheck banded(LiftVerdictClass cls, const char* quantity, double value, double limit, const char* unit, bool upper) {
  LiftCheck c;
  c.cls = cls;
  c.quantity = quantity;
  c.value = c.value_max = value;
  c.limit = limit;
  c.unit = unit;
  c.upper = upper;
  c.fails = upper ? value > limit : value < limit;
  c.borderline = std::abs(value - limit) <= kBorderlineBand * std::abs(limit);
  return c;
}

LiftCheck unbanded(LiftCheck c) {
  c.banded = false;
  c.borderline = false;
  return c;
}

LiftCheck yesNo(LiftVerdictClass cls, const char* quantity, bool fails) {
  LiftCheck c;
  c.cls = cls;
  c.quantity = quantity;
  c.value = c.value_max = fails ? 1 : 0;
  c.limit = 0;
  c.banded = false;
  c.fails = fails;
  return c;
}

// Worst first among the clear failures; borderline if only near or disputed ones remain.
LiftVerdictClass classOf(const std::vector<LiftCheck>& checks) {
  bool any = false;
  for (const LiftCheck& c : checks) {
    if (c.fails && !c.borderline) return c.cls;
    any = any || c.fails || c.borderline;
  }
  return any ? LiftVerdictClass::borderline : LiftVerdictClass::succeeds;
}

std::vector<LiftCheck> shortfallsOf(const std::vector<LiftCheck>& checks) {
  std::vector<LiftCheck> out;
  for (const LiftCheck& c : checks)
    if (c.fails || c.borderline) out.push_back(c);
  // The deciding ones first, then the borderline ones, each in class order.
  std::stable_partition(out.begin(), out.end(), [](const LiftCheck& c) { return c.fails && !c.borderline; });
  return out;
}

}  // namespace

const std::vector<LiftVerdictClass>& allLiftVerdictClasses() {
  using C = LiftVerdictClass;
  static const std::vector<C> all = {C::invalid,  C::hops,          C::tumbles,       C::falls_back, C::zmp_outside,
                                     C::unsupported, C::held_short, C::partial,       C::slips,      C::box_disturbed,
                                     C::tracking_lost, C::borderline, C::succeeds};
  return all;
}

const char* toString(LiftVerdictClass c) {
  switch (c) {
    case LiftVerdictClass::invalid: return "invalid";
    case LiftVerdictClass::hops: return "hops";
    case LiftVerdictClass::tumbles: return "tumbles";
    case LiftVerdictClass::falls_back: return "falls_back";
    case LiftVerdictClass::zmp_outside: return "zmp_outside";
    case LiftVerdictClass::unsupported: return "unsupported";
    case LiftVerdictClass::held_short: return "held_short";
    case LiftVerdictClass::partial: return "partial";
    case LiftVerdictClass::slips: return "slips";
    case LiftVerdictClass::box_disturbed: return "box_disturbed";
    case LiftVerdictClass::tracking_lost: return "tracking_lost";
    case LiftVerdictClass::borderline: return "borderline";
    case LiftVerdictClass::succeeds: return "succeeds";
  }
  return "?";
}

bool parseLiftVerdictClass(const std::string& name, LiftVerdictClass* out) {
  for (LiftVerdictClass c : allLiftVerdictClasses())
    if (name == toString(c)) {
      *out = c;
      return true;
    }
  return false;
}

double calcGraspRise(const Vec2& C, double phi_A, double theta) {
  const double d = phi_A - theta;
  return C.x() * std::sin(d) + C.y() * std::cos(d) - C.y();
}

std::string describeCheck(const LiftCheck& c) {
  const double lo = c.value, hi = c.value_max;
  const std::string& q = c.quantity;
  std::string s;
  if (q == "foot_impulse_z")
    s = "the floor would have to pull " + range3(-hi, -lo, 1) + " N s at the impact";
  else if (q == "left_floor")
    s = "the floor would have to pull from t = " + fmt3(c.reference) + " s";
  else if (q == "foot_lift")
    s = "the foot lifts " + mm(lo, hi) + " mm against " + mm(c.limit, c.limit) + " mm";
  else if (q == "foot_rotation")
    s = "the foot tips " + range3(lo, hi, 180 / kPi) + "° against " + fmt3(c.limit * 180 / kPi) + "°";
  else if (q == "com_beyond_foot")
    s = "the whole-system CoM ends beyond the heel or the toe";
  else if (q == "fell_back")
    s = "it falls back: the upper body's CoM ends off the foot";
  else if (q == "zmp_inside_support")
    s = "the ZMP leaves the support";
  else if (q == "constraints_hold")
    s = "no hand force meets (15)–(20) at some instants";
  else if (q == "held_angle")
    s = "it stops " + range3(lo, hi, 180 / kPi) + "° short of upright (tolerance " + fmt3(c.limit * 180 / kPi) + "°)";
  else if (q == "box_rise")
    s = "the box rises " + range3(lo, hi, 100) + " of " + fmt3(100 * c.reference) + " cm";
  else if (q == "friction_demand")
    s = "the foot needs friction " + range3(lo, hi, 1) + " against μ_foot = " + fmt3(c.limit);
  else if (q == "foot_slip")
    s = "the foot slips " + mm(lo, hi) + " mm against " + mm(c.limit, c.limit) + " mm";
  else if (q == "box_slide")
    s = "the box slides " + mm(lo, hi) + " mm before the impact against " + mm(c.limit, c.limit) + " mm";
  else if (q == "box_corner_lift")
    s = "the box tips " + mm(lo, hi) + " mm before the impact against " + mm(c.limit, c.limit) + " mm";
  else if (q == "tracking_error")
    s = "a joint leaves its plan by " + range3(lo, hi, 1) + " rad against " + fmt3(c.limit) + " rad";
  else
    s = q + " " + range3(lo, hi, 1) + " " + c.unit + " against " + fmt3(c.limit);
  if (c.borderline) s += " (borderline)";
  return s;
}

LiftVerdict calcLiftVerdict(const LiftEvidence& e) {
  using C = LiftVerdictClass;
  LiftVerdict v;
  v.evidence = e;
  v.foot_impulse = e.foot_impulse;
  v.zmp_inside_support = e.zmp_inside_support;
  v.constraints_hold = e.constraints_hold;
  v.held_angle = e.final_angle;
  v.box_rise = e.box_rise;
  v.design_rise = e.design_rise;
  if (!e.ran) {
    v.verdict = C::invalid;
    v.reasons.push_back(e.failure);
    return v;
  }
  std::vector<LiftCheck>& k = v.checks;
  if (e.impulse_scale > 0)
    k.push_back(unbanded(banded(C::hops, "foot_impulse_z", e.foot_impulse.y(), -kHopFraction * e.impulse_scale, "N s", false)));
  k.push_back(yesNo(C::hops, "left_floor", e.left_floor));
  k.back().reference = e.left_floor_time;
  if (e.foot_lift >= 0) k.push_back(banded(C::hops, "foot_lift", e.foot_lift, kHopLift, "m", true));
  if (e.foot_rotation >= 0) k.push_back(banded(C::tumbles, "foot_rotation", e.foot_rotation, kTumbleAngle, "rad", true));
  if (e.com_beyond_foot) k.push_back(yesNo(C::tumbles, "com_beyond_foot", true));
  k.push_back(yesNo(C::falls_back, "fell_back", e.fell_back));
  k.push_back(yesNo(C::zmp_outside, "zmp_inside_support", !e.zmp_inside_support));
  k.push_back(yesNo(C::unsupported, "constraints_hold", !e.constraints_hold));
  // A fall or a flight has no held angle and no final rise to speak of.
  if (!e.fell_back && !e.left_floor) {
    // Their limits are already tolerances on the design's own target: no band on top.
    k.push_back(unbanded(banded(C::held_short, "held_angle", e.final_angle, kReachedFraction * e.phi_A, "rad", true)));
    k.push_back(unbanded(banded(C::partial, "box_rise", e.box_rise, (1 - kReachedFraction) * e.design_rise, "m", false)));
    k.back().reference = e.design_rise;
  }
  if (e.mu_foot > 0) k.push_back(banded(C::slips, "friction_demand", e.friction_demand, e.mu_foot, "", true));
  if (e.foot_slip >= 0) k.push_back(banded(C::slips, "foot_slip", e.foot_slip, kSlipDrift, "m", true));
  if (e.box_slide >= 0) k.push_back(banded(C::box_disturbed, "box_slide", e.box_slide, kBoxDisturbance, "m", true));
  if (e.box_corner_lift >= 0)
    k.push_back(banded(C::box_disturbed, "box_corner_lift", e.box_corner_lift, kBoxDisturbance, "m", true));
  if (e.tracking_error >= 0)
    k.push_back(banded(C::tracking_lost, "tracking_error", e.tracking_error, kTrackingLimit, "rad", true));

  v.verdict = classOf(k);
  v.success = v.verdict == C::succeeds;
  v.shortfalls = shortfallsOf(k);
  for (const LiftCheck& c : v.shortfalls) {
    v.hops = v.hops || (c.cls == C::hops && c.fails);
    v.reasons.push_back(std::string(toString(c.cls)) + ": " + describeCheck(c));
  }
  v.reached_upright = !e.fell_back && e.final_angle <= kReachedFraction * e.phi_A;
  return v;
}

DesignVerdict calcDesignVerdict(const std::string& label, const std::vector<std::string>& judges,
                                const std::vector<LiftVerdict>& verdicts, const std::string& why) {
  DesignVerdict d;
  d.judges = judges;
  d.judge_verdicts = verdicts;
  d.why = why;
  // A judge that could not run leaves the verdict to the others, and says so; none: invalid.
  std::string invalid, not_run;
  std::size_t ran = 0;
  for (std::size_t i = 0; i < verdicts.size(); ++i)
    if (verdicts[i].verdict == LiftVerdictClass::invalid) {
      invalid += (invalid.empty() ? "" : "; ") + judges[i] + ": " +
                 (verdicts[i].reasons.empty() ? std::string("not run") : verdicts[i].reasons[0]);
      not_run += (not_run.empty() ? "" : " and ") + judges[i];
    } else {
      ++ran;
    }
  if (ran > 0) invalid.clear();
  std::vector<LiftCheck> merged;
  if (invalid.empty()) {
    for (const LiftVerdict& v : verdicts)
      for (const LiftCheck& c : v.verdict == LiftVerdictClass::invalid ? std::vector<LiftCheck>{} : v.checks) {
        auto it = std::find_if(merged.begin(), merged.end(), [&](const LiftCheck& m) { return m.quantity == c.quantity; });
        if (it == merged.end()) {
          merged.push_back(c);
          merged.back().borderline = c.borderline;
          continue;
        }
        // Held in one judge and failed in another: the judges disagree, it cannot decide.
        const bool disagree = it->fails != c.fails;
        it->value = std::min(it->value, c.value);
        it->value_max = std::max(it->value_max, c.value_max);
        it->borderline = it->borderline || c.borderline || disagree;
        it->fails = it->fails || c.fails;
      }
    std::stable_sort(merged.begin(), merged.end(),
                     [](const LiftCheck& a, const LiftCheck& b) { return a.cls < b.cls; });
    d.verdict = classOf(merged);
    d.shortfalls = shortfallsOf(merged);
  }
  d.success = d.verdict == LiftVerdictClass::succeeds;

  std::string head = d.success                                   ? "succeeds"
                     : d.verdict == LiftVerdictClass::borderline ? "borderline"
                                                                 : std::string("fails (") + toString(d.verdict) + ")";
  std::vector<std::string> clauses;
  if (!invalid.empty()) clauses.push_back("could not be judged: " + invalid);
  for (const LiftCheck& c : d.shortfalls) clauses.push_back(describeCheck(c));
  if (invalid.empty() && d.shortfalls.empty()) {
    double lo = INFINITY, hi = -INFINITY;
    for (const LiftVerdict& v : verdicts)
      if (v.verdict != LiftVerdictClass::invalid) lo = std::min(lo, v.box_rise), hi = std::max(hi, v.box_rise);
    clauses.push_back("it reaches upright with the box " + range3(lo, hi, 100) + " of " +
                      fmt3(100 * verdicts.front().design_rise) + " cm up");
  }
  // A flight under the hop limit is no shortfall, but it is what the closed form's pull becomes.
  bool lift_named = false;
  for (const LiftCheck& c : d.shortfalls) lift_named = lift_named || c.quantity == "foot_lift";
  double t_lo = INFINITY, t_hi = 0, z_lo = INFINITY, z_hi = 0;
  for (const LiftVerdict& v : verdicts)
    if (v.evidence.foot_airborne_time > 0) {
      t_lo = std::min(t_lo, v.evidence.foot_airborne_time), t_hi = std::max(t_hi, v.evidence.foot_airborne_time);
      z_lo = std::min(z_lo, v.evidence.foot_lift), z_hi = std::max(z_hi, v.evidence.foot_lift);
    }
  if (invalid.empty() && !lift_named && t_hi > 0)
    clauses.push_back("the foot leaves the floor for " + range3(t_lo, t_hi, 1e3) + " ms (" + mm(z_lo, z_hi) +
                      " mm, under the " + mm(kHopLift, kHopLift) + " mm of a hop)");
  if (invalid.empty() && !not_run.empty()) clauses.push_back(not_run + " could not run (its reason is in the models' verdicts)");
  std::string body;
  for (std::size_t i = 0; i < clauses.size(); ++i) body += (i ? "; " : "") + clauses[i];
  d.sentence = label + ": " + head + " — " + body;
  if (!why.empty()) d.sentence += (d.success ? "; although " : "; ") + why;
  d.sentence += ".";
  return d;
}

std::string calcVerdictWhy(double reduced_pull, const LiftVerdict* articulated) {
  std::vector<std::string> parts;
  const auto pull = [](const LiftVerdict& v) {
    for (const LiftCheck& c : v.checks)
      if (c.quantity == "foot_impulse_z" && c.fails) return -c.value;
    return 0.0;
  };
  if (reduced_pull > 0)
    parts.push_back("the closed form asks the floor to pull " + fmt3(reduced_pull) + " N s at the impact");
  if (articulated != nullptr && articulated->verdict != LiftVerdictClass::invalid) {
    if (pull(*articulated) > 0)
      parts.push_back("the articulated model asks the floor to pull " + fmt3(pull(*articulated)) + " N s at the impact");
    for (const LiftCheck& c : articulated->checks)
      if (c.quantity == "friction_demand" && (c.fails || c.borderline))
        parts.push_back("the articulated model's held foot needs friction " + fmt3(c.value) + " against μ_foot = " +
                        fmt3(c.limit));
  }
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? ", and " : "") + parts[i];
  return out;
}

}  // namespace dynlift
