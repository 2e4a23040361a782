// Tests of the Simbody grasp impact (solver/impact/impact.h) against the closed forms of
// conventions §5, which only this file evaluates.
//
// Tolerances. Every number under test is a short chain of double operations (a 6×6 mass
// matrix, at most 9 constraint rows), so its rounding error is a few ulps of the largest
// term that enters it. The tolerances are 1e-12 *relative to that largest term* (the
// "scale" of each check, built from the inputs below), i.e. about 4500 ulps of headroom and
// still 3 orders of magnitude below anything physical. A relative error against the value
// itself would be wrong where the terms cancel (ω, v_B, J_B can be ~0 by construction).
//
// The one exception is conditioning. Simbody's impulse solve goes through
// W = G M⁻¹ Gᵀ, so its forward error is about ε cond(W) (measured: ≤ 0.34 ε cond(W) over
// 2000 random inputs). With bodies of plausible size (radius of gyration 5–50 cm, as the
// random inputs below use) cond(W) ≤ 2e4 and 1e-12 holds with margin; with a 1 g m²
// inertia on a 20 kg body, cond(W) reaches 4e5 and the error 4e-12. ImpactIllConditioned
// documents that with the ε cond(W) bound instead, and the default checks keep 1e-12.

#include "solver/impact/impact.h"
#include "solver/impact/plastic_impact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace dynlift {
namespace {

using Vec2 = Eigen::Vector2d;
using ConstraintSet = ImpactModel::ConstraintSet;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-12;  // see the file comment

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// ω ẑ × r in the plane.
Vec2 omegaCross(double omega, const Vec2& r) { return omega * Vec2(-r.y(), r.x()); }

// The default scenario of the brief (conventions §8, φ = 135°).
ImpactInput defaultInput() {
  ImpactInput in;
  in.m_rob = 58;
  in.I_rob = 2.5;
  in.m_obj = 4.5;
  in.I_obj = 0;
  in.D = Vec2(0.05, 0.72);
  in.C = Vec2(0.54, 0.495);
  const double phi = 135.0 * kPi / 180.0;
  in.v_D = 0.38257745187081340 * Vec2(std::cos(phi), std::sin(phi));
  in.omega_rob = 1.0743036513197561;
  in.torso_pitch = 20.0 * kPi / 180.0;
  return in;
}

// Conventions §5, evaluated by hand.
struct Expected {
  double m_all, I_all, I_allB;
  Vec2 A;
  Vec2 p_pre;          // m_rob v_D
  double L_A_pre;      // about A
  double L_B_pre;      // about B
  double ke_pre;
  // Free impact.
  Vec2 v_A;
  double omega;
  Vec2 v_B;
  double ke_post;
  Vec2 hand_free;      // m_obj v_C⁺
  // Pinned impact.
  double omega_pin;
  Vec2 J_B;
  Vec2 v_A_pin;
  Vec2 hand_pin;
  double ke_pin;
  // Scales (largest terms) for the relative checks.
  double s_p, s_L, s_omega, s_v, s_J, s_ke;
};

Expected expected(const ImpactInput& in) {
  Expected e;
  e.m_all = in.m_rob + in.m_obj;
  e.A = (in.m_rob * in.D + in.m_obj * in.C) / e.m_all;
  e.I_all = in.I_rob + in.I_obj + in.m_rob * (e.A - in.D).squaredNorm() +
            in.m_obj * (e.A - in.C).squaredNorm();
  e.I_allB = e.I_all + e.m_all * e.A.squaredNorm();
  e.p_pre = in.m_rob * in.v_D;
  e.L_A_pre = in.I_rob * in.omega_rob + in.m_rob * cross(in.D - e.A, in.v_D);
  e.L_B_pre = in.I_rob * in.omega_rob + in.m_rob * cross(in.D, in.v_D);
  e.ke_pre = 0.5 * in.m_rob * in.v_D.squaredNorm() + 0.5 * in.I_rob * in.omega_rob * in.omega_rob;

  e.v_A = in.m_rob * in.v_D / e.m_all;
  e.omega = e.L_A_pre / e.I_all;
  e.v_B = e.v_A + e.omega * Vec2(e.A.y(), -e.A.x());
  e.ke_post = 0.5 * e.m_all * e.v_A.squaredNorm() + 0.5 * e.I_all * e.omega * e.omega;
  e.hand_free = in.m_obj * (e.v_A + omegaCross(e.omega, in.C - e.A));

  e.omega_pin = e.L_B_pre / e.I_allB;
  e.J_B = e.m_all * e.omega_pin * Vec2(-e.A.y(), e.A.x()) - in.m_rob * in.v_D;
  e.v_A_pin = omegaCross(e.omega_pin, e.A);
  e.hand_pin = in.m_obj * omegaCross(e.omega_pin, in.C);
  e.ke_pin = 0.5 * e.I_allB * e.omega_pin * e.omega_pin;

  // Angular momenta are sums of I ω and m r × v terms, about B and shifted to A by A × p.
  const double r = std::max({in.D.norm(), in.C.norm(), e.A.norm()});
  e.s_p = in.m_rob * in.v_D.norm() + std::numeric_limits<double>::min();
  e.s_L = in.I_rob * std::abs(in.omega_rob) + e.s_p * (in.D.norm() + e.A.norm());
  e.s_omega = e.s_L / e.I_all;
  e.s_v = e.s_p / e.m_all + e.s_omega * r;
  e.s_J = e.s_p + e.m_all * e.s_v;
  e.s_ke = e.ke_pre + std::numeric_limits<double>::min();
  return e;
}

// Relative to `scale` with the tolerance `rel` of the enclosing scope.
#define EXPECT_NEAR_REL(actual, expect, scale) \
  EXPECT_NEAR((actual), (expect), rel * (scale)) << "scale " << (scale)
#define EXPECT_VEC_NEAR_REL(actual, expect, scale) \
  do {                                             \
    EXPECT_NEAR_REL((actual).x(), (expect).x(), scale); \
    EXPECT_NEAR_REL((actual).y(), (expect).y(), scale); \
  } while (0)

// Everything the brief asks of one input; `what` names it in failures.
void checkAll(ImpactSolver& solver, const ImpactInput& in, const std::string& what,
              double rel = kRel) {
  SCOPED_TRACE(what);
  const Expected e = expected(in);

  const MassProperties mp = solver.calcMassProperties(in);
  // No solve involved: always the default tolerance.
  EXPECT_NEAR(mp.m_all, e.m_all, kRel * e.m_all);
  EXPECT_NEAR(mp.A.x(), e.A.x(), kRel * e.A.norm());
  EXPECT_NEAR(mp.A.y(), e.A.y(), kRel * e.A.norm());
  EXPECT_NEAR(mp.I_all, e.I_all, kRel * e.I_allB);  // about A, from parts about B
  EXPECT_NEAR(mp.I_allB, e.I_allB, kRel * e.I_allB);

  const FreeImpact f = solver.calcFreeImpact(in);
  // Conservation, as Simbody measures it.
  EXPECT_VEC_NEAR_REL(f.linear_momentum_pre, e.p_pre, e.s_p);
  EXPECT_VEC_NEAR_REL(f.linear_momentum_post, f.linear_momentum_pre, e.s_p);
  EXPECT_NEAR_REL(f.angular_momentum_A_pre, e.L_A_pre, e.s_L);
  EXPECT_NEAR_REL(f.angular_momentum_A_post, f.angular_momentum_A_pre, e.s_L);
  EXPECT_NEAR_REL(f.L_B_post, f.L_B_pre, e.s_L);  // no external impulse: about any point
  // The closed forms.
  EXPECT_VEC_NEAR_REL(f.v_A, e.v_A, e.s_v);
  EXPECT_NEAR_REL(f.omega, e.omega, e.s_omega);
  EXPECT_VEC_NEAR_REL(f.v_B, e.v_B, e.s_v);
  EXPECT_VEC_NEAR_REL(f.hand_impulse, e.hand_free, e.s_J);
  EXPECT_NEAR_REL(f.kinetic_energy_pre, e.ke_pre, e.s_ke);
  EXPECT_NEAR_REL(f.kinetic_energy_post, e.ke_post, e.s_ke);
  // Plastic: energy is lost (never gained beyond rounding).
  EXPECT_LE(f.kinetic_energy_post, f.kinetic_energy_pre * (1 + rel));
  EXPECT_LE(f.constraint_error_post, rel * e.s_v);
  EXPECT_LE(f.kkt_max_difference, rel * std::max(e.s_v, e.s_omega));

  const PinnedImpact p = solver.calcPinnedImpact(in);
  EXPECT_NEAR_REL(p.L_B_pre, e.L_B_pre, e.s_L);
  EXPECT_NEAR_REL(p.L_B_post, p.L_B_pre, e.s_L);
  EXPECT_NEAR_REL(p.omega, e.omega_pin, e.s_omega);
  EXPECT_VEC_NEAR_REL(p.foot_impulse, e.J_B, e.s_J);
  // Impulse–momentum: the foot impulse is the only external one.
  EXPECT_VEC_NEAR_REL(p.linear_momentum_post - p.linear_momentum_pre, p.foot_impulse, e.s_J);
  EXPECT_VEC_NEAR_REL(p.hand_impulse, e.hand_pin, e.s_J);
  EXPECT_VEC_NEAR_REL(p.v_A, e.v_A_pin, e.s_v);
  EXPECT_LE(p.v_B_post.norm(), rel * e.s_v);
  EXPECT_NEAR_REL(p.kinetic_energy_pre, e.ke_pre, e.s_ke);
  EXPECT_NEAR_REL(p.kinetic_energy_post, e.ke_pin, e.s_ke);
  EXPECT_LE(p.kinetic_energy_post, p.kinetic_energy_pre * (1 + rel));
  EXPECT_LE(p.constraint_error_post, rel * e.s_v);
  EXPECT_LE(p.kkt_max_difference, rel * std::max(e.s_v, e.s_omega));
}

// ---------------------------------------------------------------------------------------
TEST(ImpactDefaultScenario, MassPropertiesMatchTheHandValues) {
  ImpactSolver solver;
  const MassProperties mp = solver.calcMassProperties(defaultInput());
  // The brief's numbers: A = (5.33, 43.9875)/62.5 exactly in decimal.
  EXPECT_NEAR(mp.m_all, 62.5, kRel * 62.5);
  EXPECT_NEAR(mp.A.x(), 0.08528, kRel * 0.08528);
  EXPECT_NEAR(mp.A.y(), 0.7038, kRel * 0.7038);
  EXPECT_NEAR(mp.I_all, 3.7140676, kRel * 3.7140676);
  EXPECT_NEAR(mp.I_allB, 35.1270125, kRel * 35.1270125);
}

TEST(ImpactDefaultScenario, FreeAndPinnedMatchConventions5) {
  ImpactSolver solver;
  checkAll(solver, defaultInput(), "default, point object");
  ImpactInput rigid = defaultInput();
  rigid.I_obj = 0.03;  // the box's own inertia, ~ m (0.3² + 0.2²)/12
  checkAll(solver, rigid, "default, rigid object");
}

TEST(ImpactDefaultScenario, HandImpulseIsTheObjectMomentum) {
  constexpr double rel = kRel;
  ImpactSolver solver;
  for (double I_obj : {0.0, 0.03}) {
    ImpactInput in = defaultInput();
    in.I_obj = I_obj;
    const Expected e = expected(in);
    const PinnedImpact p = solver.calcPinnedImpact(in);
    // Same parameters: no rebuild, so the state still holds the post-impact speeds.
    ImpactModel& model = solver.modelFor(in);
    const SimTK::State& s = model.updState(ConstraintSet::kGraspAndFoot);
    // The object was at rest, so its momentum is what the hand gave it.
    const SimTK::Vec3 p_obj = model.object().calcBodyMomentumAboutBodyMassCenterInGround(s)[1];
    EXPECT_NEAR_REL(p.hand_impulse.x(), p_obj[0], e.s_J);
    EXPECT_NEAR_REL(p.hand_impulse.y(), p_obj[1], e.s_J);
    // The foot Ball holds the torso point that is at B at the impact instant.
    EXPECT_LE(model.foot().getPositionErrors(s).norm(), 1e-15);
  }
}

// ---------------------------------------------------------------------------------------
// Masses 1–100 kg, positions in a 1 m box (x ∈ [−0.5, 0.5], z ∈ [0, 1]), velocities up to
// 2 m/s and 3 rad/s. Inertias: plausible bodies, I = m k² with a radius of gyration
// k ∈ [5, 50] cm (HRP-2's torso is ~20 cm, the box ~10 cm); `wide_inertia` instead draws
// I log-uniformly in [1e-3, 20] kg m², regardless of the mass.
ImpactInput randomInput(std::mt19937& rng, bool point_object, bool wide_inertia = false) {
  std::uniform_real_distribution<double> mass(1.0, 100.0), gyration(0.05, 0.5);
  std::uniform_real_distribution<double> log_inertia(std::log(1e-3), std::log(20.0));
  std::uniform_real_distribution<double> x(-0.5, 0.5), z(0.0, 1.0), v(-2.0, 2.0), w(-3.0, 3.0);
  std::uniform_real_distribution<double> pitch(-kPi, kPi);
  auto inertia = [&](double m) {
    if (wide_inertia) return std::exp(log_inertia(rng));
    const double k = gyration(rng);
    return m * k * k;
  };
  ImpactInput in;
  in.m_rob = mass(rng);
  in.I_rob = inertia(in.m_rob);
  in.m_obj = mass(rng);
  in.I_obj = point_object ? 0.0 : inertia(in.m_obj);
  in.D = Vec2(x(rng), z(rng));
  in.C = Vec2(x(rng), z(rng));
  in.v_D = Vec2(v(rng), v(rng));
  in.omega_rob = w(rng);
  in.torso_pitch = pitch(rng);
  return in;
}

TEST(ImpactRandom, IdentitiesHoldForManyInputs) {
  std::mt19937 rng(20070410);
  ImpactSolver solver;
  for (int i = 0; i < 400; ++i) {
    const ImpactInput in = randomInput(rng, i % 2 == 0);
    checkAll(solver, in, "random input #" + std::to_string(i));
    if (HasFailure()) break;  // one input's report is enough to debug
  }
}

// cond(W) of Simbody's impulse solve for `in` and constraint set `set` (nonzero part).
double conditionOfW(ImpactSolver& solver, const ImpactInput& in, ConstraintSet set) {
  ImpactModel& model = solver.modelFor(in);
  SimTK::Matrix W_s;
  model.matter().calcProjectedMInv(model.updState(set), W_s);
  Eigen::MatrixXd W(W_s.nrow(), W_s.ncol());
  for (int i = 0; i < W_s.nrow(); ++i)
    for (int j = 0; j < W_s.ncol(); ++j) W(i, j) = W_s(i, j);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(W).singularValues();
  double smallest = sv[0];
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > 1e-9 * sv[0]) smallest = sv[i];  // skip the exactly redundant directions
  return sv[0] / smallest;
}

