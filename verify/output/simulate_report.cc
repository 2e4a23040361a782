#include "verify/output/simulate_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "verify/output/design_report.h"

namespace dynlift {
namespace {

const char* const kArticulatedLabel = "Articulated model (prescribed motion)";

void appendNumber(std::string& out, double v) {
  char buf[32];
  if (std::isnan(v))
    std::snprintf(buf, sizeof buf, "nan");
  else
    std::snprintf(buf, sizeof buf, "%.9g", v);
  out += buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  nlohmann::json json() const { return nlohmann::json::array({lo, hi}); }
};

nlohmann::json minMargins(const std::vector<MotionSample>& samples) {
  double m[6];
  std::fill(m, m + 6, std::numeric_limits<double>::infinity());
  for (const MotionSample& s : samples) {
    const double v[6] = {s.margins.m15, s.margins.m16, s.margins.m17, s.margins.m18, s.margins.m19, s.margins.m20};
    for (int i = 0; i < 6; ++i)
      if (!std::isnan(v[i])) m[i] = std::min(m[i], v[i]);
  }
  // A constraint that never applied (no sample had it) is left out, never written as null.
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < 6; ++i)
    if (!std::isinf(m[i])) j[std::to_string(15 + i)] = m[i];
  return j;
}

}  // namespace

const std::vector<std::string>& motionCsvColumns() {
  static const std::vector<std::string> c = {
      "t", "phase", "torso_x", "torso_z", "torso_pitch", "q1", "q2", "q3", "q4", "q5", "q6", "q7",
      "object_x", "object_z", "zmp_x", "foot_cop_x", "f_foot_x", "f_foot_z", "f_hand_x", "f_hand_z",
      "margin_15", "margin_16", "margin_17", "margin_18", "margin_19", "margin_20", "support_feasible"};
  return c;
}

std::string formatMotionCsv(const std::vector<MotionSample>& samples) {
  std::string out;
  for (std::size_t i = 0; i < motionCsvColumns().size(); ++i) out += (i ? "," : "") + motionCsvColumns()[i];
  out += "\n";
  out.reserve(samples.size() * 320);
  for (const MotionSample& s : samples) {
    appendNumber(out, s.t);
    out += ',';
    out += toString(s.phase);
    const double v[] = {s.torso.x(), s.torso.y(), s.torso_pitch, s.q[0], s.q[1], s.q[2], s.q[3], s.q[4], s.q[5],
                        s.q[6], s.object.x(), s.object.y(), s.zmp_x, s.foot_cop_x, s.f_foot.x(), s.f_foot.y(),
                        s.f_hand.x(), s.f_hand.y(), s.margins.m15, s.margins.m16, s.margins.m17, s.margins.m18,
                        s.margins.m19, s.margins.m20};
    for (double x : v) {
      out += ',';
      appendNumber(out, x);
    }
    out += s.support_feasible ? ",1\n" : ",0\n";
  }
  return out;
}

nlohmann::json summarize(const WholeMotion& w) {
  Range pre, after;
  int infeasible = 0;
  for (const MotionSample& s : w.samples) {
    (s.phase == MotionPhase::preliminary ? pre : after).add(s.zmp_x);
    infeasible += !s.support_feasible;
  }
  const ArticulatedImpact& i = w.impact;
  nlohmann::json j;
  j["mode"] = toString(w.design.mode);
  j["outcome"] = toString(w.outcome);
  if (w.outcome == LiftOutcome::left_floor) {
    j["left_floor_time"] = w.left_floor_time;
    j["left_floor_phase"] = w.left_floor_phase;
    j["left_floor_reaction_z"] = w.left_floor_reaction_z;
  }
  const LiftVerdict verdict = calcLiftVerdict(w);
  j["zmp_inside_support"] = verdict.zmp_inside_support;
  j["constraints_hold"] = verdict.constraints_hold;
  j["success"] = verdict.success;
  j["verdict"] = toJson(verdict, kArticulatedLabel);
  j["rigid_during_impact"] =
      "arms (J5, J6; J4 and J7 are always fixed), the grasp, and the torso's point at B; the leg joints follow";
  // A range no sample fell in (a motion that left the floor before that phase) is left out.
  if (pre.lo <= pre.hi) j["zmp_range_preliminary"] = pre.json();
  if (after.lo <= after.hi) j["zmp_range_after"] = after.json();
  j["min_margins"] = minMargins(w.samples);
  j["samples"] = w.samples.size();
  j["dt"] = w.dt;
  j["samples_support_infeasible"] = infeasible;
  j["final_angle"] = w.final_angle;
  if (w.outcome == LiftOutcome::left_floor && !w.pendulum_reached) return j;
  j["zmp_jump_at_impact"] = w.zmp_after_impact - w.zmp_before_impact;
  j["foot_impulse"] = toJson(i.foot_impulse);
  j["arm_stretch_at_impact"] = i.arm_stretch;
  j["impact"] = {{"linear_momentum_pre", toJson(i.linear_momentum_pre)},
                 {"linear_momentum_post", toJson(i.linear_momentum_post)},
                 {"L_B_pre", i.L_B_pre},
                 {"L_B_post", i.L_B_post},
                 {"kinetic_energy_pre", i.kinetic_energy_pre},
                 {"kinetic_energy_post", i.kinetic_energy_post},
                 {"omega_post", i.omega_post},
                 {"kkt_max_difference", i.kkt_max_difference},
                 {"upper_body_mass", i.m_upper},
                 {"upper_body_com", toJson(i.A_upper)},
                 {"upper_body_I_B", i.I_upperB}};
  j["pendulum"] = {{"outcome", toString(w.pendulum.outcome)},
                   {"event_time", w.pendulum.event_time},
                   {"extreme_angle", w.pendulum.extreme_angle},
                   {"rate_at_upright", w.pendulum.rate_at_upright}};
  j["braking"] = {{"braked", w.braking.braked},
                  {"start_time", w.braking.start_time},
                  {"duration", w.braking.duration},
                  {"rate_at_upright", w.braking.rate_at_upright},
                  {"angle_past_upright", w.braking.angle_past_upright},
                  {"deceleration", w.braking.deceleration},
                  {"torque", w.braking.torque}};
  return j;
}

