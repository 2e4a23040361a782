// The forward lift: passive identities of the free model, the compliant and rigid contacts
// against the textbook block, the rigid lock impact's identities and its PGS solve against the
// sticking solve, the whole compliant and rigid lifts with their falsifiers, the command line,
// and the stdout silencer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/scenario.h"
#include "run_command.h"
#include "solver/forward/forward_model.h"
#include "solver/forward/forward_simulation.h"
#include "verify/output/forward_report.h"
#include "solver/forward/stdout_silencer.h"
#include "solver/forward/tracking_controller.h"
#include "solver/motion/whole_motion.h"

namespace dynlift {
namespace {

// Rigid-body identities of one solve: rounding of a 9-dof system's momenta.
constexpr double kIdentityTol = 1e-9;
// The rigid stepper's friction transition speed at its proximity band (2 × kRigidProximity,
// SemiExplicitEulerTimeStepper's default rule), as simulateForward() hands it to the impact.
constexpr double kRigidTransitionVelocity = 2 * kRigidProximity;
// The PGS lock impact stops at kLockImpactPgsTol (RMS of the enforced rows); its largest row
// is within a few times that (measured: 1.1e-12 and 1.3e-12 m/s).
constexpr double kPgsImpactResidual = 1e-11;
// PGS against the exact sticking solve, relative to the largest speed jump (13 rad/s): the
// velocity errors PGS leaves, ~1e-12, through the contacts' compliance (measured: 5.5e-14).
constexpr double kPgsImpactSpeedTol = 1e-12;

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

// The run's lock impact (PGS, unilateral frictional contacts) against the sticking active-set
// solve (Simbody's solveForConstraintImpulses, checked by a dense KKT): at the plan's impact
// the box's corners release, heel and toe hold inside the friction cone, so both must give the
// same velocity jump.
TEST(ForwardImpact, PgsLockImpactGivesTheStickingSolvesVelocityJump) {
  Scenario s = loadScenario("");
  s.object.inertia = forwardBoxInertia(s);
  const WholeMotion w = simulateWholeMotion(s, DesignMode::paper, 1e-3);
  const JointPlan plan(w, w.design.C.x(), s.control.foot_cop_target);
  const JointReference r = plan.at(plan.impactTime() - 1e-9);
  const ForwardModel model(s, {ContactModel::rigid, true, true});
  SimTK::State a = model.makeState(r.q, r.qd);
  SimTK::State b = a;
  Vec2 p0, p1;
  double L0, L1;
  model.calcMomentum(a, p0, L0);
  model.engageLock(a);
  model.engageLock(b);
  const ForwardModel::LockImpact pgs = model.applyUnilateralLockImpact(a, 1e-5, kRigidTransitionVelocity);
  const ForwardModel::LockImpact stick = model.applyLockImpact(b, false, 1e-5);
  EXPECT_TRUE(pgs.solver_converged);
  EXPECT_LT(pgs.residual, kPgsImpactResidual);
  EXPECT_TRUE(pgs.friction_cone_holds);
  EXPECT_TRUE(stick.friction_cone_holds);
  for (int i = 0; i < kNumContacts; ++i) EXPECT_EQ(pgs.active[i], stick.active[i]) << "contact " << i;
  EXPECT_TRUE(pgs.active[kHeel] && pgs.active[kToe]);
  // The impact is not trivial: the arm's rates are large before it and zero after.
  EXPECT_GT(std::abs(pgs.u_pre[model.box().getFirstUIndex(a)]), 1.0);
  double du = 0, jump = 0;
  for (int k = 0; k < pgs.u_post.size(); ++k) {
    du = std::max(du, std::abs(pgs.u_post[k] - stick.u_post[k]));
    jump = std::max(jump, std::abs(stick.u_post[k] - stick.u_pre[k]));
  }
  EXPECT_LT(du, kPgsImpactSpeedTol * jump) << "jump " << jump;
  // The PGS impulses account for the system's change of momentum (the locks are internal).
  model.calcMomentum(a, p1, L1);
  Vec2 J(0, 0);
  for (const ContactForce2& f : pgs.impulse) J += Vec2(f.friction, f.normal);
  EXPECT_NEAR((p1 - p0 - J).norm(), 0, kIdentityTol * (1 + p0.norm()));
  // Both leave the arm and the grasp locked.
  for (const SimTK::State* st : {&a, &b}) {
    EXPECT_TRUE(model.isLocked(*st));
    const auto u = model.getJointU(*st);
    EXPECT_EQ(u[3], 0.0);
    EXPECT_EQ(u[4], 0.0);
    EXPECT_EQ(u[5], 0.0);
  }
}

// --- Passive identities ---------------------------------------------------------------------

// RK-Merson at relative accuracy 1e-10 over 0.3 s of a 9-dof chain: its global error in a
// conserved quantity, relative to the quantity's scale (measured: 2e-10 in p, 3e-12 in L_B,
// 7e-12 in the energy).
constexpr double kPassiveAccuracy = 1e-10;
constexpr double kConservedTol = 1e-9;

// The plan's initial pose with every joint, the foot and the box moving (arbitrary rates).
SimTK::State passiveState(const ForwardModel& model, const Scenario& s) {
  const WholeMotion w = simulateWholeMotion(s, DesignMode::paper, 1e-3);
  const JointPlan plan(w, w.design.C.x(), 0.0);
  SimTK::State st = model.makeState(plan.at(0).q, {0.7, -1.1, 0.9, -0.5, 1.3});
  for (int i = 0; i < 3; ++i) model.foot().setOneU(st, SimTK::MobilizerUIndex(i), 0.4 - 0.1 * i);
  model.system().realize(st, SimTK::Stage::Velocity);
  return st;
}

SimTK::State integratePassive(const ForwardModel& model, const SimTK::State& s0, double duration) {
  SimTK::RungeKuttaMersonIntegrator integ(model.system());
  integ.setAccuracy(kPassiveAccuracy);
  SimTK::TimeStepper ts(model.system(), integ);
  ts.initialize(s0);
  ts.stepTo(s0.getTime() + duration);
  SimTK::State s1 = integ.getState();
  model.system().realize(s1, SimTK::Stage::Velocity);
  return s1;
}

TEST(ForwardPassive, WithoutGravityContactsAndControllerMomentumIsConserved) {
  Scenario s = loadScenario("");
  s.object.inertia = forwardBoxInertia(s);
  const ForwardModel model(s, {ContactModel::compliant, false, false});
  const SimTK::State s0 = passiveState(model, s);
  const SimTK::State s1 = integratePassive(model, s0, 0.3);
  Vec2 p0, p1;
  double L0, L1;
  model.calcMomentum(s0, p0, L0);
  model.calcMomentum(s1, p1, L1);
  // The chain moved: the test is not comparing a state with itself.
  EXPECT_GT(std::abs(model.getJointQ(s1)[0] - model.getJointQ(s0)[0]), 0.05);
  EXPECT_NEAR((p1 - p0).norm(), 0, kConservedTol * (1 + p0.norm()));
  EXPECT_NEAR(L1, L0, kConservedTol * (1 + std::abs(L0)));
}

TEST(ForwardPassive, WithoutContactsAndControllerEnergyIsConserved) {
  Scenario s = loadScenario("");
  s.object.inertia = forwardBoxInertia(s);
  const ForwardModel model(s, {ContactModel::compliant, true, false});
  const SimTK::State s0 = passiveState(model, s);
  const SimTK::State s1 = integratePassive(model, s0, 0.3);
  const double e0 = model.calcEnergy(s0), e1 = model.calcEnergy(s1);
  // It fell under gravity: kinetic and potential energy were exchanged.
  EXPECT_LT(model.getFootPose(s1)[1], -0.1);
  const double scale = model.totalMass() * s.world.gravity * 1.0;  // m g × 1 m
  EXPECT_NEAR(e1, e0, kConservedTol * scale);
}

// --- The outcome rules on hand-made results ---------------------------------------------------

TEST(ForwardOutcomes, EachRuleFiresOnItsOwnThreshold) {
  using T = OutcomeThresholds;
  ForwardResult ok{};
  ok.heel = -0.1, ok.toe = 0.1;
  ok.plan_box_rise = 0.014, ok.box_rise = 0.013, ok.box_final_height = 0.01;
  ok.at_rest = true, ok.final_angle = ok.plan_final_angle = 0.15;
  ok.upper_com_x = 0.05, ok.system_com_x = 0.09;
  ok.foot_lift_max = 0.9 * T::kHop, ok.foot_slip_max = 0.9 * T::kSlip;
  EXPECT_EQ(classifyForward(ok), std::vector<std::string>{"followed_plan"});
  auto only = [&](auto change) {
    ForwardResult r = ok;
    change(r);
    return classifyForward(r);
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(only([](ForwardResult& r) { r.box_rise = 0.79 * r.plan_box_rise; }), V{});
  EXPECT_EQ(only([](ForwardResult& r) { r.box_final_height = 0.9 * T::kClear; }), V{});
  EXPECT_EQ(only([](ForwardResult& r) { r.at_rest = false; }), V{});
  EXPECT_EQ(only([](ForwardResult& r) { r.final_angle += 1.01 * T::kUpright; }), V{});
  EXPECT_EQ(only([](ForwardResult& r) { r.heel_lift_max = r.foot_lift_max = 1.01 * T::kHop; }), (V{"followed_plan", "foot_hopped"}));
  EXPECT_EQ(only([](ForwardResult& r) { r.foot_slip_max = 1.01 * T::kSlip; }), (V{"followed_plan", "foot_slipped"}));
  EXPECT_EQ(only([](ForwardResult& r) { r.foot_theta_min = -1.01 * T::kTumble; }), V{"tumbled_forward"});
  EXPECT_EQ(only([](ForwardResult& r) { r.foot_theta_max = 1.01 * T::kTumble; }), V{"tumbled_backward"});
  EXPECT_EQ(only([](ForwardResult& r) { r.system_com_x = r.toe + 1e-3; r.upper_com_x = r.toe + 2e-3; }),
            (V{"tumbled_forward", "fell_back"}));
  EXPECT_EQ(only([](ForwardResult& r) { r.upper_com_x = r.heel - 1e-3; }), V{"fell_back"});
  EXPECT_EQ(only([](ForwardResult& r) { r.box_slide_max = 1.01 * T::kBoxSlide; }), (V{"followed_plan", "box_slid"}));
  EXPECT_EQ(only([](ForwardResult& r) { r.box_corner_lift_max = 1.01 * T::kBoxTip; }), (V{"followed_plan", "box_tipped"}));
  EXPECT_EQ(only([](ForwardResult& r) { r.max_tracking_error = 1.01 * T::kTracking; }), (V{"followed_plan", "tracking_failed"}));
}

// --- The compliant contact against the textbook block --------------------------------------

// A 2 kg block on two contact spheres of the scenario's [contact] material, μ = object.mu,
// pushed along the floor: below μ m g it holds (Stribeck: it creeps below v_t), above it it
// accelerates at (F − μ m g)/m.
struct BlockRun {
  double x, v;
};
BlockRun pushBlock(const Scenario& s, double F, double duration) {
  SimTK::MultibodySystem sys;
  SimTK::SimbodyMatterSubsystem matter(sys);
  SimTK::GeneralForceSubsystem forces(sys);
  SimTK::ContactTrackerSubsystem tracker(sys);
  SimTK::CompliantContactSubsystem contact(sys, tracker);
  contact.setTransitionVelocity(s.contact.transition_velocity);
  SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, -s.world.gravity, 0));
  const double m = 2.0, hx = 0.15, hy = 0.1, r = s.contact.radius, mu = s.object.mu;
  const SimTK::ContactMaterial mat(s.contact.stiffness, s.contact.dissipation, mu, mu, 0.0);
  matter.updGround().updBody().addContactSurface(SimTK::Transform(SimTK::Rotation(-SimTK::Pi / 2, SimTK::ZAxis), SimTK::Vec3(0)),
                                                 SimTK::ContactSurface(SimTK::ContactGeometry::HalfSpace(), mat));
  SimTK::Body::Rigid body(SimTK::MassProperties(m, SimTK::Vec3(0), SimTK::UnitInertia::brick(hx, hy, 0.05)));
  for (double sx : {-hx, hx})
    body.addContactSurface(SimTK::Vec3(sx, -hy + r, 0), SimTK::ContactSurface(SimTK::ContactGeometry::Sphere(r), mat));
  SimTK::MobilizedBody::Planar block(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  SimTK::Force::ConstantForce(forces, block, SimTK::Vec3(0), SimTK::Vec3(F, 0, 0));
  sys.realizeTopology();
  SimTK::State st = sys.getDefaultState();
  block.setQ(st, SimTK::Vec3(0, 0, hy));
  SimTK::CPodesIntegrator integ(sys, SimTK::CPodes::BDF);  // as the forward lift
  integ.setAccuracy(s.contact.accuracy);
  SimTK::TimeStepper ts(sys, integ);
  ts.initialize(st);
  ts.stepTo(duration);
  return {block.getQ(integ.getState())[1], block.getU(integ.getState())[1]};
}

TEST(ForwardContact, BlockHoldsBelowMuMgAndSlidesAtTheCoulombRateAbove) {
  const Scenario s = loadScenario("");
  const double m = 2.0, mu = s.object.mu, g = s.world.gravity, T = 1.0;
  const BlockRun hold = pushBlock(s, 0.5 * mu * m * g, T);
  // Regularized friction sticks by creeping below v_t: bounded by v_t over the whole push.
  EXPECT_LT(std::abs(hold.v), s.contact.transition_velocity);
  EXPECT_LT(std::abs(hold.x), s.contact.transition_velocity * T);
  const double F = 1.5 * mu * m * g;
  const BlockRun slide = pushBlock(s, F, T);
  const double v_coulomb = (F - mu * m * g) / m * T;
  // The Stribeck start-up (v < v_t) and the contact's settling cost a few v_t: 1 %.
  EXPECT_NEAR(slide.v, v_coulomb, 0.01 * v_coulomb);
}

// The rigid path's impulse solver (PGS, as forward_simulation.cc chooses) against the same
// textbook block on two rigid corner contacts.
BlockRun pushRigidBlock(const Scenario& s, double F, double duration) {
  SimTK::MultibodySystem sys;
  SimTK::SimbodyMatterSubsystem matter(sys);
  SimTK::GeneralForceSubsystem forces(sys);
  SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, -s.world.gravity, 0));
  const double m = 2.0, hx = 0.15, hy = 0.1, mu = s.object.mu;
  SimTK::Body::Rigid body(SimTK::MassProperties(m, SimTK::Vec3(0), SimTK::UnitInertia::brick(hx, hy, 0.05)));
  SimTK::MobilizedBody::Planar block(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  for (double sx : {-hx, hx})
    matter.adoptUnilateralContact(new SimTK::PointPlaneContact(matter.updGround(), SimTK::UnitVec3(SimTK::YAxis), 0.0, block,
                                                               SimTK::Vec3(sx, -hy, 0), 0.0, mu, mu, 0.0));
  SimTK::Force::ConstantForce(forces, block, SimTK::Vec3(0), SimTK::Vec3(F, 0, 0));
  sys.realizeTopology();
  SimTK::State st = sys.getDefaultState();
  block.setQ(st, SimTK::Vec3(0, 0, hy));
  StdoutSilencer quiet;  // the stepper's DBG lines
  SimTK::SemiExplicitEulerTimeStepper ts(sys);
  ts.setImpulseSolverType(SimTK::SemiExplicitEulerTimeStepper::PGS);
  ts.setRestitutionModel(SimTK::SemiExplicitEulerTimeStepper::NoRestitution);
  ts.initialize(st);
  const int n = 1000;
  for (int i = 1; i <= n; ++i) ts.stepTo(duration * i / n);
  const SimTK::State& e = ts.getState();
  sys.realize(e, SimTK::Stage::Velocity);
  return {block.getQ(e)[1], block.getU(e)[1]};
}

TEST(ForwardContact, RigidPgsBlockHoldsBelowMuMgAndSlidesAtTheCoulombRateAbove) {
  const Scenario s = loadScenario("");
  const double m = 2.0, mu = s.object.mu, g = s.world.gravity, T = 1.0;
  const BlockRun hold = pushRigidBlock(s, 0.5 * mu * m * g, T);
  // PGS is iterative: it stops at its own convergence tolerance (measured: 1.9e-7 m/s of creep
  // from the first step on), seven orders below the sliding case's speed.
  constexpr double kPgsCreep = 1e-6;  // [m/s]
  EXPECT_NEAR(hold.v, 0, kPgsCreep);
  EXPECT_NEAR(hold.x, 0, kPgsCreep * T);
  const double F = 1.5 * mu * m * g;
  const BlockRun slide = pushRigidBlock(s, F, T);
  const double v_coulomb = (F - mu * m * g) / m * T;
  EXPECT_NEAR(slide.v, v_coulomb, 1e-6 * v_coulomb);
}

// --- The whole compliant lift -------------------------------------------------------------------

const ForwardResult& paperLift() {
  static const ForwardResult r = [] {
    ForwardOptions o;
    o.hold = 2.0;
    return simulateForward(loadScenario(""), DesignMode::paper, o);
  }();
  return r;
}

bool has(const ForwardResult& r, const std::string& outcome) {
  return std::find(r.outcomes.begin(), r.outcomes.end(), outcome) != r.outcomes.end();
}

std::string outcomesOf(const ForwardResult& r) {
  std::string o;
  for (const std::string& x : r.outcomes) o += x + " ";
  return o;
}

// The paper's own default design in forward dynamics: the box is lifted and the robot ends
// upright without hopping or tumbling, but the impact moves the free foot by about a
// millimetre (the plan's foot impulse is not the floor's: the foot leaves the floor for a few
// milliseconds after the lock engages).
TEST(ForwardLift, PaperDesignLiftsTheBoxAndTheImpactNudgesTheFoot) {
  const ForwardResult& r = paperLift();
  EXPECT_TRUE(has(r, "followed_plan")) << outcomesOf(r);
  EXPECT_FALSE(has(r, "foot_hopped") || has(r, "tumbled_forward") || has(r, "tumbled_backward") || has(r, "fell_back") ||
               has(r, "tracking_failed"))
      << outcomesOf(r);
  EXPECT_LT(r.foot_lift_max, OutcomeThresholds::kHop);
  // The plan asks the floor to pull the foot down at the impact; the free foot flies instead.
  EXPECT_LT(r.plan_foot_impulse_z, 0);
  EXPECT_GT(r.foot_airborne_time, 5e-3);
  EXPECT_GT(r.foot_slip_max, 0.5e-3);
  EXPECT_LT(r.foot_slip_max, 2e-3);
  EXPECT_GT(r.box_rise, OutcomeThresholds::kLiftedFraction * r.plan_box_rise);
}

// Standing still: over the 2 s hold in the final posture, box in hand, the foot stays put.
TEST(ForwardLift, HoldingTheBoxTheFootStaysPutForTwoSeconds) {
  const ForwardResult& r = paperLift();
  const double t_hold = r.t_end - 2.0;
  double x0 = NAN, drift = 0, lift = 0;
  for (const ForwardSample& m : r.samples) {
    if (m.t < t_hold - 1e-9) continue;
    if (std::isnan(x0)) x0 = m.foot[0];
    drift = std::max(drift, std::abs(m.foot[0] - x0));
    lift = std::max({lift, m.height[kHeel], m.height[kToe]});
  }
  EXPECT_LE(drift, 0.1e-3);
  EXPECT_LT(lift, OutcomeThresholds::kHop);
  EXPECT_TRUE(r.at_rest);
}

ForwardResult shortLift(Scenario s, DesignMode mode, double after_impact, double dt = 1e-3) {
  ForwardOptions o;
  o.dt = dt;
  const WholeMotion w = simulateWholeMotion(s, mode, o.dt);
  o.t_stop = w.design.finish_time / 2 + after_impact;
  return simulateForward(s, mode, o);
}

TEST(ForwardLift, TheSameScenarioGivesTheSameCsvBitForBit) {
  const Scenario s = loadScenario("");
  const std::string a = formatForwardCsv(shortLift(s, DesignMode::paper, 0.05));
  const std::string b = formatForwardCsv(shortLift(s, DesignMode::paper, 0.05));
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b);
}