// Extreme inertia ratios: the identities hold to the forward-error bound of the W solve,
// 4 ε cond(W) (10× the largest factor measured), never looser than the default 1e-12.
TEST(ImpactIllConditioned, ErrorsStayWithinEpsilonTimesConditionOfW) {
  std::mt19937 rng(20070410);
  ImpactSolver solver;
  double worst_cond = 0;
  for (int i = 0; i < 400; ++i) {
    const ImpactInput in = randomInput(rng, i % 2 == 0, /*wide_inertia=*/true);
    const double cond = std::max(conditionOfW(solver, in, ConstraintSet::kGrasp),
                                 conditionOfW(solver, in, ConstraintSet::kGraspAndFoot));
    worst_cond = std::max(worst_cond, cond);
    const double rel = std::max(kRel, 4 * std::numeric_limits<double>::epsilon() * cond);
    checkAll(solver, in, "wide-inertia input #" + std::to_string(i), rel);
    if (HasFailure()) break;
  }
  // The test must actually reach the ill-conditioned regime it is about.
  EXPECT_GT(worst_cond, 1e5);
}

// The CoPn at B (conventions §5, §6): v_D ⟂ BA with |v_D| = m_all |AB| ω / m_rob and ω_rob
// from the free-impact equation for ω, inverted.
ImpactInput copnInput(ImpactInput in, double omega) {
  const Expected e = expected(in);
  in.v_D = e.m_all * omega / in.m_rob * Vec2(-e.A.y(), e.A.x());
  in.omega_rob = (e.I_all * omega - in.m_rob * cross(in.D - e.A, in.v_D)) / in.I_rob;
  return in;
}

