// The paper's claims on a forward run, each on hand-made samples that put it just inside and
// just beyond its threshold; and the forward poses against the model's own lengths and the
// run's measured box pose.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/scenario.h"
#include "solver/forward/forward_claims.h"
#include "solver/forward/forward_pose.h"
#include "solver/forward/forward_simulation.h"

namespace dynlift {
namespace {

using T = OutcomeThresholds;
using C = ClaimThresholds;

// A still run: the foot flat at B loaded evenly, the box resting until t_f/2 = 0.5 s, then
// lifted clear; ZMP steady at 0.
ForwardResult stillRun() {
  ForwardResult r{};
  r.heel = -0.1, r.toe = 0.1, r.t_impact = 0.5;
  for (int k = 0; k <= 100; ++k) {
    ForwardSample m{};
    m.t = 0.01 * k;
    m.phase = m.t < r.t_impact ? ForwardPhase::preliminary : ForwardPhase::after_impact;
    m.foot = {0, 0, 0};
    const bool down = m.t < r.t_impact;
    m.contact[kHeel].normal = m.contact[kToe].normal = 300;
    m.contact[kBoxNear].normal = m.contact[kBoxFar].normal = down ? 10 : 0;
    m.height = {0, 0, down ? 0.0 : 0.01, down ? 0.0 : 0.01};
    m.zmp_x = 0, m.foot_zmp_x = 0;
    r.samples.push_back(m);
  }
  return r;
}

// The claims that fail, by id.
std::vector<std::string> failing(const ForwardResult& r) {
  std::vector<std::string> out;
  for (const ClaimVerdict& v : calcClaimVerdicts(r))
    if (!v.holds) out.push_back(v.id);
  return out;
}

using V = std::vector<std::string>;

TEST(ForwardClaims, AStillRunKeepsEveryClaim) {
  const std::vector<ClaimVerdict> v = calcClaimVerdicts(stillRun());
  ASSERT_EQ(v.size(), 9u);
  for (const ClaimVerdict& c : v) {
    EXPECT_TRUE(c.holds) << c.id << ": " << c.measured;
    EXPECT_FALSE(c.claim.empty());
    EXPECT_FALSE(c.measured.empty());
  }
}

TEST(ForwardClaims, EachClaimFailsOnItsOwnMeasure) {
  auto with = [](auto change) {
    ForwardResult r = stillRun();
    change(r);
    return failing(r);
  };
  EXPECT_EQ(with([](ForwardResult& r) { r.box_slide_max = 1.01 * T::kBoxSlide; }), V{"box_no_slip"});
  EXPECT_EQ(with([](ForwardResult& r) { r.box_slide_max = 0.99 * T::kBoxSlide; }), V{});
  // Far corner up: the box turns about edge 1, towards the robot.
  EXPECT_EQ(with([](ForwardResult& r) { r.samples[10].height[kBoxFar] = 1.01 * T::kBoxTip; }), V{"box_no_backward_lean"});
  EXPECT_EQ(with([](ForwardResult& r) { r.samples[10].height[kBoxNear] = 1.01 * T::kBoxTip; }), V{"box_no_forward_lean"});
  EXPECT_EQ(with([](ForwardResult& r) {
              r.samples[10].height[kBoxNear] = r.samples[10].height[kBoxFar] = 0.99 * T::kBoxTip;
            }),
            V{});
  EXPECT_EQ(with([](ForwardResult& r) {
              r.samples[10].height[kBoxNear] = r.samples[10].height[kBoxFar] = 1.01 * T::kBoxTip;
            }),
            (V{"box_no_backward_lean", "box_no_forward_lean", "box_stays_down"}));
  EXPECT_EQ(with([](ForwardResult& r) { r.foot_slip_max = 1.01 * T::kSlip; }), V{"foot_no_slip"});
  EXPECT_EQ(with([](ForwardResult& r) { r.foot_lift_max = 1.01 * T::kHop; }), V{"foot_no_hop"});
  EXPECT_EQ(with([](ForwardResult& r) { r.outcomes = {"followed_plan", "tumbled_forward"}; }), V{"no_tumble"});
  EXPECT_EQ(with([](ForwardResult& r) { r.outcomes = {"fell_back"}; }), V{"no_tumble"});
  EXPECT_EQ(with([](ForwardResult& r) { r.outcomes = {"followed_plan", "foot_slipped"}; }), V{});
  // The foot's CoP on the toe, or the box still loaded after the lock's window.
  EXPECT_EQ(with([](ForwardResult& r) { r.samples[70].foot_zmp_x = r.toe - 0.99 * C::kZmpEdge; }), V{"zmp_in_support"});
  EXPECT_EQ(with([](ForwardResult& r) { r.samples[70].foot_zmp_x = r.toe - 1.01 * C::kZmpEdge; }), V{});
  EXPECT_EQ(with([](ForwardResult& r) { r.samples[70].contact[kBoxFar].normal = 1; }), V{"zmp_in_support"});
  // Within the window the box may still touch (the compliant lock's transient).
  EXPECT_EQ(with([](ForwardResult& r) { r.samples[53].contact[kBoxFar].normal = 1; }), V{});
  // The edge is the foot's present one: a foot slid forward by 5 mm moves it.
  EXPECT_EQ(with([](ForwardResult& r) {
              r.samples[70].foot[0] = 0.005;
              r.samples[70].foot_zmp_x = r.toe + 0.005 - 1.01 * C::kZmpEdge;
            }),
            V{});
  // The ZMP's move within the window after the lock, against a tenth of the foot (20 mm).
  const double limit = C::kZmpJumpFraction * 0.2;
  EXPECT_EQ(with([&](ForwardResult& r) { r.samples[54].zmp_x = 1.01 * limit; }), V{"zmp_small_change"});
  EXPECT_EQ(with([&](ForwardResult& r) { r.samples[54].zmp_x = -0.99 * limit; }), V{});
  EXPECT_EQ(with([&](ForwardResult& r) { r.samples[60].zmp_x = 1.01 * limit; }), V{}) << "after the window";
}

// The drawn points come from the forward model's kinematics: the links keep the scenario's
// lengths, the grasp is where the run measured the box, the sole's ends are the foot pose's.
TEST(ForwardPose, LinksKeepTheirLengthsAndTheGraspIsTheMeasuredBox) {
  const Scenario s = loadScenario("");
  ForwardOptions o;
  o.t_stop = 0.6;  // through the arm lock at t_f/2 = 0.5 s
  const ForwardResult r = simulateForward(s, DesignMode::paper, o);
  ASSERT_GT(r.samples.size(), 500u);
  const std::vector<ForwardPose> poses = calcForwardPoses(s, r.samples);
  ASSERT_EQ(poses.size(), r.samples.size());
  const double tol = 1e-12;  // lengths and positions of O(1 m) through a few rotations
  for (std::size_t i = 0; i < poses.size(); i += 50) {
    const ForwardPose& p = poses[i];
    const ForwardSample& m = r.samples[i];
    SCOPED_TRACE("t = " + std::to_string(m.t));
    EXPECT_NEAR((p.knee - p.ankle).norm(), s.legs.shank_length, tol);
    EXPECT_NEAR((p.hip - p.knee).norm(), s.legs.thigh_length, tol);
    EXPECT_NEAR((p.hip - p.torso).norm(), s.torso.hip.norm(), tol);
    EXPECT_NEAR((p.shoulder - p.torso).norm(), s.torso.shoulder.norm(), tol);
    EXPECT_NEAR((p.elbow - p.shoulder).norm(), s.arms.upper_arm_length, tol);
    EXPECT_NEAR((p.wrist - p.elbow).norm(), s.arms.forearm_length, tol);
    EXPECT_NEAR((p.grasp - p.wrist).norm(), s.arms.hand_length, tol);
    EXPECT_NEAR(p.grasp.x(), m.box[0], 1e-12);
    EXPECT_NEAR(p.grasp.y(), m.box[1], 1e-12);
    const double c = std::cos(m.foot[2]), sn = std::sin(m.foot[2]);
    EXPECT_NEAR(p.heel.x(), m.foot[0] + s.robot.heel * c, tol);
    EXPECT_NEAR(p.heel.y(), m.foot[1] + s.robot.heel * sn, tol);
    EXPECT_NEAR(p.toe.x(), m.foot[0] + s.robot.toe * c, tol);
    EXPECT_NEAR(p.ankle.x(), m.foot[0] - s.legs.ankle_height * sn, tol);
    EXPECT_NEAR(p.ankle.y(), m.foot[1] + s.legs.ankle_height * c, tol);
  }
}

}  // namespace
}  // namespace dynlift