// A tenfold tighter integrator accuracy changes no outcome and moves the foot's lift and slip by
// less than a tenth of their thresholds.
TEST(ForwardLift, TighterAccuracyChangesNoOutcome) {
  Scenario s = loadScenario("");
  const ForwardResult a = shortLift(s, DesignMode::paper, 0.2);
  s.contact.accuracy /= 10;
  const ForwardResult b = shortLift(s, DesignMode::paper, 0.2);
  EXPECT_EQ(a.outcomes, b.outcomes);
  EXPECT_NEAR(a.foot_lift_max, b.foot_lift_max, 0.1 * OutcomeThresholds::kHop);
  EXPECT_NEAR(a.foot_slip_max, b.foot_slip_max, 0.1 * OutcomeThresholds::kSlip);
}

// The light-limbed robot in the exact design: lifted, the foot neither hops nor slips.
TEST(ForwardLift, LightLimbsExactDesignIsLiftedWithoutSlipOrHop) {
  const ForwardResult r = simulateForward(loadScenario(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box_light_limbs.toml"),
                                          DesignMode::exact, ForwardOptions{});
  EXPECT_TRUE(has(r, "followed_plan")) << outcomesOf(r);
  EXPECT_EQ(r.outcomes.size(), 1u) << outcomesOf(r);
  EXPECT_LT(r.foot_lift_max, OutcomeThresholds::kHop);
  EXPECT_LT(r.foot_slip_max, OutcomeThresholds::kSlip);
}

// control.foot_cop_target (a deviation from the plan's force split): without the hand's extra
// push the plan's foot CoP sits on the toe before the impact and the free foot tips onto it.
TEST(ForwardLift, WithoutTheCopPushThePlansFootTipsOntoTheToe) {
  Scenario s = loadScenario("");
  s.control.foot_cop_target = s.robot.toe - 1e-4;
  const ForwardResult r = shortLift(s, DesignMode::paper, 0.2);
  EXPECT_TRUE(has(r, "foot_hopped")) << outcomesOf(r);
  EXPECT_GT(r.toe_lift_max + r.heel_lift_max, 5 * OutcomeThresholds::kHop);
}

// A tenfold stiffer sole (E = 1e10 Pa, ≈ 4e6 N/m per contact) keeps the exact design's class:
// the outcome is the design's, not the contact model's.
TEST(ForwardLift, TenfoldStifferSoleKeepsTheExactDesignsOutcome) {
  Scenario s = loadScenario("");
  const ForwardResult a = simulateForward(s, DesignMode::exact, ForwardOptions{});
  s.contact.stiffness *= 10;
  const ForwardResult b = simulateForward(s, DesignMode::exact, ForwardOptions{});
  EXPECT_EQ(a.outcomes, std::vector<std::string>{"followed_plan"}) << outcomesOf(a);
  EXPECT_EQ(b.outcomes, a.outcomes) << outcomesOf(b);
}

// Halving the sample spacing (the integrator's stops and the plan's samples) changes no outcome;
// the sampled maxima move by the motion between samples only.
TEST(ForwardLift, HalvedSampleSpacingChangesNoOutcome) {
  const Scenario s = loadScenario("");
  const ForwardResult a = shortLift(s, DesignMode::paper, 0.2);
  const ForwardResult b = shortLift(s, DesignMode::paper, 0.2, 0.5e-3);
  EXPECT_EQ(a.outcomes, b.outcomes);
  EXPECT_NEAR(a.foot_lift_max, b.foot_lift_max, 0.1 * OutcomeThresholds::kHop);
  EXPECT_NEAR(a.foot_slip_max, b.foot_slip_max, 0.1 * OutcomeThresholds::kSlip);
}

// --- Falsifiers: designs that must fail, and do ------------------------------------------------

TEST(ForwardFalsifier, SlipperyFloorSlips) {
  Scenario s = loadScenario("");
  s.robot.mu_foot = 0.05;
  const ForwardResult r = shortLift(s, DesignMode::paper, 0.2);
  EXPECT_TRUE(has(r, "foot_slipped")) << outcomesOf(r);
}

// A heavier box (15 or 30 kg for the design's 4.5 kg; the plan itself re-designs for it): the
// robot cannot stay on its foot.
TEST(ForwardFalsifier, AFarHeavierBoxEndsInAFailure) {
  Scenario s = loadScenario("");
  s.object.mass = 15;
  ForwardOptions o;
  o.hold = 0.3;
  const ForwardResult r = simulateForward(s, DesignMode::paper, o);
  EXPECT_FALSE(has(r, "followed_plan")) << outcomesOf(r);
  EXPECT_TRUE(has(r, "tumbled_forward") || has(r, "fell_back") || has(r, "foot_hopped")) << outcomesOf(r);
  EXPECT_FALSE(r.verdict.success) << r.verdict.reasons.at(0);
  s.object.mass = 30;  // the plan (the point-mass box of the scenario) still reaches; the robot does not stay up
  const ForwardResult r30 = simulateForward(s, DesignMode::paper, o);
  EXPECT_FALSE(has(r30, "followed_plan")) << outcomesOf(r30);
  EXPECT_FALSE(r30.verdict.success);
}

// The printed design's impact needs the floor to pull the foot down (plan_foot_impulse_z < 0,
// the floor's impulse on the robot): the free foot hops instead.
TEST(ForwardFalsifier, AFootImpulseThatPullsDownHops) {
  const ForwardResult r = shortLift(loadScenario(""), DesignMode::printed, 0.2);
  EXPECT_LT(r.plan_foot_impulse_z, -1.0);
  EXPECT_TRUE(has(r, "foot_hopped")) << outcomesOf(r);
}

// --- The whole rigid lift ---------------------------------------------------------------------
// The same lift on SemiExplicitEulerTimeStepper: unilateral frictional point contacts, the PGS
// lock impact, locked mobilizers after it (forward_simulation.h). Its cases mirror the
// compliant ones.

ForwardOptions rigidOptions() {
  ForwardOptions o;
  o.contact = ContactModel::rigid;
  return o;
}

const ForwardResult& rigidPaperLift() {
  static const ForwardResult r = [] {
    ForwardOptions o = rigidOptions();
    o.hold = 2.0;
    return simulateForward(loadScenario(""), DesignMode::paper, o);
  }();
  return r;
}

ForwardResult shortRigidLift(Scenario s, DesignMode mode, double after_impact) {
  ForwardOptions o = rigidOptions();
  const WholeMotion w = simulateWholeMotion(s, mode, o.dt);
  o.t_stop = w.design.finish_time / 2 + after_impact;
  return simulateForward(s, mode, o);
}

// The paper's design on rigid contacts: lifted, upright, the foot neither hops nor slips beyond
// its thresholds; the impact's unilateral solve released the box and kept the foot down.
TEST(ForwardRigidLift, PaperDesignLiftsTheBoxAndTheFootStaysPutThroughTheHold) {
  const ForwardResult& r = rigidPaperLift();
  EXPECT_EQ(r.contact, ContactModel::rigid);
  EXPECT_TRUE(has(r, "followed_plan")) << outcomesOf(r);
  EXPECT_FALSE(has(r, "foot_hopped") || has(r, "tumbled_forward") || has(r, "tumbled_backward") || has(r, "fell_back") ||
               has(r, "tracking_failed"))
      << outcomesOf(r);
  EXPECT_LT(r.foot_lift_max, OutcomeThresholds::kHop);
  EXPECT_LT(r.impact_residual, kPgsImpactResidual);
  EXPECT_TRUE(r.impact_friction_cone_holds);
  EXPECT_GT(r.impact_impulse[kHeel].normal + r.impact_impulse[kToe].normal, 0);
  EXPECT_EQ(r.impact_impulse[kBoxNear].normal + r.impact_impulse[kBoxFar].normal, 0);
  EXPECT_GT(r.box_rise, OutcomeThresholds::kLiftedFraction * r.plan_box_rise);
  EXPECT_EQ(r.impulse_solver_failures, 0);

  // Standing still: over the 2 s hold, box in hand, the foot stays put. (One run for the
  // checks of this test: it costs 160 k steps.)
  const double t_hold = r.t_end - 2.0;
  double x0 = NAN, drift = 0, lift = 0;
  for (const ForwardSample& m : r.samples) {
    if (m.t < t_hold - 1e-9) continue;
    if (std::isnan(x0)) x0 = m.foot[0];
    drift = std::max(drift, std::abs(m.foot[0] - x0));
    lift = std::max({lift, m.height[kHeel], m.height[kToe]});
  }
  EXPECT_LE(drift, 0.1e-3);
  EXPECT_LT(lift, OutcomeThresholds::kHop);
  EXPECT_TRUE(r.at_rest);

  // The explicit controller's step bound against what the stepper does: this lift holds at the
  // default 2e-5 s free-foot step and hops and tumbles at 4e-5 s (measured,
  // forward_simulation.h), so the bound must lie between them.
  EXPECT_GT(r.rigid_step_bound, rigidOptions().rigid_step);
  EXPECT_LT(r.rigid_step_bound, 2 * rigidOptions().rigid_step);

  // The adaptive step: most of the run at the held step, and every sample spacing in which the
  // foot was off the floor at the free-foot step (the foot leaves it for ~17 ms after the lock).
  EXPECT_GT(r.foot_airborne_time, 0.005);
  EXPECT_GE((r.steps - r.held_steps) * rigidOptions().rigid_step, r.foot_airborne_time);
  EXPECT_LT((r.steps - r.held_steps) * rigidOptions().rigid_step, 0.1 * (r.t_end + 0.2));  // from the settling's start
}

// The light-limbed robot in the exact design on rigid contacts: lifted, no hop, no slip.
TEST(ForwardRigidLift, LightLimbsExactDesignIsLiftedWithoutSlipOrHop) {
  const ForwardResult r = simulateForward(loadScenario(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box_light_limbs.toml"),
                                          DesignMode::exact, rigidOptions());
  EXPECT_TRUE(has(r, "followed_plan")) << outcomesOf(r);
  EXPECT_EQ(r.outcomes.size(), 1u) << outcomesOf(r);
  EXPECT_LT(r.foot_lift_max, OutcomeThresholds::kHop);
  EXPECT_LT(r.foot_slip_max, OutcomeThresholds::kSlip);
}

TEST(ForwardRigidLift, TheSameScenarioGivesTheSameCsvBitForBit) {
  const Scenario s = loadScenario("");
  const std::string a = formatForwardCsv(shortRigidLift(s, DesignMode::paper, 0.05));
  const std::string b = formatForwardCsv(shortRigidLift(s, DesignMode::paper, 0.05));
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b);
}

// Halving every step of the stepper (free-foot, held, box-down) changes no outcome and moves
// each maximum by less than kHalvingTolerance of its class threshold, so that only a measure
// within that fraction of its threshold could change class with the step. Measured (paper):
// lift and slip move by 10 µm and 14 µm, the box's creep before the impact (first order in the
// box-down step) by 76 µm; the exact design's by nanometres. The whole lift, through the hold.
constexpr double kHalvingTolerance = 0.1;

void expectHalvedStepsChangeNoOutcome(DesignMode mode) {
  const Scenario s = loadScenario("");
  ForwardOptions o = rigidOptions();
  const ForwardResult a = simulateForward(s, mode, o);
  o.rigid_step /= 2;
  o.rigid_held_step /= 2;
  o.rigid_box_step /= 2;
  const ForwardResult b = simulateForward(s, mode, o);
  EXPECT_EQ(a.outcomes, b.outcomes) << outcomesOf(a) << " | " << outcomesOf(b);
  EXPECT_GT(b.steps, a.steps);
  EXPECT_NEAR(a.foot_lift_max, b.foot_lift_max, kHalvingTolerance * OutcomeThresholds::kHop);
  EXPECT_NEAR(a.foot_slip_max, b.foot_slip_max, kHalvingTolerance * OutcomeThresholds::kSlip);
  EXPECT_NEAR(a.box_slide_max, b.box_slide_max, kHalvingTolerance * OutcomeThresholds::kBoxSlide);
  EXPECT_NEAR(a.box_corner_lift_max, b.box_corner_lift_max, kHalvingTolerance * OutcomeThresholds::kBoxTip);
  EXPECT_NEAR(a.max_tracking_error, b.max_tracking_error, kHalvingTolerance * OutcomeThresholds::kTracking);
  EXPECT_NEAR(a.final_angle, b.final_angle, kHalvingTolerance * OutcomeThresholds::kUpright);
  EXPECT_NEAR(a.box_rise, b.box_rise, kHalvingTolerance * OutcomeThresholds::kLiftedFraction * a.plan_box_rise);
}

TEST(ForwardRigidLift, HalvedStepsChangeNoOutcomePaper) { expectHalvedStepsChangeNoOutcome(DesignMode::paper); }
TEST(ForwardRigidLift, HalvedStepsChangeNoOutcomeExact) { expectHalvedStepsChangeNoOutcome(DesignMode::exact); }

TEST(ForwardRigidFalsifier, SlipperyFloorSlips) {
  Scenario s = loadScenario("");
  s.robot.mu_foot = 0.05;
  const ForwardResult r = shortRigidLift(s, DesignMode::paper, 0.2);
  EXPECT_TRUE(has(r, "foot_slipped")) << outcomesOf(r);
}

// The light-limbed robot's 0.28 g foot: in `paper` it leaves the floor at the impact, where
// the step bound is ~2e-9 s; the run stops instead of reporting the divergence as a tumble.
TEST(ForwardRigidFalsifier, AFreeFootBeyondTheStepBoundStopsTheRun) {
  const Scenario s = loadScenario(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box_light_limbs.toml");
  try {
    shortRigidLift(s, DesignMode::paper, 0.05);
    FAIL() << "the diverging run was reported";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("the foot left the floor"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("control.kd"), std::string::npos) << e.what();
  }
}

TEST(ForwardRigidFalsifier, NonPositiveStepIsRejectedNamingIt) {
  ForwardOptions o = rigidOptions();
  o.rigid_step = 0;
  try {
    simulateForward(loadScenario(""), DesignMode::paper, o);
    FAIL() << "a zero rigid step was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rigid time step = 0 s"), std::string::npos) << e.what();
  }
}

