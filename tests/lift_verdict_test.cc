// The one criterion of "does the lift succeed" (model/lift_verdict.h): its classes on
// hand-made evidence, and the same verdict for the default scenario in every output that
// states one: `simulate`'s summary.json (through the executable), a one-point `sweep` and
// `optimize`'s evaluation, in every mode.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/lift_verdict.h"
#include "tests/run_command.h"
#include "verify/output/simulate_report.h"
#include "verify/studies/optimize.h"
#include "verify/studies/sweep.h"

namespace dynlift {
namespace {

// A lift that meets everything: upright, the box at its designed height, the floor pushing.
LiftEvidence good() {
  LiftEvidence e;
  e.foot_impulse = Vec2(0.3, 2.0);
  e.impulse_scale = 10;
  e.phi_A = 0.12;
  e.final_angle = 0;
  e.box_rise = e.design_rise = 0.06;
  return e;
}

TEST(LiftVerdict, EveryShortfallIsNamedWorstFirst) {
  EXPECT_EQ(calcLiftVerdict(good()).verdict, LiftVerdictClass::succeeds);
  EXPECT_TRUE(calcLiftVerdict(good()).success);
  EXPECT_TRUE(calcLiftVerdict(good()).reasons.empty());

  LiftEvidence e = good();
  e.box_rise = 0.05;  // upright, but the box 1 cm short of its designed rise
  EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::partial);
  e.final_angle = 0.1;  // and held 0.1 rad short of upright
  EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::held_short);
  e.constraints_hold = false;
  EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::unsupported);
  e.zmp_inside_support = false;
  EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::zmp_outside);
  e.fell_back = true;
  EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::falls_back);
  e.foot_impulse = Vec2(0, -1);  // the floor would have to pull the foot down
  const LiftVerdict v = calcLiftVerdict(e);
  EXPECT_EQ(v.verdict, LiftVerdictClass::hops);
  EXPECT_TRUE(v.hops);
  EXPECT_FALSE(v.success);
  ASSERT_EQ(v.reasons.size(), 4u);  // hops, falls back, ZMP, (15)-(20): a fall has no held angle
  EXPECT_EQ(v.reasons[0].rfind("hops", 0), 0u);

  LiftEvidence lf = good();
  lf.left_floor = true;  // the continuous floor reaction fails: a hop too
  EXPECT_EQ(calcLiftVerdict(lf).verdict, LiftVerdictClass::hops);
  LiftEvidence none;
  none.ran = false;
  none.failure = "invalid: out of reach";
  EXPECT_EQ(calcLiftVerdict(none).verdict, LiftVerdictClass::invalid);
  EXPECT_EQ(calcLiftVerdict(none).reasons.at(0), "invalid: out of reach");
}

// Forward dynamics' evidence of a clean lift: every measured quantity far inside its limit.
LiftEvidence goodForward() {
  LiftEvidence e = good();
  e.impulse_scale = 0;  // forward dynamics prescribes no impulse
  e.foot_lift = 0;
  e.foot_slip = 0.2 * kSlipDrift;
  e.foot_rotation = 0;
  e.box_slide = 0;
  e.box_corner_lift = 0;
  e.tracking_error = 0.01;
  return e;
}

TEST(LiftVerdict, EveryClassHasOneNameThatReadsBack) {
  std::vector<std::string> names;
  for (LiftVerdictClass c : allLiftVerdictClasses()) {
    LiftVerdictClass back = LiftVerdictClass::succeeds;
    ASSERT_TRUE(parseLiftVerdictClass(toString(c), &back)) << toString(c);
    EXPECT_EQ(back, c);
    EXPECT_EQ(std::count(names.begin(), names.end(), toString(c)), 0) << toString(c);
    names.push_back(toString(c));
  }
  EXPECT_EQ(names.size(), 13u);
  EXPECT_EQ(names.front(), "invalid");  // worst first
  EXPECT_EQ(names.back(), "succeeds");
  LiftVerdictClass c;
  EXPECT_FALSE(parseLiftVerdictClass("lifted", &c));  // forward's old event is no verdict
}