void checkCopn(ImpactSolver& solver, const ImpactInput& in, double omega,
               const std::string& what) {
  SCOPED_TRACE(what);
  // The brief's bound: relative to the pre-impact momentum (velocities: that over m_all).
  constexpr double kCopn = 1e-9;
  const double p = in.m_rob * in.v_D.norm();
  const double m_all = in.m_rob + in.m_obj;
  const FreeImpact f = solver.calcFreeImpact(in);
  EXPECT_NEAR(f.omega, omega, kCopn * std::abs(omega));
  EXPECT_LE(f.v_B.norm(), kCopn * p / m_all);
  const PinnedImpact pin = solver.calcPinnedImpact(in);
  EXPECT_LE(pin.foot_impulse.norm(), kCopn * p);
  EXPECT_NEAR(pin.omega, omega, kCopn * std::abs(omega));
  EXPECT_NEAR(pin.L_B_pre, expected(in).I_allB * omega, kCopn * expected(in).I_allB * omega);
}

TEST(ImpactCopn, FootVelocityAndImpulseVanish) {
  ImpactSolver solver;
  checkCopn(solver, copnInput(defaultInput(), 0.42), 0.42, "default, point");
  ImpactInput rigid = defaultInput();
  rigid.I_obj = 0.03;
  checkCopn(solver, copnInput(rigid, 0.42), 0.42, "default, rigid");
  std::mt19937 rng(135);
  std::uniform_real_distribution<double> w(0.05, 2.0);
  for (int i = 0; i < 100; ++i) {
    const double omega = w(rng);
    checkCopn(solver, copnInput(randomInput(rng, i % 2 == 0), omega), omega,
              "random CoPn #" + std::to_string(i));
    if (HasFailure()) break;
  }
}

