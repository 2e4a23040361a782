// The closed form, eqs. (1)–(14), checked against values derived independently in the test
// (first principles for the default scenario, identities over random scenarios).
#include "model/closed_form.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "model/cam_curve.h"
#include "model/constraints.h"
#include "model/torso_trajectory.h"
#include "model/zmp.h"
#include "tests/random_scenario.h"

namespace dynlift {
namespace {

using testing::defaultScenario;
using testing::randomScenario;

constexpr double kRel = 1e-12;  // identities: a handful of rounding errors in double

::testing::AssertionResult RelNear(double a, double b, double rel) {
  const double scale = std::max({std::abs(a), std::abs(b), 1e-300});
  if (std::abs(a - b) <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << ": relative difference "
                                       << std::abs(a - b) / scale << " > " << rel;
}

// Default scenario, every equation derived by hand in the test (conventions §4, §8).
TEST(ClosedFormDefault, WholeSystemByHand) {
  const Design d = calcDesign(defaultScenario(), DesignMode::paper);
  // A = (58 (0.05, 0.72) + 4.5 (0.54, 0.495)) / 62.5 = (5.33, 43.9875) / 62.5.
  EXPECT_TRUE(RelNear(d.m_all, 62.5, kRel));
  EXPECT_TRUE(RelNear(d.A.x(), 5.33 / 62.5, kRel));
  EXPECT_TRUE(RelNear(d.A.y(), 43.9875 / 62.5, kRel));
  // I_all = 2.5 + 58 |AD|² + 4.5 |AC|², AD = (-0.03528, 0.0162), AC = (0.45472, -0.2088).
  const double I_all = 2.5 + 58 * (0.03528 * 0.03528 + 0.0162 * 0.0162) +
                       4.5 * (0.45472 * 0.45472 + 0.2088 * 0.2088);
  EXPECT_TRUE(RelNear(d.I_all, I_all, kRel));
  EXPECT_TRUE(RelNear(d.I_all, 3.7140676, kRel));
  EXPECT_TRUE(RelNear(d.I_allB, 3.7140676 + 62.5 * (0.08528 * 0.08528 + 0.7038 * 0.7038), kRel));
  // φ_A: the angle of BA from the vertical, tan φ_A = A_x / A_z.
  EXPECT_TRUE(RelNear(std::tan(d.phi_A), 0.08528 / 0.7038, kRel));
}

TEST(ClosedFormDefault, Eq1IsTheEnergyToReachUpright) {
  // Energy: ½ L²/I_allB lifts the CoM from |AB| cos φ_A to |AB|.
  const Design d = calcDesign(defaultScenario(), DesignMode::paper);
  // |AB|(1 − cos φ_A) from heights: at φ_A ≈ 7° the subtraction costs 2 of 16 digits.
  const double rise = d.r_AB - d.A.y();
  EXPECT_TRUE(RelNear(0.5 * d.L_B * d.L_B / d.I_allB, d.m_all * 9.80665 * rise, kRel));
  EXPECT_TRUE(RelNear(d.L_B, 14.888495332349962337, kRel));  // 40-digit evaluation
}

TEST(ClosedFormDefault, Eqs5To8ByHand) {
  const Design d = calcDesign(defaultScenario(), DesignMode::paper);
  const double s = std::sqrt(0.5);  // sin 135° = −cos 135°
  // Eq. (5): distance from B to the line through C at 135°: |x_c sin φ − z_c cos φ|.
  EXPECT_TRUE(RelNear(d.r_BE, (0.54 + 0.495) * s, kRel));
  // *x = (sin φ, −cos φ) = (s, s): r_ACx = (C − A)·*x.
  EXPECT_TRUE(RelNear(d.r_ACx, ((0.54 - 0.08528) + (0.495 - 0.7038)) * s, kRel));
  EXPECT_TRUE(RelNear(d.r_BF_exact, (0.08528 + 0.7038) * s, kRel));
  // Mode paper reads (6) as the gap between l1 and l2: exactly B to l2 here.
  EXPECT_TRUE(RelNear(d.r_BF, d.r_BF_exact, kRel));
  const double r_AC = std::hypot(0.54 - 0.08528, 0.495 - 0.7038);
  EXPECT_TRUE(RelNear(d.r_BF_printed, (0.54 + 0.495) * s - r_AC, kRel));
  // Eq. (8) from (4) and (7): L_B = r_BF m_all (r_BF ω) + I_all ω.
  EXPECT_TRUE(RelNear(d.L_B, d.r_BF * 62.5 * d.v_allz_post + 3.7140676 * d.omega_all_post, kRel));
  EXPECT_TRUE(RelNear(d.v_allz_post, d.r_BF * d.omega_all_post, kRel));
}

TEST(ClosedFormDefault, Eqs9To14ByHand) {
  const Design d = calcDesign(defaultScenario(), DesignMode::paper);
  const double pi = 3.14159265358979323846;
  const double Vm = 8 * pi / (5 * pi + 4);
  // (12): α = 0.15 / 0.5; (13): v = 0.15 / 1.0 · Vm / 0.5.
  EXPECT_TRUE(RelNear(d.alpha, 0.3, kRel));
  EXPECT_TRUE(RelNear(d.v_robz_pre, 0.3 * Vm, kRel));
  // (3): angular momentum about A, with r_ADx = −r_ACx m_obj/m_rob.
  EXPECT_TRUE(RelNear(2.5 * d.omega_rob_pre,
                      d.I_all * d.omega_all_post + d.r_ACx * 4.5 * d.v_robz_pre, kRel));
  // (14): β = ω_rob t_f / Vm.
  EXPECT_TRUE(RelNear(d.beta, d.omega_rob_pre / Vm, kRel));
  // D0 = D − 0.15 (cos 135°, sin 135°).
  EXPECT_TRUE(RelNear(d.D0.x(), 0.05 + 0.15 * std::sqrt(0.5), kRel));
  EXPECT_TRUE(RelNear(d.D0.y(), 0.72 - 0.15 * std::sqrt(0.5), kRel));
  // V_rob = Rot(φ)[0, v, ω]: along l1 at 135°.
  EXPECT_TRUE(RelNear(d.V_rob_pre.x(), -d.v_robz_pre * std::sqrt(0.5), kRel));
  EXPECT_TRUE(RelNear(d.V_rob_pre.y(), d.v_robz_pre * std::sqrt(0.5), kRel));
  // t_f*: m_rob v_robz(pre) = m_all v_allz(post), with v_robz ∝ 1/t_f.
  EXPECT_TRUE(RelNear(58 * d.v_robz_pre * (1.0 / d.finish_time_consistent),
                      62.5 * d.v_allz_post, kRel));
}

TEST(ClosedFormDefault, LiftingHeightIsTheCircleAboutB) {
  const Design d = calcDesign(defaultScenario(), DesignMode::paper);
  EXPECT_TRUE(RelNear(d.C_s.norm(), std::hypot(0.54, 0.495), kRel));
  // The whole body turns by φ_A: C_s − C makes the same angle as A turning to upright.
  EXPECT_NEAR(std::atan2(d.C_s.y(), d.C_s.x()) - std::atan2(0.495, 0.54), d.phi_A, 1e-14);
  EXPECT_EQ(d.z_lift, d.C_s.y());
  EXPECT_GT(d.z_lift, 0.495);  // it really lifts
}

TEST(ClosedFormDefault, TrajectoryReachesTheImpactState) {
  const Design d = calcDesign(defaultScenario(), DesignMode::paper);
  const TorsoState s0 = calcTorsoState(d, 0), s = calcTorsoState(d, d.finish_time / 2);
  EXPECT_NEAR((s0.position - d.D0).norm(), 0, 1e-15);
  EXPECT_NEAR((s.position - d.D).norm(), 0, 1e-15);
  EXPECT_TRUE(RelNear(s.velocity.norm(), d.v_robz_pre, kRel));
  EXPECT_TRUE(RelNear(s.omega, d.omega_rob_pre, kRel));
  EXPECT_NEAR(s.acceleration.norm(), 0, 1e-15);
  EXPECT_NEAR(s.lean, d.torso_pitch_impact, 1e-15);
}

// The three modes differ only where conventions §4/§6 say they do.
TEST(ClosedFormModes, ExactDesignPutsTheCoPnAtB) {
  const Design d = calcDesign(defaultScenario(), DesignMode::exact);
  const Vec2 v_D = d.V_rob_pre.head<2>();
  // v_D ⟂ BA, and the free-impact foot velocity v_A + ω ẑ × (B − A) vanishes.
  EXPECT_NEAR(v_D.dot(d.A) / (v_D.norm() * d.A.norm()), 0, 1e-15);
  const Vec2 v_A = d.m_rob * v_D / d.m_all;
  const double omega = (d.I_rob * d.omega_rob_pre + d.m_rob * cross(d.D - d.A, v_D)) / d.I_all;
  const Vec2 v_B = v_A + omega * Vec2(d.A.y(), -d.A.x());
  EXPECT_LT(v_B.norm(), 1e-15 * v_A.norm() * 10);
  EXPECT_TRUE(RelNear(d.r_BF, d.r_AB, kRel));
  EXPECT_TRUE(RelNear(d.r_BF_exact, d.r_AB, kRel));
  EXPECT_TRUE(RelNear(d.finish_time, d.finish_time_consistent, kRel));
}

TEST(ClosedFormModes, PrintedDiffersFromPaperOnlyInEq6) {
  const Design p = calcDesign(defaultScenario(), DesignMode::paper);
  const Design q = calcDesign(defaultScenario(), DesignMode::printed);
  EXPECT_EQ(p.L_B, q.L_B);
  EXPECT_EQ(p.r_BE, q.r_BE);
  EXPECT_EQ(p.v_robz_pre, q.v_robz_pre);  // eq. (13) does not see eq. (6)
  EXPECT_TRUE(RelNear(q.r_BF, q.r_BF_printed, kRel));
  EXPECT_GT(std::abs(q.r_BF - p.r_BF), 0.3);  // the misprint costs 0.33 m here
}

// Properties over random scenarios (seeded): identities that must hold to rounding.
class ClosedFormRandom : public ::testing::TestWithParam<DesignMode> {};

TEST_P(ClosedFormRandom, EnergyOfEq1) {
  std::mt19937 rng(20070410);
  for (int i = 0; i < 500; ++i) {
    const Scenario s = randomScenario(rng, GetParam());
    const Design d = calcDesign(s, GetParam());
    // ½ I_allB (L_B/I_allB)² = m_all g |AB| (1 − cos φ_A). The CoM rise |AB| − A_z is taken
    // as A_x² / (|AB| + A_z), the same number without the cancellation at small φ_A.
    const double omega = d.L_B / d.I_allB;
    const double rise = d.A.x() * d.A.x() / (d.A.norm() + d.A.y());
    EXPECT_TRUE(RelNear(0.5 * d.I_allB * omega * omega, d.m_all * s.world.gravity * rise, kRel))
        << "draw " << i;
  }
}

TEST_P(ClosedFormRandom, Eq5IsThePointToLineDistance) {
  std::mt19937 rng(5);
  for (int i = 0; i < 500; ++i) {
    const Scenario s = randomScenario(rng, GetParam());
    const Design d = calcDesign(s, GetParam());
    // B = 0: remove from B − C its component along l1.
    const Vec2 BC = -d.C;
    const Vec2 perp = BC - BC.dot(d.e_l) * d.e_l;
    EXPECT_TRUE(RelNear(d.r_BE, perp.norm(), kRel)) << "draw " << i;
    // And the distance from B to l2 through A is |A · *x|.
    const Vec2 BA = -d.A;
    EXPECT_TRUE(RelNear(std::abs(d.r_BF_exact), (BA - BA.dot(d.e_l) * d.e_l).norm(), 1e-11));
  }
}

TEST_P(ClosedFormRandom, Eq3ConservesAngularMomentumAboutA) {
  std::mt19937 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Scenario s = randomScenario(rng, GetParam());
    const Design d = calcDesign(s, GetParam());
    const Vec2 v_D = d.V_rob_pre.head<2>();
    const double L_A_pre = d.I_rob * d.omega_rob_pre + d.m_rob * cross(d.D - d.A, v_D);
    const double scale = std::abs(d.I_rob * d.omega_rob_pre) + d.m_rob * (d.D - d.A).norm() * v_D.norm();
    EXPECT_NEAR(L_A_pre, d.I_all * d.omega_all_post, kRel * scale) << "draw " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, ClosedFormRandom,
                         ::testing::Values(DesignMode::paper, DesignMode::printed, DesignMode::exact),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(ClosedFormRandomExact, ConservesLinearMomentumAndCarriesL_B) {
  std::mt19937 rng(2007);
  for (int i = 0; i < 500; ++i) {
    const Scenario s = randomScenario(rng, DesignMode::exact);
    const Design d = calcDesign(s, DesignMode::exact);
    EXPECT_TRUE(RelNear(d.m_rob * d.v_robz_pre, d.m_all * d.v_allz_post, kRel)) << "draw " << i;
    // L_B(pre) = I_rob ω_rob + m_rob D × v_D, from the design's V_rob_pre, not its L_B_pre.
    const Vec2 v_D = d.V_rob_pre.head<2>();
    const double L_B_pre = d.I_rob * d.V_rob_pre.z() + d.m_rob * cross(d.D, v_D);
    const double scale = std::abs(d.I_rob * d.V_rob_pre.z()) + d.m_rob * d.D.norm() * v_D.norm();
    EXPECT_NEAR(L_B_pre, d.L_B, kRel * scale) << "draw " << i;
    // v_D ⟂ BA.
    EXPECT_NEAR(v_D.dot(d.A), 0, kRel * v_D.norm() * d.A.norm()) << "draw " << i;
    // Eq. (13) gives back the v_robz the design chose.
    const CamSample half = calcCam(0.5);
    EXPECT_TRUE(RelNear(calcVRobzPre(d.path_length, d.finish_time, half.S, half.V), d.v_robz_pre, kRel));
  }
}

TEST(ClosedFormRandomPaper, PaperReadingIsTheDistanceToL2) {
  std::mt19937 rng(11);
  for (int i = 0; i < 500; ++i) {
    const Scenario s = randomScenario(rng, DesignMode::paper);
    const Design d = calcDesign(s, DesignMode::paper);
    // When B and A lie on the same side of l1 as *x points away from, |r_BE| − r_ACx = A·*x.
    if (d.C.dot(d.x_star) > 0) {
      EXPECT_NEAR(d.r_BF, d.r_BF_exact, 1e-14) << "draw " << i;
    }
  }
}

TEST(Constraints, MarginsAtRestAreTheStaticMoments) {
  const Scenario s = defaultScenario();
  const double W = 4.5 * 9.80665;
  // At rest the floor carries the whole weight: it pushes the foot up with m_all g (conventions §1).
  const ConstraintMargins m = calcConstraintMargins(s, Vec2(0, 0), 0, Vec2(0, 62.5 * 9.80665));
  EXPECT_DOUBLE_EQ(m.m15, 0.4 * W);
  EXPECT_DOUBLE_EQ(m.m16, W * 0.15);   // weight at x_obj holds edge 1 down
  EXPECT_DOUBLE_EQ(m.m17, W * 0.15);   // and edge 2
  EXPECT_DOUBLE_EQ(m.m18, W);
  EXPECT_DOUBLE_EQ(m.m19, 0.8 * 62.5 * 9.80665);
  EXPECT_DOUBLE_EQ(m.m20, 62.5 * 9.80665);
  // Pulling the box up by its full weight zeroes (18) and, with the grasp at the CoM, (15).
  const ConstraintMargins up = calcConstraintMargins(s, Vec2(0, W), 0, Vec2(0, 1));
  EXPECT_NEAR(up.m18, 0, 1e-12);
  EXPECT_NEAR(up.m15, 0, 1e-12);
  // A forward push at the handle height tips the box about edge 2: τ_edg2 = W (d − x) − f z_h.
  const double f_tip = W * 0.15 / 0.495;
  EXPECT_NEAR(calcMargin17(s, Vec2(f_tip, 0)), 0, 1e-12);
  EXPECT_NEAR(calcMargin16(s, Vec2(-f_tip, 0)), 0, 1e-12);
  EXPECT_LT(calcMargin20(Vec2(0, -1)), 0);  // a floor that would pull the foot down: (20) broken
}

TEST(Zmp, StaticZmpIsTheGroundProjectionOfTheCoM) {
  const std::vector<BodyMotion> bodies = {{58, 2.5, Vec2(0.05, 0.72), Vec2(0, 0), 0},
                                          {4.5, 0, Vec2(0.54, 0.495), Vec2(0, 0), 0}};
  EXPECT_NEAR(calcZmpX(bodies, 9.80665), 5.33 / 62.5, 1e-15);
}

TEST(Zmp, HorizontalAccelerationAndPitchMoveItAsTheMomentBalanceSays) {
  // One body at height h accelerating forward at a: p = x − h a / g. Pitching back (ω̇ > 0)
  // moves p forward by I ω̇ / (m g).
  const double g = 9.80665;
  EXPECT_NEAR(calcZmpX({{10, 0, Vec2(0.1, 0.8), Vec2(2, 0), 0}}, g), 0.1 - 0.8 * 2 / g, 1e-15);
  EXPECT_NEAR(calcZmpX({{10, 3, Vec2(0.1, 0.8), Vec2(0, 0), 1.5}}, g), 0.1 + 3 * 1.5 / (10 * g),
              1e-15);
  EXPECT_THROW(calcZmpX({{10, 0, Vec2(0, 1), Vec2(0, -g), 0}}, g), std::domain_error);
}

}  // namespace
}  // namespace dynlift

namespace dynlift {
namespace {

// The per-equation functions are what calcDesign runs; here each is set against the paper's
// own form, evaluated independently with trigonometry, on random designs. 1 − cos φ_A from a
// computed angle loses log10(1/φ_A²) digits, so the comparison uses 2 sin²(φ_A/2) instead.
TEST(ClosedFormEquations, PerEquationFunctionsAreThePapersForms) {
  std::mt19937 rng(1405);
  for (int i = 0; i < 500; ++i) {
    const DesignMode mode = static_cast<DesignMode>(i % 3);
    const Scenario s = randomScenario(rng, mode);
    const Design d = calcDesign(s, mode);
    const double phi_A = std::atan2(d.A.x(), d.A.y());
    const double one_minus_cos = 2 * std::sin(phi_A / 2) * std::sin(phi_A / 2);
    EXPECT_TRUE(RelNear(calcOneMinusCosPhiA(d.A, d.r_AB), one_minus_cos, 1e-13)) << "draw " << i;
    EXPECT_TRUE(RelNear(d.L_B, std::sqrt(2 * d.I_allB * d.m_all * d.g * d.r_AB * one_minus_cos), 1e-13))
        << "draw " << i;
    // Eq. (5) as printed, |x_c tan φ − z_c| / √(tan²φ + 1), away from φ = 90° where it breaks.
    const double tan_phi = std::tan(d.lift_angle);
    if (std::abs(std::cos(d.lift_angle)) > 1e-3) {
      const double printed5 = std::abs(d.C.x() * tan_phi - d.C.y()) / std::sqrt(tan_phi * tan_phi + 1);
      // tan φ has condition number ~ φ (1 + tan²φ)/|tan φ| ≤ 1e3 φ here: 1e-11 of the terms' size.
      const double scale = (std::abs(d.C.x() * tan_phi) + std::abs(d.C.y())) / std::sqrt(tan_phi * tan_phi + 1);
      EXPECT_NEAR(d.r_BE, printed5, 1e-11 * scale) << "draw " << i;
    }
    EXPECT_EQ(d.r_BF, calcR_BF(mode, d.r_BE, d.r_ACx, d.r_AC, d.r_AB)) << "draw " << i;
    EXPECT_EQ(d.r_BF_printed, calcR_BF(DesignMode::printed, d.r_BE, d.r_ACx, d.r_AC, d.r_AB)) << "draw " << i;
  }
}

}  // namespace
}  // namespace dynlift
