// The static-balance postures (model/static_balance.h): the tabulated arm against the arm's own
// IK, and the static lift against the areas of Figs. 4 and 5 built from the same postures.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/articulated_kinematics.h"
#include "model/scenario.h"
#include "model/static_balance.h"

namespace dynlift {
namespace {

// The robot's CoM x in a posture with the hand at `hand`, summed link by link from the legs'
// and the arm's own IK at that exact hand position (feet at x = 0).
bool exactRobotComX(const Scenario& s, const StaticPostures& p, std::size_t i, const Vec2& hand, double& x) {
  ArticulatedState k;
  KinematicsFailure f;
  const double psi = -degToRad(p.leanDeg(i));
  const PointMotion D{p.torsoCom(i), Vec2(0, 0), Vec2(0, 0)};
  if (!solveLegs(s, pointOnBody(D, psi, 0, 0, s.torso.hip), k, f)) return false;
  const PointMotion shoulder{p.shoulder(i), Vec2(0, 0), Vec2(0, 0)};
  PointMotion target;
  target.p = hand;
  if (!solveArm(s, shoulder, target, k, f)) return false;
  const double moment = k.shank.m * k.shank.com.p.x() + k.thigh.m * k.thigh.com.p.x() + s.torsoMass() * D.p.x() +
                        k.upper_arm.m * k.upper_arm.com.p.x() + k.forearm.m * k.forearm.com.p.x();
  x = moment / s.robot.mass;
  return true;
}

// The arm's moment is tabulated against |r| every 0.5 mm and interpolated linearly: the error is
// h²/8 of its second derivative, a few µm away from full stretch, where the elbow angle's
// square-root singularity leaves tens of µm. 0.1 mm of the robot's CoM bounds both with a factor
// of a few; the balance bands the postures resolve are centimetres wide.
TEST(StaticBalance, TabulatedArmIsTheArmsOwnIk) {
  const Scenario s = loadScenario("");
  const StaticPostures p(s);
  ASSERT_GT(p.size(), 1000u);
  std::mt19937 rng(404);
  std::uniform_int_distribution<std::size_t> pose(0, p.size() - 1);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int n = 0; n < 4000 && compared < 500; ++n) {
    const std::size_t i = pose(rng);
    const Vec2 hand = p.shoulder(i) + p.reach() * Vec2(u(rng), u(rng));
    double x_tab;
    if (!p.calcRobotComX(i, hand, x_tab)) continue;
    double x_exact;
    ASSERT_TRUE(exactRobotComX(s, p, i, hand, x_exact)) << "pose " << i;
    EXPECT_NEAR(x_tab, x_exact, 1e-4) << "pose " << i << ", stretch " << (hand - p.shoulder(i)).norm() / p.reach();
    ++compared;
  }
  EXPECT_GE(compared, 500);
}

// A box held statically needs both CoMs over the foot, so every grasp point some posture can
// hold it at is a cell of Fig. 4 (own CoM over the foot) and of Fig. 5 (common CoM over it),
// and a grasp point outside either area cannot be held.
TEST(StaticBalance, StaticLiftLiesInBothReachableAreas) {
  const Scenario s = loadScenario("");
  const StaticPostures p(s);
  const StaticReachableAreas a = calcStaticReachableAreas(s, p);
  int liftable = 0;
  for (int j = 0; j < a.nz; j += 2)
    for (int i = 0; i < a.nx; i += 2) {
      const std::size_t c = std::size_t(j) * a.nx + i;
      const bool lift = p.canLiftStatically(Vec2(a.cx(i), a.cz(j)), s.object.mass);
      liftable += lift;
      if (lift) {
        EXPECT_TRUE(a.free_ok[c] && a.loaded_ok[c]) << a.cx(i) << ", " << a.cz(j);
      }
      if (!a.reach[c]) {
        EXPECT_FALSE(lift);
      }
    }
  EXPECT_GT(liftable, 10);
}

TEST(StaticBalance, NoArticulatedRobotHoldsNothing) {
  Scenario s = loadScenario("");
  s.has_articulated = false;
  const StaticPostures p(s);
  EXPECT_EQ(p.size(), 0u);
  EXPECT_FALSE(p.canLiftStatically(Vec2(0.05, 0.5), 0.1));
}

}  // namespace
}  // namespace dynlift