// ---------------------------------------------------------------------------------------
// The Weld's out-of-plane equations are identically zero rows of G; Simbody's least-squares
// solve must give them zero impulse and the rank must be the planar one.
TEST(ImpactRedundancy, ZeroRowsOfGGetZeroImpulse) {
  ImpactSolver solver;
  ImpactInput rigid = defaultInput();
  rigid.I_obj = 0.03;
  struct Case {
    ImpactInput in;
    ConstraintSet set;
    int rows, rank;
  } cases[] = {
      {rigid, ConstraintSet::kGrasp, 6, 3},           // Weld: 3 of 6
      {rigid, ConstraintSet::kGraspAndFoot, 9, 5},    // + Ball: 2 of 3
      {defaultInput(), ConstraintSet::kGrasp, 3, 3},  // point mass: Ball, Z row is the object's
      {defaultInput(), ConstraintSet::kGraspAndFoot, 6, 5},
  };
  for (const Case& c : cases) {
    if (c.set == ConstraintSet::kGrasp) {
      solver.calcFreeImpact(c.in);
    } else {
      solver.calcPinnedImpact(c.in);
    }
    ImpactModel& model = solver.modelFor(c.in);
    SimTK::State& s = model.updState(c.set);
    model.setPreImpactVelocity(s, c.in.v_D, c.in.omega_rob);
    model.system().realize(s, SimTK::Stage::Velocity);
    SimTK::Matrix G_s;
    model.matter().calcG(s, G_s);
    Eigen::MatrixXd G(G_s.nrow(), G_s.ncol());
    for (int i = 0; i < G_s.nrow(); ++i)
      for (int j = 0; j < G_s.ncol(); ++j) G(i, j) = G_s(i, j);
    ASSERT_EQ(G.rows(), c.rows);
    EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(G).rank(), c.rank);
    SimTK::Vector lambda;
    model.matter().solveForConstraintImpulses(s, model.matter().getUErr(s), lambda);
    int zero_rows = 0;
    for (int i = 0; i < G.rows(); ++i) {
      if (G.row(i).isZero(0.0)) {
        ++zero_rows;
        EXPECT_EQ(lambda[i], 0.0) << "row " << i;
        EXPECT_EQ(model.matter().getUErr(s)[i], 0.0) << "row " << i;
      }
    }
    EXPECT_EQ(zero_rows, c.rows - c.rank);
  }
}