TEST(ForwardRigidFalsifier, HeldStepBelowTheFreeFootStepIsRejectedNamingIt) {
  ForwardOptions o = rigidOptions();
  o.rigid_held_step = o.rigid_step / 2;
  try {
    simulateForward(loadScenario(""), DesignMode::paper, o);
    FAIL() << "a held step below the free-foot step was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rigid held time step = 1e-05 s"), std::string::npos) << e.what();
  }
}

TEST(ForwardFalsifier, NegativeComputeLimitIsRejectedNamingIt) {
  ForwardOptions o;
  o.compute_limit = -1;
  try {
    simulateForward(loadScenario(""), DesignMode::paper, o);
    FAIL() << "a negative compute limit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("compute limit = -1 s"), std::string::npos) << e.what();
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

// The silencer's stdout, wide-oriented so that glibc's printf formats nothing, is handed back
// byte-oriented as it was: printf, puts and fwrite all reach it again.
TEST(StdoutSilencer, HandsBackAByteStream) {
  const int before = std::fwide(stdout, 0);
  ::testing::internal::CaptureStdout();
  {
    StdoutSilencer quiet;
#if defined(__GLIBC__)
    EXPECT_LT(std::printf("DBG: %.17g\n", 1.0 / 3), 0);  // nothing formatted
#endif
  }
  EXPECT_EQ(std::fwide(stdout, 0), before);
  std::printf("a");
  std::puts("b");
  std::fwrite("c", 1, 1, stdout);
  std::fflush(stdout);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "ab\nc");
}

// Silencers on several threads (a robustness study, the server) end in any order: stdout stays
// silent until the last one ends, then reaches the terminal again.
TEST(StdoutSilencer, OverlappingLifetimesStaySilentUntilTheLastEnds) {
  ::testing::internal::CaptureStdout();
  auto first = std::make_unique<StdoutSilencer>();
  auto second = std::make_unique<StdoutSilencer>();
  first.reset();  // not the last: still silent
  std::printf("DBG: hidden\n");
  std::cout << "DBG: hidden too\n";
  second.reset();
  std::printf("shown\n");
  std::fflush(stdout);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "shown\n");
}

