#include "model/static_balance.h"

#include <algorithm>
#include <cmath>

#include "model/articulated_kinematics.h"

namespace dynlift {
namespace {

// The posture grid: D around the foot, the forward lean from slightly back to horizontal.
constexpr double kPostureStepX = 0.02, kPostureStepZ = 0.03, kLeanStepDeg = 5;
constexpr double kPostureMarginX = 0.3, kPostureZMin = 0.2, kPostureZMax = 1.3;
constexpr double kLeanMinDeg = -15, kLeanMaxDeg = 90;

std::vector<double> geometryOf(const Scenario& s) {
  return {s.robot.heel, s.robot.toe, s.legs.ankle_height, s.legs.shank_length, s.legs.thigh_length,
          s.torso.hip.x(), s.torso.hip.y(), s.torso.shoulder.x(), s.torso.shoulder.y(),
          s.arms.upper_arm_length, s.arms.forearm_length, s.arms.hand_length, s.arms.wrist_angle_deg,
          s.robot.mass, s.legs.shank_mass, s.legs.thigh_mass, s.legs.shank_com, s.legs.thigh_com,
          s.arms.upper_arm_mass, s.arms.forearm_mass, s.arms.upper_arm_com, s.arms.forearm_com,
          s.has_articulated ? 1.0 : 0.0};
}

}  // namespace

StaticPostures::StaticPostures(const Scenario& s)
    : heel_(s.robot.heel), toe_(s.robot.toe), reach_max_(0), geometry_(geometryOf(s)) {
  if (!s.has_articulated) return;
  reach_max_ = armReach(s);
  m_body_ = s.robot.mass;
  const double m_arm = s.arms.upper_arm_mass + s.arms.forearm_mass;

  // The arm's IK works in absolute angles: tabulate its first mass moment for the hand at (d, 0).
  const int n = int(std::ceil(reach_max_ / arm_h_)) + 1;
  arm_moment_.assign(n, Vec2(std::nan(""), std::nan("")));
  {
    ArticulatedState k;
    KinematicsFailure f;
    PointMotion shoulder, target;
    for (int i = 0; i < n; ++i) {
      target.p = Vec2(std::min(i * arm_h_, reach_max_), 0);
      if (target.p.x() < 1e-3 || !solveArm(s, shoulder, target, k, f)) continue;
      arm_moment_[i] = k.upper_arm.m * k.upper_arm.com.p + k.forearm.m * k.forearm.com.p;
    }
  }

  for (double Dx = heel_ - kPostureMarginX; Dx <= toe_ + kPostureMarginX + 1e-9; Dx += kPostureStepX)
    for (double Dz = kPostureZMin; Dz <= kPostureZMax + 1e-9; Dz += kPostureStepZ)
      for (double lean = kLeanMinDeg; lean <= kLeanMaxDeg + 1e-9; lean += kLeanStepDeg) {
        ++sampled_;
        const double psi = -degToRad(lean);
        ArticulatedState k;
        KinematicsFailure f;
        const PointMotion D{Vec2(Dx, Dz), Vec2(0, 0), Vec2(0, 0)};
        if (!solveLegs(s, pointOnBody(D, psi, 0, 0, s.torso.hip), k, f)) continue;
        const Vec2 shoulder = D.p + rotate(psi, s.torso.shoulder);
        // Feet at x = 0; the arm's mass counted at the shoulder, its moment about it added later.
        const double moment = k.shank.m * k.shank.com.p.x() + k.thigh.m * k.thigh.com.p.x() +
                              s.torsoMass() * Dx + m_arm * shoulder.x();
        poses_.push_back({moment, shoulder, D.p, lean});
      }
}

bool StaticPostures::calcRobotComX(std::size_t p, const Vec2& hand, double& x_rob) const {
  const Vec2 r = hand - poses_[p].shoulder;
  const double d = r.norm();
  if (!(d <= reach_max_) || arm_moment_.empty()) return false;
  const double u = d / arm_h_;
  const std::size_t i = std::min(static_cast<std::size_t>(u), arm_moment_.size() - 2);
  const double w = u - static_cast<double>(i);
  const Vec2 M = (1 - w) * arm_moment_[i] + w * arm_moment_[i + 1];
  if (!std::isfinite(M.x()) || !std::isfinite(M.y())) return false;
  // x of R(α) M with cos α = r_x/d, sin α = r_z/d.
  x_rob = (poses_[p].moment_x + (r.x() * M.x() - r.y() * M.y()) / d) / m_body_;
  return true;
}

bool StaticPostures::sameGeometry(const Scenario& s) const { return geometry_ == geometryOf(s); }

bool StaticPostures::canLiftStatically(const Vec2& C, double m_obj) const {
  const double m_all = m_body_ + m_obj;
  for (std::size_t p = 0; p < poses_.size(); ++p) {
    double x_rob;
    if (!calcRobotComX(p, C, x_rob)) continue;
    const double x_all = (m_body_ * x_rob + m_obj * C.x()) / m_all;
    if (x_rob >= heel_ && x_rob <= toe_ && x_all >= heel_ && x_all <= toe_) return true;
  }
  return false;
}

StaticReachableAreas calcStaticReachableAreas(const Scenario& s, const StaticPostures& postures) {
  StaticReachableAreas a;
  a.reach.assign(std::size_t(a.nx) * a.nz, 0);
  a.free_ok = a.loaded_ok = a.reach;
  a.floor_ok.assign(a.nx, 0);
  a.poses = postures.sampled();
  a.poses_feasible = postures.size();
  const double m_rob = s.robot.mass, m_obj = s.object.mass, m_all = m_rob + m_obj;
  const double heel = s.robot.heel, toe = s.robot.toe, z_c = s.object.grasp.y();
  const double r_max = postures.reach();
  for (std::size_t p = 0; p < postures.size(); ++p) {
    const Vec2& sh = postures.shoulder(p);
    const int i_lo = std::max(0, int(std::floor((sh.x() - r_max - a.x0) / a.h)));
    const int i_hi = std::min(a.nx - 1, int(std::ceil((sh.x() + r_max - a.x0) / a.h)));
    const int j_lo = std::max(0, int(std::floor((sh.y() - r_max - a.z0) / a.h)));
    const int j_hi = std::min(a.nz - 1, int(std::ceil((sh.y() + r_max - a.z0) / a.h)));
    for (int j = j_lo; j <= j_hi; ++j)
      for (int i = i_lo; i <= i_hi; ++i) {
        const Vec2 hand(a.cx(i), a.cz(j));
        double x_rob;
        if (!postures.calcRobotComX(p, hand, x_rob)) continue;
        const std::size_t c = std::size_t(j) * a.nx + i;
        a.reach[c] = 1;
        if (x_rob >= heel && x_rob <= toe) a.free_ok[c] = 1;
        const double x_all = (m_rob * x_rob + m_obj * hand.x()) / m_all;
        if (x_all >= heel && x_all <= toe) a.loaded_ok[c] = 1;
      }
    if (std::abs(z_c - sh.y()) > r_max) continue;
    for (int i = i_lo; i <= i_hi; ++i) {
      const Vec2 hand(a.cx(i), z_c);
      double x_rob;
      if (a.floor_ok[i] || !postures.calcRobotComX(p, hand, x_rob)) continue;
      // The box rests on the floor with its grasp at the hand: its far edge S_b moves with it.
      const double S_b = hand.x() - s.object.com_from_edge + s.object.base_length;
      const double x_all = (m_rob * x_rob + m_obj * hand.x()) / m_all;
      if (x_all >= heel && x_all <= S_b) a.floor_ok[i] = 1;
    }
  }
  return a;
}

}  // namespace dynlift