// What the impact is not: System::projectU() projects with its own unit weights, not the mass
// matrix, so it satisfies the constraints but does not conserve momentum.
TEST(ImpactProjectU, IsNotThePlasticImpact) {
  ImpactSolver solver;
  const ImpactInput in = defaultInput();
  const FreeImpact plastic = solver.calcFreeImpact(in);
  ImpactModel& model = solver.modelFor(in);
  SimTK::State& s = model.updState(ConstraintSet::kGrasp);
  model.setPreImpactVelocity(s, in.v_D, in.omega_rob);
  model.system().realize(s, SimTK::Stage::Velocity);
  model.system().projectU(s, 1e-12);
  model.system().realize(s, SimTK::Stage::Velocity);
  const SimTK::Vec3 p = model.matter().calcSystemMomentumAboutGroundOrigin(s)[1];
  const double dp = (Vec2(p[0], p[1]) - plastic.linear_momentum_pre).norm();
  const double scale = plastic.linear_momentum_pre.norm();
  EXPECT_LE((plastic.linear_momentum_post - plastic.linear_momentum_pre).norm(), kRel * scale);
  EXPECT_GT(dp, 1e-3 * scale) << "projectU happened to conserve momentum here";
  EXPECT_GT(std::abs(model.torso().getBodyAngularVelocity(s)[2] - plastic.omega),
            1e-3 * std::abs(plastic.omega));
}

