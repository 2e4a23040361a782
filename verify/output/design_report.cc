#include "verify/output/design_report.h"

#include <cstdio>
#include <vector>

namespace dynlift {
namespace {

struct Row {
  const char* equation;
  const char* quantity;
  std::string value;
  const char* unit;
};

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string vec(const Vec2& v) { return "[" + num(v.x()) + ", " + num(v.y()) + "]"; }

}  // namespace

nlohmann::json toJson(const Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }

nlohmann::json toJson(const Design& d) {
  nlohmann::json j;
  j["mode"] = toString(d.mode);
  j["lift_angle_deg"] = d.lift_angle_deg;
  j["finish_time"] = d.finish_time;
  j["A"] = toJson(d.A);
  j["D"] = toJson(d.D);
  j["C"] = toJson(d.C);
  j["D0"] = toJson(d.D0);
  j["m_all"] = d.m_all;
  j["phi_A"] = d.phi_A;
  j["r_AB"] = d.r_AB;
  j["I_all"] = d.I_all;
  j["I_allB"] = d.I_allB;
  j["L_B"] = d.L_B;
  j["r_BE"] = d.r_BE;
  j["r_AC"] = d.r_AC;
  j["r_BF"] = d.r_BF;
  j["r_BF_printed"] = d.r_BF_printed;
  j["r_BF_exact"] = d.r_BF_exact;
  j["r_ACx"] = d.r_ACx;
  j["omega_all_post"] = d.omega_all_post;
  j["v_allz_post"] = d.v_allz_post;
  j["S_c_half"] = d.S_c_half;
  j["V_c_half"] = d.V_c_half;
  j["v_robz_pre"] = d.v_robz_pre;
  j["omega_rob_pre"] = d.omega_rob_pre;
  j["alpha"] = d.alpha;
  j["beta"] = d.beta;
  j["V_rob_pre"] = {d.V_rob_pre.x(), d.V_rob_pre.y(), d.V_rob_pre.z()};
  j["finish_time_consistent"] = d.finish_time_consistent;
  j["C_s"] = toJson(d.C_s);
  j["z_lift"] = d.z_lift;
  j["L_B_pre"] = d.L_B_pre;
  j["lift_angle_exact_deg"] = radToDeg(d.phi_star);
  return j;
}

std::string formatDesignTable(const Design& d) {
  const std::vector<Row> rows = {
      {"", "m_all = m_rob + m_obj", num(d.m_all), "kg"},
      {"", "A, whole-system CoM", vec(d.A), "m"},
      {"", "|r_AB|", num(d.r_AB), "m"},
      {"(1)", "phi_A, angle of BA from vertical", num(radToDeg(d.phi_A)), "deg"},
      {"", "I_all about A", num(d.I_all), "kg m^2"},
      {"(1)", "I_allB = I_all + m_all |r_AB|^2", num(d.I_allB), "kg m^2"},
      {"(1)", "L_B, momentum to reach upright", num(d.L_B), "kg m^2/s"},
      {"", "phi, lift direction", num(d.lift_angle_deg), "deg"},
      {"(5)", "|r_BE|, B to l1", num(d.r_BE), "m"},
      {"", "|r_AC|", num(d.r_AC), "m"},
      {"", "r_ACx, *x of C - A", num(d.r_ACx), "m"},
      {"(6)", "|r_BF| as this mode reads it", num(d.r_BF), "m"},
      {"(6)", "|r_BF| as printed, |r_BE| - |r_AC|", num(d.r_BF_printed), "m"},
      {"", "B to l2, A . *x", num(d.r_BF_exact), "m"},
      {"(8)", "*omega_all (post)", num(d.omega_all_post), "rad/s"},
      {"(4)", "*v_allz (post) = |r_BF| omega_all", num(d.v_allz_post), "m/s"},
      {"(13)", "*v_robz (pre)", num(d.v_robz_pre), "m/s"},
      {"(3)", "*omega_rob (pre)", num(d.omega_rob_pre), "rad/s"},
      {"", "V_rob (pre) in Sigma [vx, vz]", vec(d.V_rob_pre.head<2>()), "m/s"},
      {"", "L_B(pre) carried into the impact", num(d.L_B_pre), "kg m^2/s"},
      {"", "S_c(1/2)", num(d.S_c_half), "1"},
      {"", "V_c(1/2)", num(d.V_c_half), "1"},
      {"(12)", "alpha = |r_D0D| / S_c(1/2)", num(d.alpha), "m"},
      {"(14)", "beta", num(d.beta), "rad"},
      {"(9)", "D0, start of the torso path", vec(d.D0), "m"},
      {"", "t_f, finish time", num(d.finish_time), "s"},
      {"", "t_f*, momentum-consistent t_f", num(d.finish_time_consistent), "s"},
      {"", "phi*, CoPn-exact lift direction", num(radToDeg(d.phi_star)), "deg"},
      {"Fig. 10", "C_s, hand at end of pendulum", vec(d.C_s), "m"},
      {"Fig. 10", "z_lift", num(d.z_lift), "m"},
  };
  std::string out = std::string("dynlift design (mode ") + toString(d.mode) + ")\n";
  char line[200];
  std::snprintf(line, sizeof line, "%-8s %-38s %-30s %s\n", "eq.", "quantity", "value", "unit");
  out += line;
  out += std::string(86, '-') + "\n";
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%-8s %-38s %-30s %s\n", r.equation, r.quantity,
                  r.value.c_str(), r.unit);
    out += line;
  }
  return out;
}

}  // namespace dynlift
