#include "model/closed_form.h"

#include <cmath>
#include <cstdio>

#include "model/cam_curve.h"

namespace dynlift {
namespace {
std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

const char* toString(DesignMode mode) {
  switch (mode) {
    case DesignMode::paper: return "paper";
    case DesignMode::printed: return "printed";
    case DesignMode::exact: return "exact";
  }
  return "?";
}

DesignMode parseDesignMode(const std::string& name) {
  if (name == "paper") return DesignMode::paper;
  if (name == "printed") return DesignMode::printed;
  if (name == "exact") return DesignMode::exact;
  throw InputError("design mode = '" + name + "': must be one of paper, printed, exact", "design mode");
}

double calcL_B(double I_allB, double m_all, double g, double r_AB, double one_minus_cos_phi_A) {
  return std::sqrt(2 * I_allB * m_all * g * r_AB * one_minus_cos_phi_A);
}

double calcOneMinusCosPhiA(const Vec2& A, double r_AB) {
  // cos φ_A = A_z/|AB|, so 1 − cos φ_A = (|AB| − A_z)/|AB| = A_x² / (|AB| (|AB| + A_z)).
  return A.x() * A.x() / (r_AB * (r_AB + A.y()));
}

double calcR_BE(const Vec2& C, double sin_phi, double cos_phi) {
  return std::abs(C.x() * sin_phi - C.y() * cos_phi);
}

double calcR_BF(DesignMode mode, double r_BE, double r_ACx, double r_AC, double r_AB) {
  switch (mode) {
    case DesignMode::paper: return r_BE - r_ACx;
    case DesignMode::printed: return r_BE - r_AC;
    case DesignMode::exact: return r_AB;
  }
  return r_BE - r_ACx;
}

double calcOmegaAllPost(double L_B, double r_BF, double m_all, double I_all) {
  return L_B / (r_BF * r_BF * m_all + I_all);
}

double calcOmegaRobPre(double I_all, double omega_all_post, double r_ACx, double m_obj,
                       double v_robz_pre, double I_rob) {
  // The reciprocal does not wait for ω_all: it leaves the design's critical path.
  return (I_all * omega_all_post + r_ACx * m_obj * v_robz_pre) * (1 / I_rob);
}

double calcVRobzPre(double path_length, double finish_time, double S_c_half, double V_c_half) {
  return path_length / finish_time * V_c_half / S_c_half;
}

Design calcDesign(const Scenario& sc, DesignMode mode) {
  // Every field is assigned below, so the struct is not value-initialized first.
  Design d;
  d.mode = mode;
  d.g = sc.world.gravity;
  d.m_rob = sc.robot.mass;
  d.I_rob = sc.robot.inertia;
  d.m_obj = sc.object.mass;
  d.I_obj = sc.object.inertia;
  d.C = sc.object.grasp;
  d.D = sc.impact.torso_com;
  d.path_length = sc.preliminary.path_length;
  d.torso_pitch_impact = degToRad(sc.impact.torso_pitch_deg);
  // The given lift direction's sincos is issued first: it depends on the input only, and the
  // whole impact chain (eqs. (5), (6), (8), (3)) waits on it, so its latency then overlaps
  // the mass properties instead of adding to them.
  double cos_phi = 0, sin_phi = 0;
  if (mode != DesignMode::exact) {
    d.lift_angle_deg = sc.impact.lift_angle_deg;
    d.lift_angle = degToRad(d.lift_angle_deg);
    cos_phi = std::cos(d.lift_angle);
    sin_phi = std::sin(d.lift_angle);
  }

  // Whole system at impact.
  d.m_all = d.m_rob + d.m_obj;
  d.A = (d.m_rob * d.D + d.m_obj * d.C) / d.m_all;
  d.r_AB = d.A.norm();
  d.phi_A = std::atan2(d.A.x(), d.A.y());
  if (!(d.phi_A > 0))
    throw InputError("invalid scenario: impact.torso_com = [" + fmt(d.D.x()) + ", " +
                     fmt(d.D.y()) + "]: phi_A = " + fmt(d.phi_A) +
                     " <= 0, the whole-system CoM is not ahead of B: nothing to lift");
  d.I_all = d.I_rob + d.I_obj + d.m_rob * (d.A - d.D).squaredNorm() +
            d.m_obj * (d.A - d.C).squaredNorm();
  d.I_allB = d.I_all + d.m_all * d.r_AB * d.r_AB;
  d.L_B = calcL_B(d.I_allB, d.m_all, d.g, d.r_AB, calcOneMinusCosPhiA(d.A, d.r_AB));
  // atan2(A_z, A_x) + π/2 = π − φ_A since A_x > 0.
  d.phi_star = kPi - d.phi_A;

  // Lifting direction: given (paper, printed: set above) or chosen so that v_D ⟂ BA (exact).
  if (mode == DesignMode::exact) {
    d.lift_angle = d.phi_star;
    d.lift_angle_deg = radToDeg(d.phi_star);
    // φ* = π − φ_A: cos φ* = −A_z/|AB|, sin φ* = A_x/|AB|, no sincos.
    cos_phi = -d.A.y() / d.r_AB;
    sin_phi = d.A.x() / d.r_AB;
  }
  d.e_l = Vec2(cos_phi, sin_phi);      // *z
  d.x_star = Vec2(sin_phi, -cos_phi);  // *x

  d.r_BE = calcR_BE(d.C, sin_phi, cos_phi);
  d.r_AC = (d.C - d.A).norm();
  d.r_ACx = (d.C - d.A).dot(d.x_star);
  d.r_BF_printed = d.r_BE - d.r_AC;
  d.r_BF_exact = d.A.dot(d.x_star);
  d.r_BF = calcR_BF(mode, d.r_BE, d.r_ACx, d.r_AC, d.r_AB);
  if (!(d.r_BF > 0))
    throw InputError("invalid scenario: impact.lift_angle_deg = " + fmt(d.lift_angle_deg) +
                     ": eq. (6) gives |r_BF| = " + fmt(d.r_BF) + " m <= 0 in mode " +
                     toString(mode) +
                     " (A is not on the +*x side of B, no CoPn design exists); the exact design has one");

  // Eqs. (8), (4).
  d.omega_all_post = calcOmegaAllPost(d.L_B, d.r_BF, d.m_all, d.I_all);
  d.v_allz_post = d.r_BF * d.omega_all_post;

  const CamSample half = calcCam(0.5);
  d.S_c_half = half.S;
  d.V_c_half = half.V;
  if (mode == DesignMode::exact) {
    // Linear momentum along l1 through the impact fixes v_robz, then eq. (13) fixes t_f.
    d.v_robz_pre = d.m_all * d.v_allz_post / d.m_rob;
    d.finish_time = d.path_length * d.V_c_half / (d.S_c_half * d.v_robz_pre);
    if (!(d.finish_time >= kMinFinishTime && d.finish_time <= kMaxFinishTime))
      throw InputError("invalid scenario: preliminary.path_length = " + fmt(d.path_length) +
                       " m: the exact design's eq. (13) gives t_f = " + fmt(d.finish_time) +
                       " s, outside the range [" + fmt(kMinFinishTime) + ", " + fmt(kMaxFinishTime) +
                       "] s of preliminary.finish_time");
  } else {
    d.finish_time = sc.preliminary.finish_time;
    d.v_robz_pre = calcVRobzPre(d.path_length, d.finish_time, d.S_c_half, d.V_c_half);
  }
  d.omega_rob_pre =
      calcOmegaRobPre(d.I_all, d.omega_all_post, d.r_ACx, d.m_obj, d.v_robz_pre, d.I_rob);

  const Vec2 v_D = d.v_robz_pre * d.e_l;  // Rot(φ)[0, v_robz]
  d.V_rob_pre = Eigen::Vector3d(v_D.x(), v_D.y(), d.omega_rob_pre);
  d.L_B_pre = d.I_rob * d.omega_rob_pre + d.m_rob * cross(d.D, v_D);

  d.alpha = d.path_length / d.S_c_half;                    // eq. (12)
  d.beta = d.omega_rob_pre * (d.finish_time / d.V_c_half);  // eq. (14)
  d.D0 = d.D - d.path_length * d.e_l;
  d.finish_time_consistent =
      d.m_rob * d.path_length * d.V_c_half / (d.S_c_half * d.m_all * d.v_allz_post);

  // Rot(φ_A) C, with cos φ_A = A_z/|AB| and sin φ_A = A_x/|AB|.
  const double c_A = d.A.y() / d.r_AB, s_A = d.A.x() / d.r_AB;
  d.C_s = Vec2(c_A * d.C.x() - s_A * d.C.y(), s_A * d.C.x() + c_A * d.C.y());
  d.z_lift = d.C_s.y();
  return d;
}

}  // namespace dynlift