// ---------------------------------------------------------------------------------------
// Pre-impact quantities are read from the state with the impact constraints enabled; they
// must be those of the unconstrained pre-impact system.
TEST(ImpactModelState, PreImpactMeasurementsDoNotDependOnConstraints) {
  ImpactSolver solver;
  ImpactInput in = defaultInput();
  in.I_obj = 0.03;
  const FreeImpact f = solver.calcFreeImpact(in);
  ImpactModel& model = solver.modelFor(in);
  SimTK::State& s = model.updState(ConstraintSet::kNone);
  model.setPreImpactVelocity(s, in.v_D, in.omega_rob);
  model.system().realize(s, SimTK::Stage::Velocity);
  const SimTK::SpatialVec h = model.matter().calcSystemMomentumAboutGroundOrigin(s);
  EXPECT_EQ(model.matter().calcKineticEnergy(s), f.kinetic_energy_pre);
  EXPECT_EQ(h[1][0], f.linear_momentum_pre.x());
  EXPECT_EQ(h[1][1], f.linear_momentum_pre.y());
  EXPECT_EQ(h[0][2], f.L_B_pre);
}

TEST(ImpactModelState, EachScenarioKeepsItsSystem) {
  ImpactSolver solver;  // room for 8 scenarios
  ImpactInput a = defaultInput(), b = defaultInput();
  b.m_obj = 6;  // another box: another topology
  solver.calcFreeImpact(a);
  solver.calcFreeImpact(b);
  ImpactModel& model_a = solver.modelFor(a);
  ImpactModel& model_b = solver.modelFor(b);
  EXPECT_NE(&model_a, &model_b);
  const int rebuilds_a = model_a.topology_rebuilds(), rebuilds_b = model_b.topology_rebuilds();
  for (int i = 0; i < 5; ++i) {  // alternate, with new velocities each time
    a.v_D *= 1.1;
    a.omega_rob *= 0.9;
    b.v_D *= 0.8;
    b.omega_rob *= 1.2;
    checkAll(solver, a, "scenario a, velocities #" + std::to_string(i));
    checkAll(solver, b, "scenario b, velocities #" + std::to_string(i));
  }
  EXPECT_EQ(model_a.topology_rebuilds(), rebuilds_a);
  EXPECT_EQ(model_b.topology_rebuilds(), rebuilds_b);
}

