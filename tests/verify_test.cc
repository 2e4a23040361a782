// `dynlift verify`: every identity on the default and on random scenarios in all three modes,
// the exact design's CoPn at B, eq. (1) against the integrated separatrix, and the exit codes.
#include "verify/verification.h"
#include "verify/output/verify_report.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/random_scenario.h"
#include "tests/run_command.h"

namespace dynlift {
namespace {

using testing::defaultScenario;
using testing::randomScenario;
using testing::runDynlift;

void expectIdentitiesHold(const Verification& v, const std::string& context) {
  for (const Check& c : v.checks)
    if (c.kind == CheckKind::identity) {
      EXPECT_LE(c.residual, c.tolerance) << context << ": " << c.id << " (" << c.quantity << ") "
                                         << c.closed_form << " vs " << c.simulated;
    }
  EXPECT_TRUE(v.allIdentitiesHold()) << context;
}

const Check& findCheck(const Verification& v, const std::string& id) {
  for (const Check& c : v.checks)
    if (c.id == id) return c;
  throw std::runtime_error("no check " + id);
}

class VerifyModes : public ::testing::TestWithParam<DesignMode> {};

TEST_P(VerifyModes, DefaultScenarioIdentitiesHold) {
  expectIdentitiesHold(calcVerification(defaultScenario(), GetParam()), "default");
}

TEST_P(VerifyModes, RandomScenarioIdentitiesHold) {
  std::mt19937 rng(1234 + static_cast<int>(GetParam()));
  for (int i = 0; i < 200; ++i) {
    const Scenario s = randomScenario(rng, GetParam());
    const Verification v = calcVerification(s, GetParam());
    expectIdentitiesHold(v, "draw " + std::to_string(i));
    // critical_L_B against eq. (1), found by integration only.
    EXPECT_LE(std::abs(v.critical.critical_L_B - v.design.L_B), 1e-8 * v.design.L_B) << "draw " << i;
    if (::testing::Test::HasFailure()) break;  // one broken draw is enough to diagnose
  }
}

TEST_P(VerifyModes, EveryCheckNamesItsEquationOrLaw) {
  const Verification v = calcVerification(defaultScenario(), GetParam());
  EXPECT_GE(v.checks.size(), 25u);
  for (const Check& c : v.checks) {
    EXPECT_FALSE(c.id.empty());
    EXPECT_FALSE(c.quantity.empty());
    EXPECT_TRUE(std::isfinite(c.residual)) << c.id;
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, VerifyModes,
                         ::testing::Values(DesignMode::paper, DesignMode::printed, DesignMode::exact),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(VerifyExact, FootVelocityAndImpulseVanishRelativeToThePreImpactMomentum) {
  std::mt19937 rng(99);
  for (int i = 0; i < 200; ++i) {
    const Scenario s = i == 0 ? defaultScenario() : randomScenario(rng, DesignMode::exact);
    const Verification v = calcVerification(s, DesignMode::exact);
    const double p_pre = v.free_impact.linear_momentum_pre.norm();
    EXPECT_LE(v.free_impact.v_B.norm() * v.mass.m_all, 1e-9 * p_pre) << "draw " << i;
    EXPECT_LE(v.pinned_impact.foot_impulse.norm(), 1e-9 * p_pre) << "draw " << i;
    EXPECT_EQ(findCheck(v, "copn.foot_impulse").kind, CheckKind::identity);
    // L_B(pre) = L_B: the pendulum neither falls back nor overshoots by more than rounding.
    EXPECT_LE(std::abs(v.pinned_impact.L_B_pre - v.design.L_B), 1e-12 * v.design.L_B);
  }
}

TEST(VerifyPaper, ReportsTheThreeSimplificationsWithTheirSizes) {
  const Verification v = calcVerification(defaultScenario(), DesignMode::paper);
  // Foot impulse: J_B = m_all ω_pin (−A_z, A_x) − m_rob v_D, hand-derived in conventions §5.
  const Design& d = v.design;
  const double omega_pin = d.L_B_pre / d.I_allB;
  const Vec2 J = d.m_all * omega_pin * Vec2(-d.A.y(), d.A.x()) - d.m_rob * d.V_rob_pre.head<2>();
  EXPECT_NEAR((v.pinned_impact.foot_impulse - J).norm(), 0, 1e-12 * J.norm());
  EXPECT_GT(J.norm(), 1.0);  // 13.7 N s: a real impulse
  const Check& foot = findCheck(v, "copn.foot_impulse");
  EXPECT_EQ(foot.kind, CheckKind::approximation);
  EXPECT_TRUE(foot.pass);
  EXPECT_EQ(findCheck(v, "finish_time").kind, CheckKind::approximation);
  EXPECT_NEAR(findCheck(v, "finish_time").simulated, d.finish_time_consistent, 1e-12);
  // t_f = 1 s > t_f* = 0.990 s: too little momentum, so the pendulum falls back.
  EXPECT_EQ(v.pendulum.outcome, PendulumOutcome::falls_back);
  EXPECT_GT(v.pendulum.extreme_angle, 0);
  const std::string text = formatVerifyTable(v);
  for (const char* f : {"N s", "hops", "t_f* = 0.990308", "falls forward"})
    EXPECT_NE(text.find(f), std::string::npos) << f;
}

TEST(VerifyPrinted, MisprintedEq6OvershootsUpright) {
  const Verification v = calcVerification(defaultScenario(), DesignMode::printed);
  EXPECT_EQ(findCheck(v, "eq6.r_BF").kind, CheckKind::approximation);
  EXPECT_GT(findCheck(v, "eq6.r_BF").residual, 0.5);  // 0.231 m against 0.558 m
  EXPECT_EQ(v.pendulum.outcome, PendulumOutcome::crosses_upright);
  EXPECT_LT(v.pendulum.rate_at_upright, 0);
}

TEST(VerifyCli, JsonHasTheSpecKeysAndExitsZero) {
  const testing::CommandResult r = runDynlift("verify --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* k : {"v_A", "omega", "v_B", "linear_momentum_pre", "linear_momentum_post",
                        "angular_momentum_A_pre", "angular_momentum_A_post"})
    EXPECT_TRUE(j.at("free_impact").contains(k)) << k;
  for (const char* k : {"omega", "L_B_pre", "L_B_post", "foot_impulse", "hand_impulse",
                        "kinetic_energy_pre", "kinetic_energy_post"})
    EXPECT_TRUE(j.at("pinned_impact").contains(k)) << k;
  for (const char* k : {"outcome", "event_time", "extreme_angle", "rate_at_upright", "critical_L_B"})
    EXPECT_TRUE(j.at("pendulum").contains(k)) << k;
  EXPECT_TRUE(j.at("design").contains("L_B"));
  for (const auto& c : j.at("checks"))
    for (const char* k : {"id", "equation", "quantity", "closed_form", "simulated", "residual",
                          "tolerance", "kind", "pass"})
      EXPECT_TRUE(c.contains(k)) << k;
}

// A measurement moved by 1e-6 of itself breaks its identity (tolerance 1e-12), and the table
// says FAIL; moving an approximation changes its size but never fails it.
TEST(VerifyChecks, AMovedMeasurementFailsItsIdentity) {
  Verification v = measureVerification(loadScenario(""), DesignMode::paper);
  ASSERT_TRUE(tallyIdentities(calcChecks(v)).failed.empty());
  Verification broken = v;
  broken.pinned_impact.L_B_post *= 1 + 1e-6;
  broken.checks = calcChecks(broken);
  EXPECT_EQ(tallyIdentities(broken.checks).failed, std::vector<std::string>{"pinned.L_B"});
  EXPECT_FALSE(broken.allIdentitiesHold());
  EXPECT_NE(formatVerifyTable(broken).find("FAIL"), std::string::npos);
  Verification approx = v;
  approx.pinned_impact.foot_impulse *= 1.5;
  approx.checks = calcChecks(approx);
  EXPECT_TRUE(approx.allIdentitiesHold());
}

TEST(VerifyCli, BadInputExitsTwo) {
  for (const char* args : {"verify --set object.mass=0", "verify --mode nope",
                           "verify --scenario /no/such/file.toml", "verify --no-such-flag x"}) {
    const testing::CommandResult r = runDynlift(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace dynlift
