// `dynlift sweep`: the same numbers as individual design/verify runs, the same with 1 thread
// and many, a map boundary that agrees with bisection, and bad specs rejected.
#include "verify/studies/sweep.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/random_scenario.h"
#include "tests/run_command.h"
#include "verify/verification.h"

namespace dynlift {
namespace {

Scenario withValue(Scenario s, const std::string& key, double v) {
  setScenarioValue(s, key, v);
  return s;
}

TEST(Sweep, GridPointsAreTheIndividualRuns) {
  const Scenario base = testing::defaultScenario();
  for (DesignMode mode : {DesignMode::paper, DesignMode::exact}) {
    const SweepAxis x = parseSweepAxis("object.grasp.x=0.45:0.6:3", base);
    const SweepAxis y = parseSweepAxis("object.mass=2:6:3", base);
    const SweepResult r = runSweep(base, mode, x, y, 2);
    ASSERT_EQ(r.points.size(), 9u);
    for (int iy = 0; iy < 3; ++iy)
      for (int ix = 0; ix < 3; ++ix) {
        const SweepPoint& p = r.points[iy * 3 + ix];
        EXPECT_EQ(p.x, x.value(ix));
        EXPECT_EQ(p.y, y.value(iy));
        const Scenario s = withValue(withValue(base, "object.grasp.x", p.x), "object.mass", p.y);
        const Design d = calcDesign(s, mode);
        EXPECT_EQ(p.L_B, d.L_B);
        EXPECT_EQ(p.lift_angle_deg, d.lift_angle_deg);
        const Verification v = calcVerification(s, mode);
        EXPECT_NEAR(p.foot_impulse_x, v.pinned_impact.foot_impulse.x(), 1e-12 * v.free_impact.linear_momentum_pre.norm());
        EXPECT_NEAR(p.foot_impulse_z, v.pinned_impact.foot_impulse.y(), 1e-12 * v.free_impact.linear_momentum_pre.norm());
        EXPECT_NEAR(p.L_B_pre_ratio, v.pinned_impact.L_B_pre / d.L_B, 1e-12);
        if (mode == DesignMode::paper) {
          EXPECT_EQ(p.pendulum, toString(v.pendulum.outcome));
        }
        if (mode == DesignMode::paper && v.pendulum.outcome == PendulumOutcome::falls_back && p.dynamic_ok) {
          EXPECT_NEAR(p.final_angle, v.pendulum.extreme_angle, 1e-8);
        }
      }
  }
}

TEST(Sweep, OneThreadAndManyGiveTheSameResults) {
  const Scenario base = testing::defaultScenario();
  const SweepAxis x = parseSweepAxis("object.grasp.x=0.3:0.8:7", base);
  const SweepAxis y = parseSweepAxis("object.mass=0.5:25:6", base);
  const SweepResult one = runSweep(base, DesignMode::exact, x, y, 1);
  const SweepResult many = runSweep(base, DesignMode::exact, x, y, 4);
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(formatSweepCsv(one), formatSweepCsv(many));
}

TEST(Sweep, LargestLiftableMassAgreesWithBisection) {
  const Scenario base = testing::defaultScenario();
  const SweepAxis x = parseSweepAxis("object.grasp.x=0.4:0.7:3", base);
  const SweepAxis y = parseSweepAxis("object.mass=0.5:30:60", base);
  const SweepResult r = runSweep(base, DesignMode::exact, x, y, 2);
  const auto largest = largestDynamicY(r);
  const double dy = (y.to - y.from) / (y.n - 1);
  for (const auto& [xv, m_grid] : largest) {
    ASSERT_FALSE(std::isnan(m_grid)) << "x = " << xv;
    // Bisection on the mass at this distance, on the same per-point evaluation. A lambda may
    // not capture a structured binding before C++20 (clang 14 refuses it): capture a copy.
    const double x_c = xv;
    auto ok = [&](double m) {
      const SweepResult one = runSweep(withValue(base, "object.grasp.x", x_c), DesignMode::exact,
                                       parseSweepAxis("object.mass=" + std::to_string(m) + ":" + std::to_string(m) + ":1", base),
                                       std::nullopt, 1);
      return one.points[0].dynamic_ok;
    };
    double lo = m_grid, hi = m_grid + dy;
    ASSERT_TRUE(ok(lo));
    if (hi <= y.to) {
      ASSERT_FALSE(ok(hi)) << "x = " << xv;
    }
    for (int i = 0; i < 30; ++i) (ok(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    EXPECT_GE(lo, m_grid - 1e-9);
    EXPECT_LT(lo, m_grid + dy);
  }
  // Heavier boxes are harder: the largest mass does not grow with distance here.
  EXPECT_GE(largest.front().second, largest.back().second);
}

TEST(Sweep, StaticLiftIsJudgedFromTheStartingPosture) {
  const Scenario base = testing::defaultScenario();
  auto point = [&](const Scenario& s, double m) {
    return runSweep(s, DesignMode::exact, parseSweepAxis("object.mass=" + std::to_string(m) + ":" + std::to_string(m) + ":1", base),
                    std::nullopt, 1)
        .points[0];
  };
  // The paper's box: from D0 the common CoM is ahead of the toe (conventions §8).
  const SweepPoint paper = point(base, 4.5);
  EXPECT_GT(paper.static_com_x, base.robot.toe);
  EXPECT_FALSE(paper.static_ok);
  EXPECT_EQ(paper.cls, PointClass::dynamic_lift);
  // A short path from a torso over the foot: the light near box can then be lifted statically.
  Scenario back = withValue(withValue(withValue(base, "impact.torso_com.x", 0.01), "object.grasp.x", 0.3),
                            "preliminary.path_length", 0.05);
  const SweepPoint near = point(back, 0.5);
  EXPECT_LE(near.static_com_x, base.robot.toe);
  EXPECT_TRUE(near.static_ok);
  // Some crouched posture holds a light near box; nothing holds 20 kg at 0.8 m, where even the
  // torso at the heel leaves the common CoM ahead of the toe.
  EXPECT_TRUE(point(withValue(base, "object.grasp.x", 0.3), 0.5).static_any_posture);
  EXPECT_FALSE(point(withValue(base, "object.grasp.x", 0.8), 20).static_any_posture);
}

TEST(Sweep, InvalidPointsAreClassifiedNotFatal) {
  const Scenario base = testing::defaultScenario();
  const SweepResult r = runSweep(base, DesignMode::paper, parseSweepAxis("object.mass=-1:1:3", base), std::nullopt, 1);
  EXPECT_EQ(r.points[0].cls, PointClass::infeasible);
  EXPECT_NE(r.points[0].reason.find("object.mass"), std::string::npos);
}

TEST(SweepCli, BadSpecsExitTwo) {
  for (const char* args : {"sweep --x object.colour=1:2:3", "sweep --x object.mass=1:2:0",
                           "sweep --x object.mass=3:2:4", "sweep --x object.mass=1:2",
                           "sweep --x object.grasp=0.4:0.6:3", "sweep --x object.mass=a:2:3",
                           "sweep --x object.mass=1:2:3 --y object.mass=1:2:3", "sweep"}) {
    const testing::CommandResult r = testing::runDynlift(std::string(args) + " --out /tmp/dynlift_sweep_bad");
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/dynlift_sweep_bad"));
}

TEST(SweepCli, WritesTheCsv) {
  const std::string dir = "/tmp/dynlift_sweep_" + std::to_string(::getpid());
  const testing::CommandResult r =
      testing::runDynlift("sweep --x object.grasp.x=0.4:0.6:4 --y object.mass=1:9:3 --mode exact --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = testing::readFile(dir + "/sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find(',', csv.find(',') + 1)), "object.grasp.x,object.mass");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dynlift