// Each forward threshold decides its class when clearly crossed (50 % over), and is
// borderline within kBorderlineBand either side of it (1 % over, 1 % under).
TEST(LiftVerdict, ForwardThresholdsAreBorderlineNearTheirLimit) {
  EXPECT_EQ(calcLiftVerdict(goodForward()).verdict, LiftVerdictClass::succeeds);
  struct Case {
    double LiftEvidence::*field;
    double limit;
    LiftVerdictClass cls;
  };
  const Case cases[] = {{&LiftEvidence::foot_lift, kHopLift, LiftVerdictClass::hops},
                        {&LiftEvidence::foot_slip, kSlipDrift, LiftVerdictClass::slips},
                        {&LiftEvidence::foot_rotation, kTumbleAngle, LiftVerdictClass::tumbles},
                        {&LiftEvidence::box_slide, kBoxDisturbance, LiftVerdictClass::box_disturbed},
                        {&LiftEvidence::box_corner_lift, kBoxDisturbance, LiftVerdictClass::box_disturbed},
                        {&LiftEvidence::tracking_error, kTrackingLimit, LiftVerdictClass::tracking_lost}};
  for (const Case& c : cases) {
    for (double f : {0.99, 1.01}) {
      LiftEvidence e = goodForward();
      e.*c.field = f * c.limit;
      const LiftVerdict v = calcLiftVerdict(e);
      EXPECT_EQ(v.verdict, LiftVerdictClass::borderline) << toString(c.cls) << " at " << f;
      ASSERT_EQ(v.shortfalls.size(), 1u) << toString(c.cls);
      EXPECT_TRUE(v.shortfalls[0].borderline);
      EXPECT_EQ(v.shortfalls[0].fails, f > 1);
    }
    LiftEvidence e = goodForward();
    e.*c.field = 1.5 * c.limit;
    EXPECT_EQ(calcLiftVerdict(e).verdict, c.cls) << toString(c.cls);
    e.*c.field = (1 - 1.01 * kBorderlineBand) * c.limit;  // just outside the band, under the limit
    EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::succeeds) << toString(c.cls);
  }
}

// Across the two contact models: 1 % over in one and 1 % under in the other is borderline
// (both numbers and the limit in the sentence); 50 % over in both decides; a clear failure in
// one and a clear pass in the other (they disagree) is borderline too.
TEST(LiftVerdict, TheJudgesDisagreeingIsBorderline) {
  const auto slip = [](double a, double b) {
    LiftEvidence ea = goodForward(), eb = goodForward();
    ea.foot_slip = a * kSlipDrift;
    eb.foot_slip = b * kSlipDrift;
    return calcDesignVerdict("Test design", {"forward (compliant)", "forward (rigid)"},
                             {calcLiftVerdict(ea), calcLiftVerdict(eb)}, "");
  };
  const DesignVerdict near = slip(1.01, 0.99);
  EXPECT_EQ(near.verdict, LiftVerdictClass::borderline);
  ASSERT_EQ(near.shortfalls.size(), 1u);
  EXPECT_DOUBLE_EQ(near.shortfalls[0].value, 0.99 * kSlipDrift);
  EXPECT_DOUBLE_EQ(near.shortfalls[0].value_max, 1.01 * kSlipDrift);
  EXPECT_NE(near.sentence.find("0.99–1.01 mm against 1 mm (borderline)"), std::string::npos) << near.sentence;
  EXPECT_EQ(near.sentence.rfind("Test design: borderline — ", 0), 0u) << near.sentence;
  EXPECT_EQ(slip(1.5, 1.5).verdict, LiftVerdictClass::slips);
  EXPECT_EQ(slip(1.5, 1.5).sentence.rfind("Test design: fails (slips) — ", 0), 0u) << slip(1.5, 1.5).sentence;
  EXPECT_EQ(slip(2.0, 0.5).verdict, LiftVerdictClass::borderline);
  EXPECT_EQ(slip(0.5, 0.5).verdict, LiftVerdictClass::succeeds);
  // A judge that could not run leaves the verdict to the other; none: invalid.
  LiftEvidence failed;
  failed.ran = false;
  failed.failure = "diverged";
  LiftEvidence bad = goodForward();
  bad.foot_slip = 3 * kSlipDrift;
  const DesignVerdict one = calcDesignVerdict("T", {"a", "b"}, {calcLiftVerdict(bad), calcLiftVerdict(failed)}, "");
  EXPECT_EQ(one.verdict, LiftVerdictClass::slips);
  EXPECT_NE(one.sentence.find("b could not run"), std::string::npos) << one.sentence;
  EXPECT_EQ(calcDesignVerdict("T", {"a", "b"}, {calcLiftVerdict(failed), calcLiftVerdict(failed)}, "").verdict,
            LiftVerdictClass::invalid);
}

