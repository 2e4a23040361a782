#include "model/articulated_kinematics.h"

#include <cmath>
#include <complex>

#include "model/two_link_ik.h"

namespace dynlift {
namespace {

double wrapAngle(double a) { return std::remainder(a, 2 * kPi); }

// Forearm + hand as one link from J6 to the grasp point: its length and its angle offset
// from the forearm axis (J7 fixed at the wrist angle).
std::complex<double> forearmAndHand(const Scenario& s) {
  return s.arms.forearm_length + std::polar(s.arms.hand_length, degToRad(s.arms.wrist_angle_deg));
}

LinkMotion linkFromJoint(const PointMotion& joint, double angle, double omega, double alpha,
                         double com_distance, double m, double I) {
  LinkMotion l;
  l.angle = angle;
  l.omega = omega;
  l.alpha = alpha;
  l.com = pointOnBody(joint, angle, omega, alpha, Vec2(com_distance, 0));
  l.m = m;
  l.I = I;
  return l;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

PointMotion pointOnBody(const PointMotion& o, double angle, double omega, double alpha,
                        const Vec2& r_b) {
  const Vec2 r = rotate(angle, r_b);
  return {o.p + r, o.v + crossOmega(omega, r), o.a + crossOmega(alpha, r) - omega * omega * r};
}

double armReach(const Scenario& s) { return s.arms.upper_arm_length + std::abs(forearmAndHand(s)); }

bool solveLegs(const Scenario& s, const PointMotion& hip, ArticulatedState& out,
               KinematicsFailure& failure) {
  out.ankle = {Vec2(0, s.legs.ankle_height), Vec2(0, 0), Vec2(0, 0)};
  TwoLinkSolution k;
  const bool ok = solveTwoLink(s.legs.shank_length, s.legs.thigh_length, hip.p - out.ankle.p,
                               hip.v, hip.a, Bend::counter_clockwise, k);
  out.leg_stretch = k.stretch;
  if (!ok) {
    failure = {true, "legs", "the hip is " + fmt((hip.p - out.ankle.p).norm()) +
                                 " m from the ankle, beyond the legs' reach " +
                                 fmt(s.legs.shank_length + s.legs.thigh_length) + " m"};
    return false;
  }
  out.shank = linkFromJoint(out.ankle, k.a1, k.a1_dot, k.a1_ddot,
                            s.legs.shank_com * s.legs.shank_length, s.legs.shank_mass,
                            s.legs.shank_inertia);
  out.knee = pointOnBody(out.ankle, k.a1, k.a1_dot, k.a1_ddot, Vec2(s.legs.shank_length, 0));
  out.thigh = linkFromJoint(out.knee, k.a2, k.a2_dot, k.a2_ddot,
                            s.legs.thigh_com * s.legs.thigh_length, s.legs.thigh_mass,
                            s.legs.thigh_inertia);
  out.hip = hip;
  out.q[0] = wrapAngle(k.a1 - kPi / 2);
  out.q_dot[0] = k.a1_dot;
  out.q[1] = wrapAngle(k.a2 - k.a1);
  out.q_dot[1] = k.a2_dot - k.a1_dot;
  return true;
}

bool solveArm(const Scenario& s, const PointMotion& shoulder, const PointMotion& target,
              ArticulatedState& out, KinematicsFailure& failure) {
  const std::complex<double> fh = forearmAndHand(s);
  const double l_e = std::abs(fh), delta = std::arg(fh);
  TwoLinkSolution k;
  const bool ok = solveTwoLink(s.arms.upper_arm_length, l_e, target.p - shoulder.p,
                               target.v - shoulder.v, target.a - shoulder.a,
                               Bend::counter_clockwise, k);
  out.arm_stretch = k.stretch;
  if (!ok) {
    failure = {true, "arms", "the grasp point is " + fmt((target.p - shoulder.p).norm()) +
                                 " m from the shoulder, beyond the arm's reach " +
                                 fmt(s.arms.upper_arm_length + l_e) + " m"};
    return false;
  }
  // Relative velocities came out of the IK; add the shoulder's own motion back.
  const double a6 = k.a2 - delta;
  out.upper_arm = linkFromJoint(shoulder, k.a1, k.a1_dot, k.a1_ddot,
                                s.arms.upper_arm_com * s.arms.upper_arm_length,
                                s.arms.upper_arm_mass, s.arms.upper_arm_inertia);
  out.shoulder = shoulder;
  out.elbow = pointOnBody(shoulder, k.a1, k.a1_dot, k.a1_ddot, Vec2(s.arms.upper_arm_length, 0));
  out.forearm = linkFromJoint(out.elbow, a6, k.a2_dot, k.a2_ddot,
                              s.arms.forearm_com * s.arms.forearm_length, s.arms.forearm_mass,
                              s.arms.forearm_inertia);
  out.wrist = pointOnBody(out.elbow, a6, k.a2_dot, k.a2_ddot, Vec2(s.arms.forearm_length, 0));
  out.hand = pointOnBody(out.elbow, a6, k.a2_dot, k.a2_ddot, Vec2(fh.real(), fh.imag()));
  const double axis_down = out.torso.angle - kPi / 2;  // torso axis, pointing down
  out.q[4] = wrapAngle(k.a1 - axis_down);
  out.q_dot[4] = k.a1_dot - out.torso.omega;
  out.q[5] = wrapAngle(a6 - k.a1);
  out.q_dot[5] = k.a2_dot - k.a1_dot;
  out.q[6] = degToRad(s.arms.wrist_angle_deg);
  out.q_dot[6] = 0;
  return true;
}

bool solveArticulated(const Scenario& s, const TorsoMotion& t, const PointMotion& hand_target,
                      ArticulatedState& out, KinematicsFailure& failure) {
  // Torso body angle ψ = −λ; its CoM and the two joints it carries.
  out.torso.com = t.D;
  out.torso.angle = -t.lean;
  out.torso.omega = -t.lean_dot;
  out.torso.alpha = -t.lean_ddot;
  out.torso.m = s.torsoMass();
  out.torso.I = s.torso.inertia;
  // The torso frame's x axis is (cos λ, −sin λ) = u(ψ): torso-frame offsets rotate by ψ.
  const PointMotion hip = pointOnBody(t.D, out.torso.angle, out.torso.omega, out.torso.alpha, s.torso.hip);
  const PointMotion shoulder =
      pointOnBody(t.D, out.torso.angle, out.torso.omega, out.torso.alpha, s.torso.shoulder);
  if (!solveLegs(s, hip, out, failure)) return false;
  // q3: torso axis (angle ψ + π/2) from the thigh.
  out.q[2] = wrapAngle(out.torso.angle + kPi / 2 - out.thigh.angle);
  out.q_dot[2] = out.torso.omega - out.thigh.omega;
  out.q[3] = degToRad(s.torso.chest_angle_deg);
  out.q_dot[3] = 0;
  return solveArm(s, shoulder, hand_target, out, failure);
}

}  // namespace dynlift
