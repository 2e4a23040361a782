#include "model/static_balance.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "model/articulated_kinematics.h"

namespace dynlift {
namespace {

std::vector<double> geometryOf(const Scenario& s) {
  return {s.robot.heel, s.robot.toe, s.legs.ankle_height, s.legs.shank_length, s.legs.thigh_length,
          s.torso.hip.x(), s.torso.hip.y(), s.torso.shoulder.x(), s.torso.shoulder.y(),
          s.arms.upper_arm_length, s.arms.forearm_length, s.arms.hand_length, s.arms.wrist_angle_deg,
          s.robot.mass, s.legs.shank_mass, s.legs.thigh_mass, s.legs.shank_com, s.legs.thigh_com,
          s.arms.upper_arm_mass, s.arms.forearm_mass, s.has_articulated ? 1.0 : 0.0};
}

}  // namespace

StaticPostures::StaticPostures(const Scenario& s) : heel_(s.robot.heel), toe_(s.robot.toe), geometry_(geometryOf(s)) {
  const double l_e = std::abs(s.arms.forearm_length + std::polar(s.arms.hand_length, degToRad(s.arms.wrist_angle_deg)));
  reach_max_ = s.arms.upper_arm_length + l_e;
  reach_min_ = std::abs(s.arms.upper_arm_length - l_e);
  if (!s.has_articulated) return;
  m_arm_ = s.arms.upper_arm_mass + s.arms.forearm_mass;
  m_body_ = s.robot.mass;
  const Vec2 ankle(0, s.legs.ankle_height);
  for (double Dx = heel_ - 0.3; Dx <= toe_ + 0.3 + 1e-9; Dx += 0.02)
    for (double Dz = 0.2; Dz <= 1.3 + 1e-9; Dz += 0.03)
      for (double lean = -15; lean <= 90 + 1e-9; lean += 7.5) {
        const double psi = -degToRad(lean);
        ArticulatedState k;
        KinematicsFailure f;
        const PointMotion D{Vec2(Dx, Dz), Vec2(0, 0), Vec2(0, 0)};
        if (!solveLegs(s, pointOnBody(D, psi, 0, 0, s.torso.hip), k, f)) continue;
        const double moment = k.shank.m * k.shank.com.p.x() + k.thigh.m * k.thigh.com.p.x() + s.torsoMass() * Dx;
        poses_.push_back({moment, D.p + rotate(psi, s.torso.shoulder)});
      }
}

bool StaticPostures::sameGeometry(const Scenario& s) const { return geometry_ == geometryOf(s); }

bool StaticPostures::canLiftStatically(const Vec2& C, double m_obj) const {
  const double m_all = m_body_ + m_obj;
  for (const Pose& p : poses_) {
    const double r = (C - p.shoulder).norm();
    if (r > reach_max_ || r < reach_min_) continue;
    const double x_rob = (p.moment_x + m_arm_ * 0.5 * (p.shoulder.x() + C.x())) / m_body_;
    const double x_all = (m_body_ * x_rob + m_obj * C.x()) / m_all;
    if (x_rob >= heel_ && x_rob <= toe_ && x_all >= heel_ && x_all <= toe_) return true;
  }
  return false;
}

}  // namespace dynlift