// The fix, falsified: forward dynamics' old `lifted` compared the end with the plan's own end.
// A run that ends as far short of upright as its plan is held_short by the one criterion.
TEST(LiftVerdict, ShortOfUprightIsNeverSuccessWhateverThePlanDid) {
  LiftEvidence e = goodForward();
  e.final_angle = 8.7 * kPi / 180;  // the default scenario's forward runs stop about this short
  e.box_rise = 0.013;
  const LiftVerdict v = calcLiftVerdict(e);
  EXPECT_EQ(v.verdict, LiftVerdictClass::held_short);
  EXPECT_FALSE(v.success);
  e.final_angle = 1.01 * kReachedFraction * e.phi_A;  // just beyond the upright tolerance: no band
  e.box_rise = e.design_rise;
  EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::held_short);
}

TEST(LiftVerdict, TolerancesAreTheNamedFractions) {
  LiftEvidence e = good();
  e.final_angle = kReachedFraction * e.phi_A;  // at the edge: reached
  EXPECT_TRUE(calcLiftVerdict(e).reached_upright);
  e.final_angle = 1.01 * kReachedFraction * e.phi_A;
  EXPECT_FALSE(calcLiftVerdict(e).reached_upright);
  e = good();
  e.box_rise = (1 - 1.01 * kReachedFraction) * e.design_rise;
  EXPECT_EQ(calcLiftVerdict(e).verdict, LiftVerdictClass::partial);
  e = good();
  e.foot_impulse = Vec2(0, -0.5 * kHopFraction * e.impulse_scale);  // rounding, not a pull
  EXPECT_FALSE(calcLiftVerdict(e).hops);
  e.foot_impulse = Vec2(0, -2 * kHopFraction * e.impulse_scale);
  EXPECT_TRUE(calcLiftVerdict(e).hops);
}

// The grasp point turned rigidly about B from φ_A to upright is the design's C_s (Fig. 10),
// computed by calcDesign() independently.
TEST(LiftVerdict, GraspRiseAtUprightIsTheDesignsZLift) {
  for (DesignMode mode : {DesignMode::paper, DesignMode::printed, DesignMode::exact}) {
    const Design d = calcDesign(loadScenario(""), mode);
    EXPECT_NEAR(calcGraspRise(d.C, d.phi_A, 0), d.z_lift - d.C.y(), 1e-15) << toString(mode);
    EXPECT_EQ(calcGraspRise(d.C, d.phi_A, d.phi_A), 0.0);
  }
}

