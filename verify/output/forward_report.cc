#include "verify/output/forward_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "verify/output/verdict_json.h"

namespace dynlift {
namespace {

// Shortest text that reads back to the same double: the CSV is bit-for-bit reproducible.
std::string num(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

const char* kJoint[6] = {"J1", "J2", "J3", "J5", "J6", "grasp"};
const char* kContact[4] = {"heel", "toe", "box_near", "box_far"};

}  // namespace

std::string formatForwardCsv(const ForwardResult& r) {
  std::ostringstream o;
  o << "t,phase";
  for (const char* j : kJoint) o << ",q_" << j << ",qdot_" << j;
  for (int i = 0; i < kNumActuated; ++i) o << ",tau_" << kJoint[i];
  o << ",foot_x,foot_z,foot_theta,box_x,box_z,box_theta";
  for (const char* c : kContact) o << ",N_" << c << ",F_" << c;
  o << ",zmp_x,foot_zmp_x,tracking_error\n";
  for (const ForwardSample& m : r.samples) {
    o << num(m.t) << "," << toString(m.phase);
    for (int j = 0; j < 6; ++j) o << "," << num(m.q[j]) << "," << num(m.u[j]);
    for (double x : m.tau) o << "," << num(x);
    for (double x : m.foot) o << "," << num(x);
    for (double x : m.box) o << "," << num(x);
    for (const ContactForce2& f : m.contact) o << "," << num(f.normal) << "," << num(f.friction);
    o << "," << num(m.zmp_x) << "," << num(m.foot_zmp_x) << "," << num(m.tracking_error) << "\n";
  }
  return o.str();
}

std::string forwardLabel(ContactModel c) { return std::string("Forward dynamics (") + toString(c) + ")"; }

nlohmann::json summarize(const ForwardResult& r, const DesignVerdict* design) {
  nlohmann::json j = summarize(r);
  if (design != nullptr) {
    j["run_verdict"] = j["verdict"];
    j["verdict"] = toJson(*design);
  }
  return j;
}

nlohmann::json summarize(const ForwardResult& r) {
  nlohmann::json impulse = nlohmann::json::object();
  for (int i = 0; i < kNumContacts; ++i)
    impulse[kContact[i]] = {{"normal", r.impact_impulse[i].normal}, {"friction", r.impact_impulse[i].friction}};
  nlohmann::json j = {
      {"verdict", toJson(r.verdict, forwardLabel(r.contact))},
      {"events", r.outcomes},
      {"contact", toString(r.contact)},
      {"foot_lift_max", r.foot_lift_max},
      {"heel_lift_max", r.heel_lift_max},
      {"toe_lift_max", r.toe_lift_max},
      {"foot_slip_max", r.foot_slip_max},
      {"foot_rotation_max", r.foot_rotation_max},
      {"foot_airborne_time", r.foot_airborne_time},
      {"box_slide_max", r.box_slide_max},
      {"box_corner_lift_max", r.box_corner_lift_max},
      {"box_final_height", r.box_final_height},
      {"box_rise", r.box_rise},
      {"upper_com_x", r.upper_com_x},
      {"system_com_x", r.system_com_x},
      {"final_angle", r.final_angle},
      {"max_tracking_error", r.max_tracking_error},
      {"max_torque", r.max_torque},
      {"at_rest", r.at_rest},
      {"energy_start", r.energy_start},
      {"energy_end", r.energy_end},
      {"t_impact", r.t_impact},
      {"t_end", r.t_end},
      {"dt", r.dt},
      {"steps", r.steps},
      {"held_steps", r.held_steps},
      {"impulse_solver_failures", r.impulse_solver_failures},
      {"box_inertia", r.box_inertia},
      {"impact", {{"floor_impulse", impulse}, {"friction_cone_holds", r.impact_friction_cone_holds},
                  {"residual", r.impact_residual}}},
      {"prescribed", {{"outcome", r.plan_outcome}, {"final_angle", r.plan_final_angle}, {"box_rise", r.plan_box_rise},
                      {"foot_impulse", {r.plan_foot_impulse_x, r.plan_foot_impulse_z}},
                      {"final_angle_difference", r.final_angle - r.plan_final_angle}}},
  };
  // A quantity that does not apply to this run is left out: the box never left the floor, no
  // contact carried a load (no ZMP), the controller has no step bound (control.kd = 0).
  if (r.box_liftoff_time >= 0) j["box_liftoff_time"] = r.box_liftoff_time;
  if (std::isfinite(r.zmp_min) && std::isfinite(r.zmp_max)) j["zmp_range"] = {r.zmp_min, r.zmp_max};
  if (std::isfinite(r.foot_zmp_min) && std::isfinite(r.foot_zmp_max)) j["foot_zmp_range"] = {r.foot_zmp_min, r.foot_zmp_max};
  if (std::isfinite(r.rigid_step_bound)) j["rigid_step_bound"] = r.rigid_step_bound;
  if (std::isfinite(r.step)) j["mean_step"] = r.step;
  return j;
}

std::string formatForwardSummary(const ForwardResult& r, const DesignVerdict* design) {
  std::ostringstream o;
  if (design != nullptr) o << design->sentence << "\n";
  o << "dynlift simulate --forward (" << toString(r.contact) << "): this run: " << toString(r.verdict.verdict) << "\n";
  for (const std::string& why : r.verdict.reasons) o << "  " << why << "\n";
  o << "  events: ";
  if (r.outcomes.empty()) o << "none";
  for (std::size_t i = 0; i < r.outcomes.size(); ++i) o << (i ? ", " : "") << r.outcomes[i];
  char b[512];
  std::snprintf(b, sizeof b,
                "\n  foot lift %.3g mm, slip %.3g mm, rotation %.3g deg; box slide %.3g mm before the impact, final height %.3g mm"
                "\n  final angle %.2f deg (prescribed %.2f deg, %s); tracking error %.3g rad; %d steps to t = %.3f s\n",
                1e3 * r.foot_lift_max, 1e3 * r.foot_slip_max, r.foot_rotation_max * 180 / kPi, 1e3 * r.box_slide_max,
                1e3 * r.box_final_height, r.final_angle * 180 / kPi, r.plan_final_angle * 180 / kPi, r.plan_outcome.c_str(),
                r.max_tracking_error, r.steps, r.t_end);
  o << b;
  return o.str();
}

}  // namespace dynlift
