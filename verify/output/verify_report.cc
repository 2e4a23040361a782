#include "verify/output/verify_report.h"

#include <cmath>
#include <cstdio>

#include "verify/output/design_report.h"

namespace dynlift {
namespace {

std::string num(double v, const char* f = "%.6g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string direction(const Vec2& J) {
  const double deg = radToDeg(std::atan2(J.y(), J.x()));
  std::string s = num(deg, "%.1f") + " deg from +x (";
  s += J.x() >= 0 ? "forward" : "backward";
  s += J.y() >= 0 ? ", up" : ", down";
  return s + ")";
}

}  // namespace

nlohmann::json toJson(const Verification& v) {
  nlohmann::json j;
  j["design"] = toJson(v.design);
  const FreeImpact& f = v.free_impact;
  j["free_impact"] = {{"v_A", toJson(f.v_A)},
                      {"omega", f.omega},
                      {"v_B", toJson(f.v_B)},
                      {"linear_momentum_pre", toJson(f.linear_momentum_pre)},
                      {"linear_momentum_post", toJson(f.linear_momentum_post)},
                      {"angular_momentum_A_pre", f.angular_momentum_A_pre},
                      {"angular_momentum_A_post", f.angular_momentum_A_post},
                      {"L_B_post", f.L_B_post},
                      {"hand_impulse", toJson(f.hand_impulse)},
                      {"kinetic_energy_pre", f.kinetic_energy_pre},
                      {"kinetic_energy_post", f.kinetic_energy_post},
                      {"kkt_max_difference", f.kkt_max_difference}};
  const PinnedImpact& p = v.pinned_impact;
  j["pinned_impact"] = {{"omega", p.omega},
                        {"L_B_pre", p.L_B_pre},
                        {"L_B_post", p.L_B_post},
                        {"foot_impulse", toJson(p.foot_impulse)},
                        {"hand_impulse", toJson(p.hand_impulse)},
                        {"kinetic_energy_pre", p.kinetic_energy_pre},
                        {"kinetic_energy_post", p.kinetic_energy_post},
                        {"v_A", toJson(p.v_A)},
                        {"kkt_max_difference", p.kkt_max_difference}};
  j["mass_properties"] = {{"m_all", v.mass.m_all},
                          {"A", toJson(v.mass.A)},
                          {"I_all", v.mass.I_all},
                          {"I_allB", v.mass.I_allB}};
  j["pendulum"] = {{"outcome", toString(v.pendulum.outcome)},
                   {"event_time", v.pendulum.event_time},
                   {"extreme_angle", v.pendulum.extreme_angle},
                   {"rate_at_upright", v.pendulum.rate_at_upright},
                   {"critical_L_B", v.critical.critical_L_B},
                   {"critical_L_B_bracket", {v.critical.bracket_lo, v.critical.bracket_hi}},
                   {"critical_L_B_runs", v.critical.runs},
                   {"theta0", v.theta0},
                   {"thetadot0", v.thetadot0},
                   {"cross_check_time", v.cross_check_time},
                   {"cross_check_theta_cvode", v.cross_check_theta_cvode},
                   {"cross_check_theta_simbody", v.cross_check_theta_simbody}};
  nlohmann::json checks = nlohmann::json::array();
  for (const Check& c : v.checks)
    checks.push_back({{"id", c.id},
                      {"equation", c.equation},
                      {"quantity", c.quantity},
                      {"closed_form", c.closed_form},
                      {"simulated", c.simulated},
                      {"residual", c.residual},
                      {"tolerance", c.tolerance},
                      {"kind", toString(c.kind)},
                      {"pass", c.pass}});
  j["checks"] = checks;
  j["all_identities_hold"] = v.allIdentitiesHold();
  return j;
}

std::string describeSimplifications(const Verification& v) {
  const Design& d = v.design;
  const PinnedImpact& p = v.pinned_impact;
  std::string s;
  // 1. Eq. (6).
  if (d.mode == DesignMode::printed)
    s += "Eq. (6) as printed subtracts |r_AC| = " + num(d.r_AC) + " m where the gap between l1 and l2 is r_ACx = " +
         num(d.r_ACx) + " m, so |r_BF| = " + num(d.r_BF) + " m instead of " + num(d.r_BF_exact) +
         " m, and the design aims omega_all at " + num(d.omega_all_post) + " rad/s. ";
  else if (d.mode == DesignMode::paper)
    s += "Eq. (6), read as |r_BE| - r_ACx, is the distance from B to l2 (" + num(d.r_BF) +
         " m); as printed (|r_BE| - |r_AC|) it would be " + num(d.r_BF_printed) + " m. ";
  // 2. Finish time.
  const double dL = (p.L_B_pre - d.L_B) / d.L_B;
  if (d.mode != DesignMode::exact) {
    s += "The finish time t_f = " + num(d.finish_time) + " s is free in the paper, but linear momentum through the impact asks for t_f* = " +
         num(d.finish_time_consistent) + " s: the impact delivers L_B(pre) = " + num(p.L_B_pre) +
         " kg m^2/s against the L_B = " + num(d.L_B) + " of eq. (1) (" + num(100 * dL, "%+.2f") + " %), so the pendulum ";
  } else {
    s += "The exact design chooses phi = phi* = " + num(d.lift_angle_deg) + " deg and t_f = " + num(d.finish_time) +
         " s; the impact delivers L_B(pre) = " + num(p.L_B_pre) + " kg m^2/s = L_B to " + num(std::abs(dL), "%.1e") +
         ", and the pendulum ";
  }
  const PendulumRun& r = v.pendulum;
  // On the separatrix the side it ends on is decided by rounding: say so rather than "braked".
  const double rate_scale = d.L_B / d.I_allB;
  const bool on_separatrix = std::abs(dL) < 1e-9;
  if (on_separatrix && r.outcome == PendulumOutcome::crosses_upright)
    s += "reaches upright after " + num(r.event_time) + " s with a residual rate of " +
         num(std::abs(r.rate_at_upright), "%.1e") + " rad/s (" +
         num(std::abs(r.rate_at_upright) / rate_scale, "%.1e") +
         " of the impact rate): on the separatrix to rounding. ";
  else if (on_separatrix && r.outcome == PendulumOutcome::falls_back)
    s += "comes to rest " + num(radToDeg(r.extreme_angle), "%.1e") + " deg short of upright after " +
         num(r.event_time) + " s: on the separatrix to rounding. ";
  else if (r.outcome == PendulumOutcome::falls_back)
    s += "turns back at theta_A = " + num(radToDeg(r.extreme_angle)) + " deg after " + num(r.event_time) +
         " s and falls forward again. ";
  else if (r.outcome == PendulumOutcome::crosses_upright)
    s += "crosses upright after " + num(r.event_time) + " s at " + num(r.rate_at_upright) +
         " rad/s and must be braked. ";
  else
    s += "creeps towards upright (no event within " + num(r.event_time) + " s). ";
  // 3. Lifting direction.
  const double J = p.foot_impulse.norm();
  // Below 1e-9 of the pre-impact momentum the impulse is rounding (a φ = φ* given by hand).
  const bool copn_at_B = J <= 1e-9 * v.free_impact.linear_momentum_pre.norm();
  if (d.mode != DesignMode::exact && !copn_at_B) {
    s += "Eq. (4) cancels only the foot velocity along l1; with phi = " + num(d.lift_angle_deg) +
         " deg instead of phi* = " + num(radToDeg(d.phi_star)) + " deg the free foot would move at " +
         num(v.free_impact.v_B.norm()) + " m/s, and a pinned foot must absorb an impulse of " + num(J) +
         " N s, pointing " + direction(p.foot_impulse) + " (" + num(100 * J / v.free_impact.linear_momentum_pre.norm(), "%.1f") +
         " % of the pre-impact momentum)";
    s += p.foot_impulse.y() < 0 ? ": the floor would have to pull the foot down, so the foot hops." : ".";
  } else {
    s += "The foot velocity and foot impulse vanish to rounding (|J_B| = " + num(J, "%.2e") + " N s): the CoPn is at B.";
  }
  return s;
}

std::string formatVerifyTable(const Verification& v) {
  std::string out = std::string("dynlift verify (mode ") + toString(v.design.mode) + ")\n";
  char line[320];
  std::snprintf(line, sizeof line, "%-6s %-62s %-16s %-16s %-9s %s\n", "eq.", "quantity",
                "closed form", "simulated", "residual", "verdict");
  out += line;
  out += std::string(124, '-') + "\n";
  for (const Check& c : v.checks) {
    const char* verdict = c.kind == CheckKind::approximation ? "approx." : c.pass ? "ok" : "FAIL";
    std::snprintf(line, sizeof line, "%-6s %-62s %-16s %-16s %-9s %s\n", c.equation.c_str(),
                  c.quantity.c_str(), num(c.closed_form, "%.10g").c_str(),
                  num(c.simulated, "%.10g").c_str(), num(c.residual, "%.1e").c_str(), verdict);
    out += line;
  }
  out += std::string("\npendulum: ") + toString(v.pendulum.outcome) + ", event at " + num(v.pendulum.event_time) +
         " s; critical_L_B = " + num(v.critical.critical_L_B, "%.12g") + " kg m^2/s (" +
         std::to_string(v.critical.runs) + " CVODE runs)\n";
  out += v.allIdentitiesHold() ? "every identity holds.\n" : "AN IDENTITY FAILED.\n";
  out += "\n" + describeSimplifications(v) + "\n";
  return out;
}

}  // namespace dynlift