TEST(StdoutSilencer, TwoThreadsSilencingInTurnLeakNothing) {
  ::testing::internal::CaptureStdout();
  auto lifts = [] {
    for (int i = 0; i < 2000; ++i) {
      const StdoutSilencer quiet;
      std::printf("DBG: %d\n", i);
    }
  };
  std::thread a(lifts), b(lifts);
  a.join();
  b.join();
  std::fflush(stdout);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
}

// Rigid lifts on two threads of one study: stdout holds the study's JSON and nothing else.
TEST(ForwardCli, RigidContactStudyOnTwoThreadsPrintsOnlyItsJson) {
  const std::string out = testing::tempDir("forward_rigid_threads");
  const testing::CommandResult r = testing::runDynlift(
      "robustness --samples 2 --seed 1 --contact rigid --jobs 2 --boundary-steps 0 --json --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("DBG"), std::string::npos) << r.out.substr(0, 400);
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out.substr(0, 400);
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

// The rigid lift on the command line: its JSON summary alone on stdout (the stepper's DBG lines
// silenced), its files written.
TEST(ForwardCli, RigidContactRunsTheDefaultScenario) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "dynlift_forward_rigid";
  std::filesystem::remove_all(out);
  const testing::CommandResult r = testing::runDynlift("simulate --forward --contact rigid --json --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("DBG"), std::string::npos);
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_NE(r.out.find("\"contact\": \"rigid\""), std::string::npos) << r.out.substr(0, 400);
  EXPECT_NE(r.out.find("\"followed_plan\""), std::string::npos) << r.out.substr(0, 400);
  EXPECT_TRUE(std::filesystem::exists(out / "forward.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "forward_summary.json"));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace dynlift