TEST(ImpactModelState, AFullCacheRePlacesTheLeastRecentlyUsedSystem) {
  ImpactSolverOptions options;
  options.max_scenarios = 1;
  ImpactSolver solver(options);
  ImpactInput a = defaultInput(), b = defaultInput();
  b.m_obj = 6;
  checkAll(solver, a, "a");
  ImpactModel* model = &solver.modelFor(a);
  const int rebuilds = model->topology_rebuilds();
  checkAll(solver, b, "b on a's System");
  EXPECT_EQ(&solver.modelFor(b), model);
  EXPECT_EQ(model->topology_rebuilds(), rebuilds + 1);
  checkAll(solver, a, "a again");
  EXPECT_EQ(model->topology_rebuilds(), rebuilds + 2);
  ImpactInput rigid = a;  // another object kind needs another System
  rigid.I_obj = 0.03;
  checkAll(solver, rigid, "rigid object");
  EXPECT_EQ(solver.modelFor(rigid).object_kind(), ImpactModel::ObjectKind::kRigid);
  checkAll(solver, a, "point object again");
  options.max_scenarios = 0;
  EXPECT_THROW(ImpactSolver{options}, std::invalid_argument);
}

// The per-scenario factorization takes the same two steps as solveForConstraintImpulses and
// the same rank tolerance, so it must agree to the bit.
TEST(ImpactSolverOptions, ReusedFactorizationIsBitIdentical) {
  ImpactSolverOptions fast_options, reference_options;
  fast_options.cross_check_kkt = false;
  ASSERT_TRUE(fast_options.reuse_factorization);  // the default
  reference_options.reuse_factorization = false;  // solveForConstraintImpulses per solve
  ImpactSolver fast(fast_options), reference(reference_options);
  std::mt19937 rng(42);
  for (int i = 0; i < 100; ++i) {
    ImpactInput in = randomInput(rng, i % 2 == 0);
    for (int k = 0; k < 3; ++k) {  // several velocity sets on one factorization
      in.omega_rob += 0.25;
      const FreeImpact a = fast.calcFreeImpact(in), b = reference.calcFreeImpact(in);
      EXPECT_EQ(a.omega, b.omega);
      EXPECT_EQ(a.v_B, b.v_B);
      EXPECT_EQ(a.hand_impulse, b.hand_impulse);
      const PinnedImpact c = fast.calcPinnedImpact(in), d = reference.calcPinnedImpact(in);
      EXPECT_EQ(c.omega, d.omega);
      EXPECT_EQ(c.foot_impulse, d.foot_impulse);
      EXPECT_EQ(c.hand_impulse, d.hand_impulse);
      EXPECT_TRUE(std::isnan(c.kkt_max_difference));
    }
    if (HasFailure()) break;
  }
  EXPECT_EQ(ImpactSolver::impulseRankTolerance(1),
            SimTK::SqrtEps * std::sqrt(SimTK::SqrtEps));
}

