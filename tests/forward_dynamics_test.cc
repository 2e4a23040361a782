// The forward lift: the rigid lock impact's identities, bad input on the command line, and the
// stdout silencer. (The whole compliant lift takes about a minute of CPU: see the report.)
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "model/scenario.h"
#include "run_command.h"
#include "solver/forward/forward_model.h"
#include "solver/forward/stdout_silencer.h"
#include "solver/forward/tracking_controller.h"
#include "solver/whole_motion.h"

namespace dynlift {
namespace {

// Rigid-body identities of one solve: rounding of a 9-dof system's momenta.
constexpr double kIdentityTol = 1e-9;

struct ImpactCase {
  Scenario s;
  SimTK::State state;
};

// The lock impact at t_f/2 from the plan's pre-impact pose and rates.
TEST(ForwardImpact, FloorImpulseIsTheChangeOfMomentumAndMatchesDenseKkt) {
  Scenario s = loadScenario("");
  s.object.inertia = forwardBoxInertia(s);
  const WholeMotion w = simulateWholeMotion(s, DesignMode::paper, 1e-3);
  const JointPlan plan(w, w.design.C.x(), 0.0);
  const JointReference r = plan.at(plan.impactTime() - 1e-9);
  for (const bool hold_foot : {true, false}) {
    const ForwardModel model(s, {ContactModel::rigid, true, true});
    SimTK::State st = model.makeState(r.q, r.qd);
    Vec2 p0, p1;
    double L0, L1;
    model.calcMomentum(st, p0, L0);
    model.engageLock(st);
    const ForwardModel::LockImpact imp = model.applyLockImpact(st, hold_foot, 1e-5);
    model.calcMomentum(st, p1, L1);
    Vec2 J(0, 0);
    for (const ContactForce2& f : imp.impulse) J += Vec2(f.friction, f.normal);
    EXPECT_NEAR((p1 - p0 - J).norm(), 0, kIdentityTol * (1 + p0.norm())) << "hold_foot " << hold_foot;
    EXPECT_LT(imp.kkt_max_difference, kIdentityTol);
    // The locked arm and grasp move no more.
    const auto u = model.getJointU(st);
    EXPECT_NEAR(u[3], 0, kIdentityTol);
    EXPECT_NEAR(u[4], 0, kIdentityTol);
    EXPECT_NEAR(u[5], 0, kIdentityTol);
    // The box leaves the floor: its corners take no (pulling) impulse.
    EXPECT_FALSE(imp.active[kBoxNear] || imp.active[kBoxFar]);
    if (hold_foot) {
      EXPECT_NEAR(model.getFootPose(st)[0], 0, 1e-12);
    }
  }
}

TEST(StdoutSilencer, SwallowsLibraryPrintsAndRestores) {
  ::testing::internal::CaptureStdout();
  {
    StdoutSilencer quiet;
    std::printf("DBG: hidden\n");
    std::cout << "DBG: hidden too\n";
  }
  std::printf("shown\n");
  std::fflush(stdout);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "shown\n");
}

TEST(ForwardCli, BadControlGainIsRejectedNamingTheKey) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "dynlift_forward_bad";
  std::filesystem::remove_all(out);
  const testing::CommandResult r = testing::runDynlift("simulate --forward --set control.kp=-1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("control.kp"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace dynlift
