// The whole lift on the articulated model: the light-limb model must collapse onto the reduced
// model of `verify`; realistic limbs must differ; IK, bookkeeping and the static premise.
#include "solver/motion/whole_motion.h"

#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/articulated_kinematics.h"
#include "solver/models/articulated_model.h"
#include "model/torso_trajectory.h"
#include "model/two_link_ik.h"
#include "model/zmp.h"
#include "solver/impact/impact.h"
#include "solver/impact/plastic_impact.h"
#include "tests/run_command.h"
#include "verify/verification.h"

namespace dynlift {
namespace {

const std::string kData = std::string(DYNLIFT_SOURCE_DIR) + "/data/";

Scenario lightLimbs() { return loadScenario(kData + "hrp2_box_light_limbs.toml"); }
Scenario realistic() { return loadScenario(""); }

// The reduced model's ZMP during the preliminary motion, from first principles: the torso
// (m_rob, I_rob) on its cam-curve trajectory and the box resting on the floor.
double reducedZmp(const Design& d, double t) {
  const TorsoState ts = calcTorsoState(d, t);
  // The torso turns counter-clockwise by q(t): its angular acceleration is q̈ = alpha_dot.
  return calcZmpX({{d.m_rob, d.I_rob, ts.position, ts.acceleration, ts.alpha_dot},
                   {d.m_obj, d.I_obj, d.C, Vec2(0, 0), 0}},
                  d.g);
}

class LightLimbs : public ::testing::TestWithParam<DesignMode> {};

TEST_P(LightLimbs, PreliminaryZmpIsTheReducedModels) {
  const WholeMotion w = simulateWholeMotion(lightLimbs(), GetParam());
  int n = 0;
  for (const MotionSample& m : w.samples)
    if (m.phase == MotionPhase::preliminary) {
      EXPECT_NEAR(m.zmp_x, reducedZmp(w.design, m.t), 1e-4) << "t = " << m.t;
      ++n;
    }
  EXPECT_GT(n, 100);
}

TEST_P(LightLimbs, ZmpStaysAtBAfterTheImpact) {
  const WholeMotion w = simulateWholeMotion(lightLimbs(), GetParam());
  for (const MotionSample& m : w.samples)
    if (m.phase == MotionPhase::pendulum && !(w.braking.braked && m.t > w.braking.start_time)) {
      EXPECT_NEAR(m.zmp_x, 0.0, 1e-4) << "t = " << m.t;
    }
}

TEST_P(LightLimbs, ImpactIsTheReducedPinnedImpact) {
  const WholeMotion w = simulateWholeMotion(lightLimbs(), GetParam());
  ImpactSolver solver;
  const PinnedImpact p = solver.calcPinnedImpact(makeImpactInput(w.design));
  const ArticulatedImpact& a = w.impact;
  const double p_scale = p.linear_momentum_pre.norm();
  EXPECT_LE((a.linear_momentum_pre - p.linear_momentum_pre).norm(), 1e-4 * p_scale);
  EXPECT_LE((a.linear_momentum_post - p.linear_momentum_post).norm(), 1e-4 * p_scale);
  EXPECT_LE(std::abs(a.L_B_post - p.L_B_post), 1e-4 * std::abs(p.L_B_post));
  EXPECT_LE(std::abs(a.omega_post - p.omega), 1e-4 * std::abs(p.omega));
  // The plan's pinned impact is the reduced one; with legs of 1e-4 of their mass, the pivot
  // takes it all and the passive legs pass almost nothing to the floor.
  EXPECT_LE((a.plan_impulse - p.foot_impulse).norm(), 1e-4 * std::max(p.foot_impulse.norm(), p_scale));
  EXPECT_LE((a.pin_impulse - p.foot_impulse).norm(), 1e-4 * std::max(p.foot_impulse.norm(), p_scale));
  EXPECT_LE(a.foot_impulse.norm(), 1e-4 * p_scale);
  EXPECT_LE(std::abs(a.kinetic_energy_post - p.kinetic_energy_post), 1e-4 * p.kinetic_energy_pre);
}

// The held-foot impact's free upper body: the reduced model's free impact, whose body point at B
// moves at the foot velocity v_B (zero only in the exact design).
TEST_P(LightLimbs, HeldFootImpactIsTheReducedFreeImpact) {
  const WholeMotion w = simulateWholeMotion(lightLimbs(), GetParam());
  ImpactSolver solver;
  const FreeImpact f = solver.calcFreeImpact(makeImpactInput(w.design));
  EXPECT_LE((w.impact.pivot_velocity_free - f.v_B).norm(), 1e-3 * f.v_A.norm());
}

INSTANTIATE_TEST_SUITE_P(AllModes, LightLimbs,
                         ::testing::Values(DesignMode::paper, DesignMode::printed, DesignMode::exact),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(LightLimbsOutcome, ExactReachesUprightPaperHoldsShortPrintedOvershoots) {
  EXPECT_EQ(simulateWholeMotion(lightLimbs(), DesignMode::exact).outcome, LiftOutcome::reached_upright);
  const WholeMotion paper = simulateWholeMotion(lightLimbs(), DesignMode::paper);
  EXPECT_EQ(paper.outcome, LiftOutcome::held_short_of_upright);
  // The reduced pendulum turns back where energy says (verify): the same angle here.
  const Verification v = calcVerification(loadScenario(""), DesignMode::paper);
  EXPECT_NEAR(paper.final_angle, v.pendulum.extreme_angle, 1e-2 * v.pendulum.extreme_angle);
  const WholeMotion printed = simulateWholeMotion(lightLimbs(), DesignMode::printed);
  EXPECT_EQ(printed.outcome, LiftOutcome::braked_after_upright);
  EXPECT_TRUE(printed.braking.braked);
  EXPECT_GT(printed.braking.torque, 0);
}

TEST(RealisticLimbs, DifferFromTheReducedModelAsTheyMust) {
  const WholeMotion w = simulateWholeMotion(realistic(), DesignMode::paper);
  ImpactSolver solver;
  const PinnedImpact p = solver.calcPinnedImpact(makeImpactInput(w.design));
  // 21.8 kg of limbs: the impact and the ZMP move by far more than the light-limb tolerance.
  EXPECT_GT((w.impact.foot_impulse - p.foot_impulse).norm(), 1e-2 * p.foot_impulse.norm());
  EXPECT_GT(std::abs(w.impact.L_B_post - p.L_B_post), 1e-3 * p.L_B_post);
  double max_dev = 0;
  for (const MotionSample& m : w.samples)
    if (m.phase == MotionPhase::preliminary) max_dev = std::max(max_dev, std::abs(m.zmp_x - reducedZmp(w.design, m.t)));
  EXPECT_GT(max_dev, 1e-2);
  // Still reported, every sample finite.
  for (const MotionSample& m : w.samples) {
    EXPECT_TRUE(std::isfinite(m.zmp_x));
    EXPECT_TRUE(std::isfinite(m.f_foot.norm()));
  }
}

TEST(Kinematics, TwoLinkIkReproducesTheTargetAndItsRates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 1000; ++i) {
    const double l1 = 0.2 + 0.3 * std::abs(U(rng)), l2 = 0.2 + 0.3 * std::abs(U(rng));
    Vec2 p(U(rng), U(rng));
    if (p.norm() > 0.98 * (l1 + l2) || p.norm() < 1.02 * std::abs(l1 - l2)) continue;
    const Vec2 v(U(rng), U(rng)), a(U(rng), U(rng));
    for (Bend bend : {Bend::counter_clockwise, Bend::clockwise}) {
      TwoLinkSolution k;
      ASSERT_TRUE(solveTwoLink(l1, l2, p, v, a, bend, k));
      const Vec2 end = l1 * Vec2(std::cos(k.a1), std::sin(k.a1)) + l2 * Vec2(std::cos(k.a2), std::sin(k.a2));
      EXPECT_LE((end - p).norm(), 1e-14);
      // Rates: advance by h along p(t) = p + v t + a t²/2 and difference the angles.
      const double h = 1e-6;
      TwoLinkSolution kp, km;
      solveTwoLink(l1, l2, p + v * h + 0.5 * a * h * h, v + a * h, a, bend, kp);
      solveTwoLink(l1, l2, p - v * h + 0.5 * a * h * h, v - a * h, a, bend, km);
      EXPECT_NEAR((kp.a1 - km.a1) / (2 * h), k.a1_dot, 1e-5 * (1 + std::abs(k.a1_dot)));
      EXPECT_NEAR((kp.a1_dot - km.a1_dot) / (2 * h), k.a1_ddot, 1e-4 * (1 + std::abs(k.a1_ddot)));
      EXPECT_NEAR((kp.a2_dot - km.a2_dot) / (2 * h), k.a2_ddot, 1e-4 * (1 + std::abs(k.a2_ddot)));
    }
  }
}

TEST(Kinematics, IkReproducesTheTorsoPoseAndGraspInSimbody) {
  // Simbody's forward kinematics of the IK's joint angles gives back the prescribed torso pose
  // and the grasp point.
  for (const Scenario& s : {realistic(), lightLimbs()}) {
    const Design d = calcDesign(s, DesignMode::paper);
    const PointMotion C{d.C, Vec2(0, 0), Vec2(0, 0)};
    ArticulatedState k_imp;
    KinematicsFailure f;
    const TorsoState ti = calcTorsoState(d, d.finish_time / 2);
    ASSERT_TRUE(solveArticulated(s, {{ti.position, ti.velocity, ti.acceleration}, ti.lean, -ti.omega, -ti.alpha_dot}, C, k_imp, f));
    const ArticulatedModel model(s, k_imp);
    SimTK::State st = model.makeState(ImpactConstraints::none);
    for (int i = 0; i <= 50; ++i) {
      const TorsoState ts = calcTorsoState(d, i * d.finish_time / 100);
      ArticulatedState k;
      ASSERT_TRUE(solveArticulated(s, {{ts.position, ts.velocity, ts.acceleration}, ts.lean, -ts.omega, -ts.alpha_dot}, C, k, f));
      model.setState(st, k, C, 0, 0);
      EXPECT_LE((model.findTorsoCoM(st) - ts.position).norm(), 1e-10);
      EXPECT_NEAR(model.findTorsoAngle(st), -ts.lean, 1e-10);
      EXPECT_LE((model.findHandPoint(st) - d.C).norm(), 1e-10);
      // Velocities too: the hand is still while the torso moves.
      EXPECT_LE((model.findBoxCoM(st) - d.C).norm(), 1e-12);
      // Simbody's accelerations of the prescribed u̇ are the IK's.
      const auto acc = model.calcBodyAccelerations(st, model.calcUDot(st, k, Vec2(0, 0), 0));
      EXPECT_LE((acc[2].acceleration - ts.acceleration).norm(), 1e-9 * (1 + ts.acceleration.norm()));
      EXPECT_NEAR(acc[2].omega_dot, ts.alpha_dot, 1e-9 * (1 + std::abs(ts.alpha_dot)));
    }
  }
}

TEST(Bookkeeping, MomentumAndEnergyAcrossTheImpactAgreeWithSimbody) {
  const Scenario s = realistic();
  const Design d = calcDesign(s, DesignMode::paper);
  const TorsoState ti = calcTorsoState(d, d.finish_time / 2);
  ArticulatedState k;
  KinematicsFailure f;
  const PointMotion C{d.C, Vec2(0, 0), Vec2(0, 0)};
  ASSERT_TRUE(solveArticulated(s, {{ti.position, ti.velocity, ti.acceleration}, ti.lean, -ti.omega, -ti.alpha_dot}, C, k, f));
  // From the kinematics alone: Σ m v, Σ (I ω + m r × v), Σ ½ m v² + ½ I ω².
  Vec2 p(0, 0);
  double L_B = 0, KE = 0;
  for (const LinkMotion* l : {&k.shank, &k.thigh, &k.torso, &k.upper_arm, &k.forearm}) {
    p += l->m * l->com.v;
    L_B += l->I * l->omega + l->m * cross(l->com.p, l->com.v);
    KE += 0.5 * l->m * l->com.v.squaredNorm() + 0.5 * l->I * l->omega * l->omega;
  }
  const WholeMotion w = simulateWholeMotion(s, DesignMode::paper);
  EXPECT_LE((w.impact.linear_momentum_pre - p).norm(), 1e-12 * p.norm());
  EXPECT_NEAR(w.impact.L_B_pre, L_B, 1e-12 * std::abs(L_B));
  EXPECT_NEAR(w.impact.kinetic_energy_pre, KE, 1e-12 * KE);
  // Plastic: energy is lost, the constraints hold after, and Simbody's solve is the dense KKT's.
  EXPECT_LT(w.impact.kinetic_energy_post, w.impact.kinetic_energy_pre);
  EXPECT_LE(w.impact.constraint_error_post, 1e-12);
  EXPECT_LE(w.impact.kkt_max_difference, 1e-9);
  EXPECT_LE(w.impact.foot_constraint_error_post, 1e-12);
  EXPECT_LE(w.impact.foot_kkt_max_difference, 1e-9);
  // The plan's impulse is the pinned impact's whole change of momentum.
  EXPECT_LE((w.impact.plan_impulse - (w.impact.linear_momentum_post - w.impact.linear_momentum_pre)).norm(), 1e-15);
}

// The floor acts on the robot only through the passive ankle J1 at (0, h): in the held-foot
// impact its moment about B is r_J1 × J = −h J_x, and in the pinned impact the pivot at B adds
// no moment about B, so ΔL_B = −h (J_plan − J_pin)_x. Both from momentum alone, independent of
// how the impulses were solved; tolerance: 1e-12 of |p(pre)| h, rounding of the solves.
TEST(ArticulatedImpact, TheFloorActsThroughThePassiveAnkle) {
  for (const Scenario& s : {realistic(), lightLimbs()})
    for (DesignMode mode : {DesignMode::paper, DesignMode::printed, DesignMode::exact}) {
      const WholeMotion w = simulateWholeMotion(s, mode);
      const ArticulatedImpact& a = w.impact;
      const double h = s.legs.ankle_height, tol = 1e-12 * a.linear_momentum_pre.norm() * h;
      EXPECT_NEAR(a.foot_moment_B, -h * a.foot_impulse.x(), tol) << toString(mode);
      EXPECT_NEAR(a.L_B_post - a.L_B_pre, -h * (a.plan_impulse - a.pin_impulse).x(), tol) << toString(mode);
    }
}

// An independent impact model of the same robot (same posture, pre-impact velocities and
// masses; its own equations of motion) gives, at the exact design on the default scenario, the
// floor's impulse (+0.095, +0.103) N s with the foot held and the legs passive, and with the pin
// at B (−0.425, −1.863) N s: the pin supplies nearly all of the pull. Quoted to 3 digits.
TEST(ArticulatedImpact, ExactDesignMatchesAnIndependentModel) {
  const WholeMotion w = simulateWholeMotion(realistic(), DesignMode::exact);
  EXPECT_NEAR(w.impact.foot_impulse.x(), 0.095, 0.0006);
  EXPECT_NEAR(w.impact.foot_impulse.y(), 0.103, 0.0006);
  EXPECT_NEAR(w.impact.plan_impulse.x(), -0.425, 0.0006);
  EXPECT_NEAR(w.impact.plan_impulse.y(), -1.863, 0.0006);
  // The floor pushes, at about 1.1 % of the momentum; its friction demand is 0.92 against μ 0.8.
  EXPECT_GT(w.impact.foot_impulse.y(), 0);
  EXPECT_NEAR(w.impact.foot_impulse.x() / w.impact.foot_impulse.y(), 0.92, 0.005);
}

TEST(StaticLift, LosesTheZmpOverTheToe) {
  const Scenario s = realistic();
  const StaticLift st = simulateStaticLift(s, DesignMode::paper);
  ASSERT_TRUE(st.zmp_left_foot);
  EXPECT_GT(st.leave_time, 0);
  EXPECT_LT(st.leave_time, 1.0);
  // It starts standing with the foot's CoP on B, and cannot even stop leaning on the box.
  EXPECT_NEAR(st.samples.front().foot_cop_x, 0, 1e-12);
  EXPECT_LT(st.start_hand_force, 0);
  EXPECT_LT(st.leave_hand_force, s.object.mass * s.world.gravity);
  EXPECT_GT(st.zmp_final, s.robot.toe);  // the paper's premise: whole CoM ahead of the toe
  EXPECT_LT(st.zmp_final, s.objectFarEdgeX());
  // The sampled foot CoP crosses the toe where the exact crossing says.
  int crossings = 0;
  for (std::size_t i = 1; i < st.samples.size(); ++i)
    if (st.samples[i - 1].foot_cop_x <= s.robot.toe && st.samples[i].foot_cop_x > s.robot.toe) {
      EXPECT_LE(st.samples[i - 1].t, st.leave_time);
      EXPECT_GE(st.samples[i].t, st.leave_time);
      ++crossings;
    }
  EXPECT_EQ(crossings, 1);
}

TEST(SimulateCli, WritesTheCsvAndSummary) {
  const std::string dir = "/tmp/dynlift_sim_test_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  const testing::CommandResult r = testing::runDynlift("simulate --json --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir + "/summary.json"));
  for (const char* k : {"outcome", "zmp_range_preliminary", "zmp_range_after", "zmp_jump_at_impact",
                        "foot_impulse", "min_margins", "arm_stretch_at_impact"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j.at("min_margins").size(), 6u);
  const std::string csv = testing::readFile(dir + "/motion.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,phase,torso_x,torso_z,torso_pitch,q1,q2,q3,q4,q5,q6,q7,object_x,object_z,zmp_x,"
            "foot_cop_x,f_foot_x,f_foot_z,f_hand_x,f_hand_z,margin_15,margin_16,margin_17,"
            "margin_18,margin_19,margin_20,support_feasible");
  for (const char* phase : {",preliminary,", ",pendulum,", ",hold,"}) EXPECT_NE(csv.find(phase), std::string::npos);
  // 1 ms default sampling: rows ≈ duration / dt.
  const long rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_EQ(rows, j.at("samples").get<long>());
  EXPECT_GT(rows, 1000);
  EXPECT_EQ(testing::runDynlift("simulate --static --out " + dir).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/static_lift.csv"));
  std::filesystem::remove_all(dir);
}

TEST(SimulateCli, BadArticulatedInputExitsTwoAndWritesNothing) {
  const std::string dir = "/tmp/dynlift_sim_bad_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  struct Case { const char* args; const char* fragment; };
  for (const Case& c : {Case{"--set legs.shank_length=-0.3", "legs.shank_length = -0.3"},
                        Case{"--set arms.upper_arm_length=0.1", "out of reach in the"},
                        Case{"--set legs.thigh_mass=60", "robot.mass"},
                        Case{"--dt 0", "--dt"}}) {
    const testing::CommandResult r = testing::runDynlift(std::string("simulate --out ") + dir + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir)) << c.args;
  }
  const testing::CommandResult r = testing::runDynlift("simulate --set arms.upper_arm_length=0.1 --out " + dir);
  EXPECT_NE(r.err.find("t = "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dynlift