// ---------------------------------------------------------------------------------------
TEST(ImpactValidation, RejectsBadInput) {
  ImpactSolver solver;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto bad = [&](auto mutate) {
    ImpactInput in = defaultInput();
    mutate(in);
    return in;
  };
  const ImpactInput cases[] = {
      bad([](ImpactInput& in) { in.m_rob = 0; }),
      bad([](ImpactInput& in) { in.m_rob = -1; }),
      bad([&](ImpactInput& in) { in.m_rob = nan; }),
      bad([](ImpactInput& in) { in.I_rob = 0; }),
      bad([](ImpactInput& in) { in.m_obj = 0; }),
      bad([](ImpactInput& in) { in.I_obj = -1e-3; }),
      bad([&](ImpactInput& in) { in.I_obj = inf; }),
      bad([&](ImpactInput& in) { in.D.x() = nan; }),
      bad([&](ImpactInput& in) { in.C.y() = inf; }),
      bad([&](ImpactInput& in) { in.torso_pitch = nan; }),
  };
  for (const ImpactInput& in : cases) {
    EXPECT_THROW(solver.calcMassProperties(in), std::invalid_argument);
    EXPECT_THROW(solver.calcFreeImpact(in), std::invalid_argument);
    EXPECT_THROW(solver.calcPinnedImpact(in), std::invalid_argument);
  }
  ImpactInput v = defaultInput();
  v.v_D.y() = nan;
  EXPECT_THROW(solver.calcFreeImpact(v), std::invalid_argument);
  v = defaultInput();
  v.omega_rob = inf;
  EXPECT_THROW(solver.calcPinnedImpact(v), std::invalid_argument);
  // Velocities do not enter the mass properties.
  EXPECT_NO_THROW(solver.calcMassProperties(v));
  // The solver still works after rejecting.
  checkAll(solver, defaultInput(), "after rejections");
}

// An I_obj ~12 orders of magnitude below the rest makes W look rank-deficient to Simbody;
// the solver must say so rather than return a wrong impact.
TEST(ImpactValidation, RefusesARankDeficientSolve) {
  ImpactSolver solver;
  ImpactInput in = defaultInput();
  in.I_obj = 1e-12;
  EXPECT_THROW(solver.calcFreeImpact(in), std::runtime_error);
  EXPECT_THROW(solver.calcPinnedImpact(in), std::runtime_error);
  in.I_obj = 1e-8;  // still well-conditioned enough
  checkAll(solver, in, "I_obj = 1e-8");
}

// The guard lives in the one impact completion every path shares: applyPlasticImpact (the
// articulated model's path) refuses the same dropped constraint as the ImpactSolver, and passes
// the well-conditioned case with a residual at rounding.
TEST(PlasticImpact, EveryPathRefusesADroppedConstraint) {
  for (const double I_obj : {1e-12, 0.03}) {
    ImpactModel model(ImpactModel::ObjectKind::kRigid);
    ImpactModelParameters p;
    p.m_rob = 58;
    p.I_rob = 2.5;
    p.m_obj = 4.5;
    p.I_obj = I_obj;
    p.D = Vec2(0.05, 0.72);
    p.C = Vec2(0.54, 0.495);
    model.configure(p);
    SimTK::State& s = model.updState(ConstraintSet::kGrasp);
    model.setPreImpactVelocity(s, Vec2(-0.2, 0.6), 0.4);
    model.system().realize(s, SimTK::Stage::Velocity);
    if (I_obj < 1e-9) {
      EXPECT_THROW(applyPlasticImpact(model.system(), s, false), std::runtime_error);
    } else {
      const PlasticImpactSolve sol = applyPlasticImpact(model.system(), s, true);
      EXPECT_LE(sol.constraint_error_post, 1e-14);
      EXPECT_LE(sol.kkt_max_difference, 1e-12);
    }
  }
}

TEST(ImpactModelDirect, RejectsAnObjectOfTheWrongKind) {
  ImpactModel rigid(ImpactModel::ObjectKind::kRigid), point(ImpactModel::ObjectKind::kPoint);
  ImpactModelParameters p;
  p.m_rob = 58;
  p.I_rob = 2.5;
  p.m_obj = 4.5;
  p.I_obj = 0;
  p.D = Vec2(0.05, 0.72);
  p.C = Vec2(0.54, 0.495);
  EXPECT_THROW(rigid.configure(p), std::invalid_argument);
  EXPECT_TRUE(point.configure(p));
  EXPECT_FALSE(point.configure(p));  // unchanged: no rebuild
  p.I_obj = 0.03;
  EXPECT_THROW(point.configure(p), std::invalid_argument);
  EXPECT_TRUE(rigid.configure(p));
  EXPECT_THROW(ImpactModel(ImpactModel::ObjectKind::kRigid).updState(ConstraintSet::kNone),
               std::logic_error);
}

}  // namespace
}  // namespace dynlift
