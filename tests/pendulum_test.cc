// Tests of the CVODE post-impact pendulum (solver/cvode/pendulum_cvode.h) against the invariants and
// closed forms of I_allB θ̈ = m_all g r_AB sin θ, against the paper's eq. (1), and against the
// independent Simbody pin model (solver/models/pin_pendulum_model.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "solver/models/pin_pendulum_model.h"
#include "solver/cvode/pendulum_cvode.h"

namespace dynlift {
namespace {

// The default scenario (HRP-2 with the 4.5 kg box, conventions §8) after the impact.
constexpr PendulumParams kDefault{35.127012499999990, 62.5, 9.80665, 0.70894789540557910};
constexpr double kDefaultPhiA = 0.12058372427710427;

double eq1(const PendulumParams& p, double phi_A) {
  return std::sqrt(2.0 * p.I_allB * p.m_all * p.g * p.r_AB * (1.0 - std::cos(phi_A)));
}

double energy(const PendulumParams& p, double theta, double thetadot) {
  return 0.5 * p.I_allB * thetadot * thetadot + p.m_all * p.g * p.r_AB * std::cos(theta);
}

double lambda(const PendulumParams& p) { return std::sqrt(p.m_all * p.g * p.r_AB / p.I_allB); }

std::vector<double> grid(double t_end, int n) {
  std::vector<double> t(n + 1);
  for (int i = 0; i <= n; ++i) t[i] = t_end * i / n;
  return t;
}

// (a) Energy is the pendulum's only invariant; with rtol = 1e-12 each of the few hundred
// steps commits ~1e-12 relative error, so the drift over a long run (through the upright
// region and a full swing down past θ = π/2) stays orders of magnitude below 1e-9 of the
// energy scale m g r. A wrong right-hand side (sign, factor) breaks it at O(1).
TEST(PendulumCvode, ConservesEnergyAlongRuns) {
  const PendulumParams& p = kDefault;
  const double L_B = eq1(p, kDefaultPhiA);
  const double scale = p.m_all * p.g * p.r_AB;
  const auto times = grid(3.0, 300);  // ≈ 10.5/λ: both runs end far from upright
  for (PendulumMethod method : {PendulumMethod::adams_newton, PendulumMethod::adams_fixed_point,
                                PendulumMethod::bdf_newton}) {
    PendulumOptions options;
    options.method = method;
    for (double factor : {0.9, 1.1}) {
      const double thetadot0 = -factor * L_B / p.I_allB;
      const double E0 = energy(p, kDefaultPhiA, thetadot0);
      const auto states = integratePendulum(p, kDefaultPhiA, thetadot0, times, options);
      ASSERT_EQ(states.size(), times.size());
      double worst = 0.0;
      for (const auto& s : states) worst = std::max(worst, std::fabs(energy(p, s[0], s[1]) - E0));
      EXPECT_LE(worst, 1e-9 * scale)
          << "method " << static_cast<int>(method) << " factor " << factor;

      // The event state of a run lies on the same energy level.
      const PendulumRun run = runPendulum(p, kDefaultPhiA, thetadot0, options);
      EXPECT_LE(std::fabs(energy(p, run.theta_end, run.thetadot_end) - E0), 1e-9 * scale);
    }
  }
}

// (b) For |θ| ≪ 1, sin θ = θ − θ³/6 + …, so θ(t) = θ0 cosh λt + (θ̇0/λ) sinh λt up to the
// cubic term. The deviation δ = θ − θ_lin obeys δ̈ − λ²δ = λ²(sin θ − θ) with δ(0) = δ̇(0) = 0,
// hence |δ(t)| ≤ (θ_max³/6)(cosh λt − 1): that bound is the physics part of the tolerance.
// atol is scaled to θ0 (1e-12 θ0) so the integration error stays relative; its share of the
// budget is 1e-9 θ_max (rtol 1e-12 grown by e^{λT} ≈ 20 over T = 3/λ, with a wide margin).
TEST(PendulumCvode, MatchesLinearisedSolutionAtSmallAngles) {
  const PendulumParams& p = kDefault;
  const double lam = lambda(p);
  const double theta0 = 1e-5;
  for (double rate_factor : {-0.5, -1.0, -2.0}) {  // falls back, ≈ separatrix, crosses
    const double thetadot0 = rate_factor * lam * theta0;
    PendulumOptions options;
    options.atol = 1e-12 * theta0;
    const double T = 3.0 / lam;
    const auto times = grid(T, 60);
    const auto states = integratePendulum(p, theta0, thetadot0, times, options);
    double theta_max = 0.0;
    for (double t : times) {
      theta_max = std::max(
          theta_max, std::fabs(theta0 * std::cosh(lam * t) + thetadot0 / lam * std::sinh(lam * t)));
    }
    theta_max *= 1.01;  // the true solution differs from the linear one by far less than 1%
    for (std::size_t i = 0; i < times.size(); ++i) {
      const double t = times[i];
      const double linear = theta0 * std::cosh(lam * t) + thetadot0 / lam * std::sinh(lam * t);
      const double linear_rate = theta0 * lam * std::sinh(lam * t) + thetadot0 * std::cosh(lam * t);
      const double bound =
          std::pow(theta_max, 3) / 6.0 * (std::cosh(lam * t) - 1.0) + 1e-9 * theta_max;
      EXPECT_LE(std::fabs(states[i][0] - linear), bound) << "t = " << t;
      // δ̇ obeys the same bound times λ (differentiate the Green's function).
      const double rate_bound =
          lam * (std::pow(theta_max, 3) / 6.0 * std::sinh(lam * t) + 1e-9 * theta_max);
      EXPECT_LE(std::fabs(states[i][1] - linear_rate), rate_bound) << "t = " << t;
    }
  }
}

// (c) Energy predicts both outcomes without integrating: below eq. (1) the body stops where
// m g r cos θ_ext = E, i.e. cos θ_ext = cos φ_A + L²/(2 I m g r); above it, it reaches
// θ = 0 with θ̇ = −sqrt(2(E − m g r)/I). CVODE locates the events to ~1e-14 in time and both
// quantities are stationary or first-order insensitive there (θ̇ = 0 at the turn-back; θ̈ = 0
// at θ = 0), so the 1e-9 tolerance is left to the integration error (~1e-12) with margin.
TEST(PendulumCvode, OutcomesMatchEnergyPredictions) {
  const PendulumParams& p = kDefault;
  const double phi = kDefaultPhiA;
  const double L_B = eq1(p, phi);
  const double K = 2.0 * p.I_allB * p.m_all * p.g * p.r_AB;

  const double L_low = 0.9 * L_B;
  const PendulumRun low = runPendulum(p, phi, -L_low / p.I_allB);
  EXPECT_EQ(low.outcome, PendulumOutcome::falls_back);
  const double theta_ext = std::acos(std::cos(phi) + L_low * L_low / K);
  EXPECT_NEAR(low.extreme_angle, theta_ext, 1e-9);
  EXPECT_EQ(low.theta_end, low.extreme_angle);
  EXPECT_NEAR(low.thetadot_end, 0.0, 1e-9);
  EXPECT_EQ(low.rate_at_upright, 0.0);
  EXPECT_GT(low.event_time, 0.0);
  EXPECT_GT(low.steps, 0);

  const double L_high = 1.1 * L_B;
  const PendulumRun high = runPendulum(p, phi, -L_high / p.I_allB);
  EXPECT_EQ(high.outcome, PendulumOutcome::crosses_upright);
  const double E = 0.5 * L_high * L_high / p.I_allB + p.m_all * p.g * p.r_AB * std::cos(phi);
  const double rate = -std::sqrt(2.0 * (E - p.m_all * p.g * p.r_AB) / p.I_allB);
  EXPECT_LE(std::fabs(high.rate_at_upright / rate - 1.0), 1e-9);
  EXPECT_NEAR(high.theta_end, 0.0, 1e-12);
  EXPECT_EQ(high.extreme_angle, 0.0);
  EXPECT_GT(high.steps, 0);

  // The event time belongs to the event-free trajectory too: θ changes sign across it.
  const auto states = integratePendulum(p, phi, -L_high / p.I_allB,
                                        {0.99 * high.event_time, 1.01 * high.event_time});
  EXPECT_GT(states[0][0], 0.0);
  EXPECT_LT(states[1][0], 0.0);
}

TEST(PendulumCvode, AlreadyFallingBackAtImpact) {
  for (double thetadot0 : {0.0, -0.0, 0.3}) {
    const PendulumRun run = runPendulum(kDefault, kDefaultPhiA, thetadot0);
    EXPECT_EQ(run.outcome, PendulumOutcome::falls_back);
    EXPECT_EQ(run.event_time, 0.0);
    EXPECT_EQ(run.extreme_angle, kDefaultPhiA);
    EXPECT_EQ(run.theta_end, kDefaultPhiA);
    EXPECT_EQ(run.thetadot_end, thetadot0);
    EXPECT_EQ(run.steps, 0);
  }
}

TEST(PendulumCvode, ShortHorizonReportsApproachingUpright) {
  PendulumOptions options;
  options.t_max = 0.05;  // far shorter than either event (≈ 0.4 s at ±10 %)
  const PendulumRun run =
      runPendulum(kDefault, kDefaultPhiA, -eq1(kDefault, kDefaultPhiA) / kDefault.I_allB, options);
  EXPECT_EQ(run.outcome, PendulumOutcome::approaches_upright);
  EXPECT_DOUBLE_EQ(run.event_time, 0.05);
  EXPECT_EQ(run.extreme_angle, 0.0);
  EXPECT_EQ(run.rate_at_upright, 0.0);
  EXPECT_STREQ(toString(PendulumOutcome::crosses_upright), "crosses_upright");
  EXPECT_STREQ(toString(PendulumOutcome::falls_back), "falls_back");
  EXPECT_STREQ(toString(PendulumOutcome::approaches_upright), "approaches_upright");
}

// (d) The separatrix found by bracketing over CVODE runs is eq. (1). The bracket is 1e-11 wide
// and the integration error moves the apparent separatrix by ~1e-12 relative (measured:
// 1.7e-12 on the default scenario), so 1e-8 is a test of eq. (1), not of the search.
void expectCriticalMatchesEq1(const PendulumParams& p, double phi, const PendulumOptions& options) {
  const CriticalSearch c = findCriticalL_B(p, phi, options);
  const double L_B = eq1(p, phi);
  EXPECT_LE(std::fabs(c.critical_L_B / L_B - 1.0), 1e-8)
      << "I=" << p.I_allB << " m=" << p.m_all << " g=" << p.g << " r=" << p.r_AB << " phi=" << phi;
  EXPECT_LE(c.bracket_lo, c.critical_L_B);
  EXPECT_GE(c.bracket_hi, c.critical_L_B);
  EXPECT_LE(c.bracket_hi - c.bracket_lo, 1e-11 * c.bracket_hi);
  EXPECT_GT(c.runs, 0);
}

TEST(PendulumCvode, CriticalMomentumIsEq1OnDefaultScenario) {
  for (PendulumMethod method : {PendulumMethod::adams_newton, PendulumMethod::adams_fixed_point,
                                PendulumMethod::bdf_newton}) {
    PendulumOptions options;
    options.method = method;
    expectCriticalMatchesEq1(kDefault, kDefaultPhiA, options);
  }
  const CriticalSearch c = findCriticalL_B(kDefault, kDefaultPhiA);
  // Bisection alone would need 41 runs from [0, I λ] (I λ ≈ 8.3 L_B here) to 1e-11 relative;
  // the regula-falsi search must never need more than that.
  EXPECT_LE(c.runs, 45);
}

// The bracket is what the search proves, so each end is re-run on its own, in a fresh CVODE
// session (the search reuses one through CVodeReInit, which must not leave state behind):
// bracket_lo must fall back and bracket_hi must cross upright. rel_tol 1e-17 is below
// rounding and exercises the stop on a minimal bracket. The run counts guard the point of
// regula falsi: ≈ 3–6 runs where bisection takes ≈ 41.
void expectBracketHolds(const PendulumParams& p, double phi, const PendulumOptions& options,
                        double rel_tol, int max_runs) {
  const CriticalSearch c = findCriticalL_B(p, phi, options, rel_tol);
  const std::string where = "I=" + std::to_string(p.I_allB) + " m=" + std::to_string(p.m_all) +
                            " g=" + std::to_string(p.g) + " r=" + std::to_string(p.r_AB) +
                            " phi=" + std::to_string(phi) + " rel_tol=" + std::to_string(rel_tol);
  ASSERT_LT(c.bracket_lo, c.bracket_hi) << where;
  EXPECT_LE(c.bracket_hi - c.bracket_lo, std::max(rel_tol, 1e-15) * c.bracket_hi) << where;
  EXPECT_STREQ(toString(runPendulum(p, phi, -c.bracket_lo / p.I_allB, options).outcome),
               "falls_back")
      << where;
  EXPECT_STREQ(toString(runPendulum(p, phi, -c.bracket_hi / p.I_allB, options).outcome),
               "crosses_upright")
      << where;
  EXPECT_LE(c.runs, max_runs) << where;
}

TEST(PendulumCvode, CriticalBracketEndsAreProvenByReruns) {
  for (PendulumMethod method : {PendulumMethod::adams_newton, PendulumMethod::adams_fixed_point,
                                PendulumMethod::bdf_newton}) {
    PendulumOptions options;
    options.method = method;
    for (double rel_tol : {1e-6, 1e-11, 1e-17}) {
      expectBracketHolds(kDefault, kDefaultPhiA, options, rel_tol, 12);
    }
  }
  std::mt19937 rng(1607u);
  std::uniform_real_distribution<double> mass(5.0, 150.0), radius(0.1, 1.5), gravity(1.6, 25.0),
      spread(0.0, 3.0), angle(0.01, 2.5);
  for (int i = 0; i < 20; ++i) {
    PendulumParams p{};
    p.m_all = mass(rng);
    p.r_AB = radius(rng);
    p.g = gravity(rng);
    p.I_allB = p.m_all * p.r_AB * p.r_AB * (1.0 + spread(rng));
    expectBracketHolds(p, angle(rng), PendulumOptions{}, 1e-11, 12);
  }
}

TEST(PendulumCvode, CriticalMomentumIsEq1OnRandomParameters) {
  std::mt19937 rng(20070410u);
  std::uniform_real_distribution<double> mass(5.0, 150.0), radius(0.1, 1.5), gravity(1.6, 25.0),
      spread(0.0, 3.0), angle(0.01, 2.5);
  for (int i = 0; i < 60; ++i) {
    PendulumParams p{};
    p.m_all = mass(rng);
    p.r_AB = radius(rng);
    p.g = gravity(rng);
    p.I_allB = p.m_all * p.r_AB * p.r_AB * (1.0 + spread(rng));  // I_allB = I_all + m r²
    expectCriticalMatchesEq1(p, angle(rng), PendulumOptions{});
  }
}

// dynlift's two-element N_VLinearSum repeats SUNDIALS' own case analysis; if a SUNDIALS
// release computed it differently, runs would stop being bit-identical. Every method, runs that
// cross, turn back and approach upright, and dense output through both branches of an event.
TEST(PendulumCvode, OwnLinearSumIsSundialsToTheBit) {
  std::mt19937 rng(20070411u);
  std::uniform_real_distribution<double> mass(5.0, 150.0), radius(0.1, 1.5), gravity(1.6, 25.0),
      spread(0.0, 3.0), angle(0.01, 2.5), factor(0.8, 1.2);
  const PendulumMethod methods[] = {PendulumMethod::adams_newton, PendulumMethod::adams_fixed_point,
                                    PendulumMethod::bdf_newton};
  long steps = 0;
  for (int i = 0; i < 40; ++i) {
    PendulumParams p{};
    p.m_all = mass(rng);
    p.r_AB = radius(rng);
    p.g = gravity(rng);
    p.I_allB = p.m_all * p.r_AB * p.r_AB * (1.0 + spread(rng));
    const double theta0 = angle(rng);
    const double thetadot0 = -factor(rng) * eq1(p, theta0) / p.I_allB;
    for (PendulumMethod m : methods) {
      PendulumOptions own, reference;
      own.method = reference.method = m;
      reference.sundials_linear_sum = true;
      const PendulumRun a = runPendulum(p, theta0, thetadot0, own);
      const PendulumRun b = runPendulum(p, theta0, thetadot0, reference);
      ASSERT_EQ(a.outcome, b.outcome) << "case " << i;
      EXPECT_EQ(a.event_time, b.event_time) << "case " << i;
      EXPECT_EQ(a.extreme_angle, b.extreme_angle) << "case " << i;
      EXPECT_EQ(a.rate_at_upright, b.rate_at_upright) << "case " << i;
      EXPECT_EQ(a.theta_end, b.theta_end) << "case " << i;
      EXPECT_EQ(a.thetadot_end, b.thetadot_end) << "case " << i;
      EXPECT_EQ(a.steps, b.steps) << "case " << i;
      steps += a.steps;
      const std::vector<double> t = grid(2.0 / lambda(p), 16);
      EXPECT_EQ(integratePendulum(p, theta0, thetadot0, t, own),
                integratePendulum(p, theta0, thetadot0, t, reference))
          << "case " << i;
    }
  }
  EXPECT_GT(steps, 40 * 3 * 20);  // the comparison ran through real integrations
}

// (e)
TEST(PendulumCvode, RejectsInvalidInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<PendulumParams> bad_params = {
      {0.0, 62.5, 9.8, 0.7},  {-1.0, 62.5, 9.8, 0.7}, {nan, 62.5, 9.8, 0.7},
      {35.0, 0.0, 9.8, 0.7},  {35.0, inf, 9.8, 0.7},  {35.0, 62.5, -9.8, 0.7},
      {35.0, 62.5, nan, 0.7}, {35.0, 62.5, 9.8, 0.0}, {35.0, 62.5, 9.8, -inf}};
  for (const PendulumParams& p : bad_params) {
    EXPECT_THROW(runPendulum(p, 0.1, -0.1), std::invalid_argument);
    EXPECT_THROW(integratePendulum(p, 0.1, -0.1, {1.0}), std::invalid_argument);
    EXPECT_THROW(findCriticalL_B(p, 0.1), std::invalid_argument);
  }
  for (double theta0 : {0.0, -0.1, 3.2, nan, inf}) {
    EXPECT_THROW(runPendulum(kDefault, theta0, -0.1), std::invalid_argument);
    EXPECT_THROW(findCriticalL_B(kDefault, theta0), std::invalid_argument);
  }
  EXPECT_THROW(runPendulum(kDefault, 0.1, nan), std::invalid_argument);
  EXPECT_THROW(integratePendulum(kDefault, nan, -0.1, {1.0}), std::invalid_argument);
  EXPECT_THROW(integratePendulum(kDefault, 0.1, inf, {1.0}), std::invalid_argument);
  EXPECT_THROW(integratePendulum(kDefault, 0.1, -0.1, {1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(integratePendulum(kDefault, 0.1, -0.1, {-1.0}), std::invalid_argument);
  EXPECT_THROW(integratePendulum(kDefault, 0.1, -0.1, {nan}), std::invalid_argument);

  PendulumOptions options;
  options.rtol = 0.0;
  EXPECT_THROW(runPendulum(kDefault, 0.1, -0.1, options), std::invalid_argument);
  options = PendulumOptions{};
  options.atol = nan;
  EXPECT_THROW(runPendulum(kDefault, 0.1, -0.1, options), std::invalid_argument);
  options = PendulumOptions{};
  options.t_max = -1.0;
  EXPECT_THROW(runPendulum(kDefault, 0.1, -0.1, options), std::invalid_argument);
  EXPECT_THROW(findCriticalL_B(kDefault, 0.1, PendulumOptions{}, 0.0), std::invalid_argument);
  EXPECT_THROW(findCriticalL_B(kDefault, 0.1, PendulumOptions{}, nan), std::invalid_argument);

  EXPECT_THROW(simulatePinPendulumSimbody(0.0, 62.5, 9.8, 0.7, 0.1, -0.1, {1.0}),
               std::invalid_argument);
  // I_allB below m r² would need a negative central inertia.
  EXPECT_THROW(simulatePinPendulumSimbody(1.0, 62.5, 9.8, 0.7, 0.1, -0.1, {1.0}),
               std::invalid_argument);
  EXPECT_THROW(simulatePinPendulumSimbody(35.0, 62.5, 9.8, 0.7, 0.1, -0.1, {1.0, 0.0}),
               std::invalid_argument);
}

TEST(PendulumCvode, IntegrateHandlesZeroAndRepeatedTimes) {
  const auto states = integratePendulum(kDefault, 0.1, -0.2, {0.0, 0.0, 0.5, 0.5, 1.0});
  ASSERT_EQ(states.size(), 5u);
  EXPECT_EQ(states[0][0], 0.1);
  EXPECT_EQ(states[0][1], -0.2);
  EXPECT_EQ(states[1], states[0]);
  EXPECT_EQ(states[3], states[2]);
  EXPECT_TRUE(integratePendulum(kDefault, 0.1, -0.2, {}).empty());
}

// (f) Simbody derives the same motion from a Pin mobilizer, mass properties and uniform
// gravity (θ_A = −q). Both integrators run at ~1e-12 local accuracy; over 2 s (7/λ) the
// saddle amplifies errors by at most e^7 ≈ 1e3, so 1e-8 rad leaves a decade of margin above
// the measured ~2e-10.
TEST(PendulumCvode, AgreesWithSimbodyPinModel) {
  const PendulumParams& p = kDefault;
  const double L_B = eq1(p, kDefaultPhiA);
  const auto times = grid(2.0, 100);
  for (double factor : {0.0, 0.9, 1.0, 1.1, 1.5}) {
    const double thetadot0 = -factor * L_B / p.I_allB;
    const auto cvode = integratePendulum(p, kDefaultPhiA, thetadot0, times);
    const auto simbody = simulatePinPendulumSimbody(p.I_allB, p.m_all, p.g, p.r_AB, kDefaultPhiA,
                                                    thetadot0, times, 1e-12, /*use_cpodes=*/true);
    ASSERT_EQ(simbody.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
      EXPECT_EQ(simbody[i].t, times[i]);
      EXPECT_NEAR(cvode[i][0], simbody[i].theta, 1e-8) << "factor " << factor << " t " << times[i];
      EXPECT_NEAR(cvode[i][1], simbody[i].thetadot, 1e-8)
          << "factor " << factor << " t " << times[i];
    }
  }
}

// The Simbody model with its explicit Runge–Kutta–Merson integrator, and a body that is a
// point mass at A (I_all = 0), as a check on the model rather than on CPodes.
TEST(PendulumCvode, SimbodyMersonAndPointMassAgree) {
  PendulumParams p = kDefault;
  p.I_allB = p.m_all * p.r_AB * p.r_AB;
  const double thetadot0 = -0.95 * eq1(p, 0.3) / p.I_allB;
  const auto times = grid(1.5, 30);
  const auto cvode = integratePendulum(p, 0.3, thetadot0, times);
  const auto merson = simulatePinPendulumSimbody(p.I_allB, p.m_all, p.g, p.r_AB, 0.3, thetadot0,
                                                 times, 1e-12, /*use_cpodes=*/false);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(cvode[i][0], merson[i].theta, 1e-8) << "t " << times[i];
    EXPECT_NEAR(cvode[i][1], merson[i].thetadot, 1e-8) << "t " << times[i];
  }
}

}  // namespace
}  // namespace dynlift