nlohmann::json summarize(const StaticLift& st, const Scenario& s) {
  nlohmann::json j;
  j["static_lift_possible"] = !st.zmp_left_foot;
  j["zmp_leaves_foot"] = st.zmp_left_foot;
  // When the CoP never leaves the foot there is no time and no force to give: left out.
  if (st.zmp_left_foot) {
    j["leave_time"] = st.leave_time;
    j["leave_hand_force_z"] = st.leave_hand_force;
  }
  j["left_floor"] = st.left_floor;
  if (st.left_floor) j["left_floor_time"] = st.left_floor_time;
  j["start_hand_force_z"] = st.start_hand_force;
  j["box_weight"] = s.object.mass * s.world.gravity;
  j["toe"] = s.robot.toe;
  j["zmp_with_box_lifted"] = st.zmp_final;
  j["min_margins"] = minMargins(st.samples);
  j["samples"] = st.samples.size();
  return j;
}

void addDesignVerdict(nlohmann::json& summary, const DesignVerdict& design) {
  nlohmann::json models = nlohmann::json::object();
  if (summary.contains("verdict")) models["articulated"] = summary["verdict"];
  for (std::size_t i = 0; i < design.judges.size(); ++i)
    models[design.judges[i] == "forward (rigid)" ? "forward_rigid" : "forward_compliant"] =
        toJson(design.judge_verdicts[i], design.judges[i]);
  summary["verdict"] = toJson(design);
  summary["success"] = design.success;
  summary["models"] = models;
}

std::string formatSimulateSummary(const WholeMotion& w, const Scenario& s, const DesignVerdict* design) {
  const nlohmann::json j = summarize(w);
  char buf[1024];
  const LiftVerdict verdict = calcLiftVerdict(w);
  std::string out = design != nullptr ? design->sentence + "\n" : std::string();
  out += std::string("dynlift simulate (mode ") + toString(w.design.mode) + "): articulated model (prescribed motion): " +
         toString(verdict.verdict) + "\n";
  for (const std::string& r : verdict.reasons) out += "  " + r + "\n";
  if (w.outcome == LiftOutcome::left_floor) {
    std::snprintf(buf, sizeof buf,
                  "  infeasible: the robot leaves the floor at t = %.4g s (%s phase): the motion asks for a vertical "
                  "floor reaction of %.4g N, and the floor cannot pull\n",
                  w.left_floor_time, w.left_floor_phase.c_str(), w.left_floor_reaction_z);
    out += buf;
    if (!w.pendulum_reached) return out;
  }
  if (!j["zmp_inside_support"].get<bool>()) out += "  the whole-system ZMP leaves the support area\n";
  if (!j["constraints_hold"].get<bool>())
    out += "  no hand force meets (15)-(20) with the foot CoP in the foot at " +
           std::to_string(j["samples_support_infeasible"].get<int>()) + " samples\n";
  // A phase the motion did not reach (it left the floor first) has no ZMP range.
  const auto range = [&j](const char* key) {
    if (!j.contains(key)) return std::string("none (not reached)");
    char r[64];
    std::snprintf(r, sizeof r, "[%.4f, %.4f] m", j[key][0].get<double>(), j[key][1].get<double>());
    return std::string(r);
  };
  std::snprintf(buf, sizeof buf,
                "  ZMP, preliminary: %s   (support [S_h, S_b] = [%.4f, %.4f])\n"
                "  ZMP, after impact: %s  (foot [S_h, S_t] = [%.4f, %.4f])\n"
                "  ZMP jump at impact: %.3g m; foot impulse [%.4g, %.4g] N s\n"
                "  arm stretch at impact: %.4f of full reach\n",
                range("zmp_range_preliminary").c_str(), s.robot.heel, s.objectFarEdgeX(),
                range("zmp_range_after").c_str(), s.robot.heel, s.robot.toe, j["zmp_jump_at_impact"].get<double>(),
                w.impact.foot_impulse.x(), w.impact.foot_impulse.y(), w.impact.arm_stretch);
  out += buf;
  out += "  smallest margins:";
  for (int c = 15; c <= 20; ++c) {
    char val[32] = "n/a";
    const nlohmann::json& mm = j["min_margins"];
    if (mm.contains(std::to_string(c))) std::snprintf(val, sizeof val, "%.4g", mm[std::to_string(c)].get<double>());
    std::snprintf(buf, sizeof buf, " (%d) %s", c, val);
    out += buf;
  }
  out += "\n";
  if (w.braking.braked) {
    std::snprintf(buf, sizeof buf, "  crossed upright at %.4g rad/s, braked in %.3g s with %.3g N m, stopping %.3g deg behind upright\n",
                  w.braking.rate_at_upright, w.braking.duration, w.braking.torque, radToDeg(w.braking.angle_past_upright));
    out += buf;
  }
  if (w.outcome == LiftOutcome::held_short_of_upright || w.outcome == LiftOutcome::fell_back) {
    std::snprintf(buf, sizeof buf, "  turned back %.3g deg short of upright (CoM %.4f m ahead of B)\n",
                  radToDeg(w.final_angle), w.impact.A_upper.norm() * std::sin(w.final_angle));
    out += buf;
  }
  return out;
}

}  // namespace dynlift