// The same verdict for the same model, whichever output states it. simulate and optimize run
// the articulated model; sweep runs it with SweepModel::articulated.
TEST(LiftVerdict, SimulateSweepAndOptimizeAgreeInEveryMode) {
  const Scenario s = loadScenario("");
  for (DesignMode mode : {DesignMode::paper, DesignMode::printed, DesignMode::exact}) {
    const std::string m = toString(mode);
    const testing::CommandResult r =
        testing::runDynlift("simulate --json --mode " + m + " --out " + ::testing::TempDir() + "lift_verdict_" + m);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The articulated model's own verdict; `verdict` itself is the design's (forward judges).
    const nlohmann::json sim = nlohmann::json::parse(r.out).at("models").at("articulated");

    const SweepAxis x{"object.mass", s.object.mass, s.object.mass, 1};
    const SweepResult sw = runSweep(s, mode, x, std::nullopt, 1, {}, SweepModel::articulated);
    ASSERT_EQ(sw.points.size(), 1u);
    const SweepPoint& p = sw.points[0];

    const PostureMargins opt = evaluatePosture(s, 1e-3, nullptr, mode);
    ASSERT_TRUE(opt.simulated) << opt.failure;

    EXPECT_EQ(sim.at("class").get<std::string>(), toString(p.verdict)) << m;
    EXPECT_EQ(sim.at("class").get<std::string>(), toString(opt.verdict.verdict)) << m;
    EXPECT_EQ(sim.at("success").get<bool>(), p.dynamic_ok) << m;
    EXPECT_EQ(sim.at("success").get<bool>(), opt.verdict.success) << m;
    // The measured quantities behind it, to the JSON's 17 digits.
    EXPECT_DOUBLE_EQ(sim.at("foot_impulse")[1].get<double>(), p.foot_impulse_z) << m;
    EXPECT_DOUBLE_EQ(sim.at("foot_impulse")[1].get<double>(), opt.verdict.foot_impulse.y()) << m;
    EXPECT_DOUBLE_EQ(sim.at("box_rise").get<double>(), opt.verdict.box_rise) << m;
    EXPECT_DOUBLE_EQ(sim.at("held_angle_deg").get<double>(), opt.verdict.held_angle * 180 / M_PI) << m;

    // The plan's pinned impact asks the floor and the pivot at B to pull in every mode, but
    // the floor itself (the foot held, the legs passive) pushes in paper and exact: there the
    // articulated lift is held short of upright, and only printed hops.
    WholeMotion w;
    evaluatePosture(s, 1e-3, &w, mode);
    EXPECT_LT(w.impact.plan_impulse.y(), 0) << m;
    EXPECT_EQ(w.impact.foot_impulse.y() > 0, mode != DesignMode::printed) << m;
    EXPECT_EQ(sim.at("class").get<std::string>(), mode == DesignMode::printed ? "hops" : "held_short") << m;
  }
}

// The reduced model's sweep names the same criterion: its exact design puts the CoPn at B
// (J_B = 0, no hop) and reaches upright, so it succeeds; the paper's design hops.
TEST(LiftVerdict, ReducedSweepUsesTheSameCriterion) {
  const Scenario s = loadScenario("");
  const SweepAxis x{"object.mass", s.object.mass, s.object.mass, 1};
  const SweepPoint exact = runSweep(s, DesignMode::exact, x, std::nullopt, 1).points.at(0);
  EXPECT_EQ(exact.verdict, LiftVerdictClass::succeeds) << exact.reason;
  EXPECT_TRUE(exact.dynamic_ok);
  const SweepPoint paper = runSweep(s, DesignMode::paper, x, std::nullopt, 1).points.at(0);
  EXPECT_EQ(paper.verdict, LiftVerdictClass::hops) << paper.reason;
  EXPECT_LT(paper.foot_impulse_z, 0);
  EXPECT_FALSE(paper.dynamic_ok);
}

// One sign for the foot (conventions §1): f_foot is the floor's force on the robot. Held
// still at the end, the floor carries robot and box: f_foot = (0, (m_rob + m_obj) g), by
// statics alone; and it pushes up (z > 0) at every sample of a motion that stays on the floor.
TEST(LiftVerdict, FootForceIsTheFloorsOnTheRobot) {
  const Scenario s = loadScenario("");
  for (DesignMode mode : {DesignMode::paper, DesignMode::exact}) {
    const WholeMotion w = simulateWholeMotion(s, mode);
    ASSERT_NE(w.outcome, LiftOutcome::left_floor);
    const MotionSample& last = w.samples.back();
    ASSERT_EQ(last.phase, MotionPhase::hold);
    const double W = (s.robot.mass + s.object.mass) * s.world.gravity;
    EXPECT_NEAR(last.f_foot.y(), W, 1e-12 * W) << toString(mode);
    EXPECT_NEAR(last.f_foot.x(), 0, 1e-12 * W) << toString(mode);
    for (const MotionSample& m : w.samples) ASSERT_GT(m.f_foot.y(), 0) << toString(mode) << " t = " << m.t;
  }
}

}  // namespace
}  // namespace dynlift
