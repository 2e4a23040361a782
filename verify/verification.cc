#include "verify/verification.h"

#include <algorithm>
#include <cmath>

#include "solver/models/pin_pendulum_model.h"
#include "model/torso_trajectory.h"

namespace dynlift {
namespace {

// Tolerances (relative unless the quantity is meant to vanish). Simbody's queries and the
// closed form each carry a few ulps on O(1) numbers, so identities sit at ≤ 1e-13; 1e-12
// leaves room for random scenarios without hiding a real term (the smallest physical
// effects checked here, e.g. I_obj, are ≥ 1e-6 relative).
constexpr double kTolMechanics = 1e-12;
// The foot velocity and impulse of the exact design, relative to the pre-impact momentum:
// they are differences of O(1) momenta.
constexpr double kTolFoot = 1e-9;
// critical_L_B is a bracketed search over CVODE runs at rtol 1e-12; its error is set by the
// integrator's energy drift, ≈ 1e-10 relative.
constexpr double kTolCritical = 1e-8;
// CVODE (Adams, rtol 1e-12) and Simbody's CPodes (accuracy 1e-12) at one common time [rad].
constexpr double kTolCrossCheck = 1e-8;

struct CheckBuilder {
  std::vector<Check>& out;

  void add(const std::string& id, const std::string& eq, const std::string& what, double cf,
           double sim, double scale, double tol, CheckKind kind) {
    const double s = std::max(scale, 1e-300);
    const double residual = std::abs(sim - cf) / s;
    const bool pass = kind == CheckKind::approximation || residual <= tol;
    out.push_back({id, eq, what, cf, sim, residual, tol, kind, pass});
  }
  void identity(const std::string& id, const std::string& eq, const std::string& what, double cf,
                double sim, double tol, double scale = -1) {
    add(id, eq, what, cf, sim, scale < 0 ? std::abs(cf) : scale, tol, CheckKind::identity);
  }
  // A quantity that is an identity in one design and the paper's approximation in another.
  void either(bool exact, const std::string& id, const std::string& eq, const std::string& what,
              double cf, double sim, double tol, double scale = -1) {
    add(id, eq, what, cf, sim, scale < 0 ? std::abs(cf) : scale, tol,
        exact ? CheckKind::identity : CheckKind::approximation);
  }
};

}  // namespace

const char* toString(CheckKind kind) {
  return kind == CheckKind::identity ? "identity" : "approximation";
}

bool Verification::allIdentitiesHold() const {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass; });
}

IdentityTally tallyIdentities(const std::vector<Check>& checks) {
  IdentityTally t;
  for (const Check& c : checks) {
    if (c.kind != CheckKind::identity) continue;
    ++t.identities;
    if (!c.pass) t.failed.push_back(c.id);
  }
  return t;
}

ImpactInput makeImpactInput(const Design& d) {
  ImpactInput in;
  in.m_rob = d.m_rob;
  in.I_rob = d.I_rob;
  in.m_obj = d.m_obj;
  in.I_obj = d.I_obj;
  in.D = d.D;
  in.C = d.C;
  in.v_D = d.V_rob_pre.head<2>();
  in.omega_rob = d.V_rob_pre.z();
  in.torso_pitch = d.torso_pitch_impact;
  return in;
}

Verification measureVerification(const Scenario& scenario, DesignMode mode) {
  Verification v{};
  v.design = calcDesign(scenario, mode);
  const Design& d = v.design;

  // --- Measurements ---------------------------------------------------------------------
  v.impact_input = makeImpactInput(d);
  ImpactSolver solver;
  v.mass = solver.calcMassProperties(v.impact_input);
  v.free_impact = solver.calcFreeImpact(v.impact_input);
  v.pinned_impact = solver.calcPinnedImpact(v.impact_input);

  const MassProperties& mp = v.mass;
  v.pendulum_params = {mp.I_allB, mp.m_all, d.g, mp.A.norm()};
  v.theta0 = std::atan2(mp.A.x(), mp.A.y());
  v.thetadot0 = -v.pinned_impact.omega;
  v.pendulum = runPendulum(v.pendulum_params, v.theta0, v.thetadot0);
  v.critical = findCriticalL_B(v.pendulum_params, v.theta0);

  // One run, two integrators: CVODE against Simbody's CPodes on its own pin model. Upright
  // is unstable with rate λ = √(m g |AB| / I_allB), so any integration error grows like
  // e^{λt}; compare before λt = 3 (a factor 20), not deep along the separatrix.
  const double lambda = std::sqrt(mp.m_all * d.g * mp.A.norm() / mp.I_allB);
  v.cross_check_time = std::min(0.5 * v.pendulum.event_time, 3 / lambda);
  v.cross_check_theta_cvode =
      integratePendulum(v.pendulum_params, v.theta0, v.thetadot0, {v.cross_check_time})[0][0];
  v.cross_check_theta_simbody =
      simulatePinPendulumSimbody(mp.I_allB, mp.m_all, d.g, mp.A.norm(), v.theta0, v.thetadot0,
                                 {v.cross_check_time})[0]
          .theta;

  // The torso trajectory (9)–(10), sampled: velocity by central differences of positions
  // inside the constant-velocity section, where they are exact.
  const double tc = d.finish_time / 2, h = d.finish_time / 16;
  const TorsoState s0 = calcTorsoState(d, 0), sc = calcTorsoState(d, tc);
  const TorsoState sm = calcTorsoState(d, tc - h), sp = calcTorsoState(d, tc + h);
  v.torso_path_sampled = (sc.position - s0.position).norm();
  v.v_robz_sampled = ((sp.position - sm.position) / (2 * h)).dot(d.e_l);
  v.omega_rob_sampled = (sp.q - sm.q) / (2 * h);
  return v;
}

std::vector<Check> calcChecks(const Verification& v) {
  const Design& d = v.design;
  const MassProperties& mp = v.mass;
  const bool exact = d.mode == DesignMode::exact;
  const DesignMode mode = d.mode;
  std::vector<Check> checks;
  CheckBuilder c{checks};
  const FreeImpact& f = v.free_impact;
  const PinnedImpact& p = v.pinned_impact;
  const double p_pre = f.linear_momentum_pre.norm();
  const double L_scale = std::abs(d.I_rob * d.omega_rob_pre) +
                         d.m_rob * d.D.norm() * d.V_rob_pre.head<2>().norm();

  c.identity("mass.m_all", "", "m_all of the Simbody model [kg]", d.m_all, mp.m_all, kTolMechanics);
  c.identity("mass.A_x", "", "A_x, whole-system CoM [m]", d.A.x(), mp.A.x(), kTolMechanics, d.r_AB);
  c.identity("mass.A_z", "", "A_z, whole-system CoM [m]", d.A.y(), mp.A.y(), kTolMechanics, d.r_AB);
  c.identity("mass.I_all", "", "I_all about A [kg m^2]", d.I_all, mp.I_all, kTolMechanics);
  c.identity("mass.I_allB", "(1)", "I_allB about B [kg m^2]", d.I_allB, mp.I_allB, kTolMechanics);

  c.identity("free.linear_momentum_x", "", "free impact: p_x post vs pre [kg m/s]",
             f.linear_momentum_pre.x(), f.linear_momentum_post.x(), kTolMechanics, p_pre);
  c.identity("free.linear_momentum_z", "", "free impact: p_z post vs pre [kg m/s]",
             f.linear_momentum_pre.y(), f.linear_momentum_post.y(), kTolMechanics, p_pre);
  c.identity("free.angular_momentum_A", "(2)", "free impact: L_A post vs pre [kg m^2/s]",
             f.angular_momentum_A_pre, f.angular_momentum_A_post, kTolMechanics, L_scale);
  c.identity("eq3.L_A_post", "(3)", "I_all omega_all(post) vs measured L_A post [kg m^2/s]",
             d.I_all * d.omega_all_post, f.angular_momentum_A_post, kTolMechanics, L_scale);
  c.identity("eq8.omega_all", "(8)", "omega_all(post) vs free-impact omega [rad/s]",
             d.omega_all_post, f.omega, kTolMechanics);
  c.identity("free.v_allx", "", "*v_allx(post) = 0 vs free-impact v_A . *x [m/s]", 0.0,
             f.v_A.dot(d.x_star), kTolMechanics, f.v_A.norm());
  c.either(exact, "eq4.v_allz", "(4)", "*v_allz(post) = |r_BF| omega_all vs free-impact v_A . *z [m/s]",
           d.v_allz_post, f.v_A.dot(d.e_l), kTolMechanics);
  c.either(exact, "eq7.L_B", "(7)", "L_B vs free-impact L_B post [kg m^2/s]", d.L_B, f.L_B_post,
           kTolMechanics);
  c.identity("free.kkt", "", "free impact: Simbody vs dense KKT [m/s, rad/s]", 0.0,
             f.kkt_max_difference, kTolMechanics, std::max(f.v_A.norm(), std::abs(f.omega)));

  c.identity("pinned.L_B", "", "pinned impact: L_B post vs pre [kg m^2/s]", p.L_B_pre, p.L_B_post,
             kTolMechanics, L_scale);
  c.identity("pinned.v_B", "", "pinned impact: body point at B stays still [m/s]", 0.0,
             p.v_B_post.norm(), kTolMechanics, std::max(p.v_A.norm(), 1e-300));
  c.identity("pinned.kkt", "", "pinned impact: Simbody vs dense KKT [m/s, rad/s]", 0.0,
             p.kkt_max_difference, kTolMechanics, std::max(p.v_A.norm(), std::abs(p.omega)));
  c.either(exact, "eq1.L_B_pre", "(1)", "L_B vs L_B(pre) the impact delivers [kg m^2/s]", d.L_B,
           p.L_B_pre, kTolMechanics);

  c.identity("eq1.critical_L_B", "(1)", "L_B vs critical_L_B found by CVODE [kg m^2/s]", d.L_B,
             v.critical.critical_L_B, kTolCritical);
  c.identity("pendulum.cvode_vs_simbody", "", "theta_A at t_c: CVODE vs Simbody CPodes [rad]",
             v.cross_check_theta_simbody, v.cross_check_theta_cvode, kTolCrossCheck, 1.0);

  const Vec2 BC = -d.C;
  c.identity("eq5.r_BE", "(5)", "|r_BE| vs point-to-line distance B to l1 [m]",
             (BC - BC.dot(d.e_l) * d.e_l).norm(), d.r_BE, kTolMechanics);
  // Mode paper reads (6) as the gap r_ACx, exact whenever B is on the −*x side of l1.
  const bool eq6_exact = mode == DesignMode::exact || (mode == DesignMode::paper && d.C.dot(d.x_star) > 0);
  c.either(eq6_exact, "eq6.r_BF", "(6)", "|r_BF| (this mode) vs distance B to l2 [m]",
           d.r_BF_exact, d.r_BF, kTolMechanics);

  c.identity("eq12.path_length", "(12)", "|r_D0D| vs sampled displacement D(t_f/2) - D(0) [m]",
             d.path_length, v.torso_path_sampled, kTolMechanics);
  c.identity("eq13.v_robz", "(13)", "*v_robz(pre) vs sampled torso speed at t_f/2 [m/s]",
             d.v_robz_pre, v.v_robz_sampled, kTolMechanics);
  c.identity("eq14.omega_rob", "(14)", "*omega_rob(pre) vs sampled dq/dt at t_f/2 [rad/s]",
             d.omega_rob_pre, v.omega_rob_sampled, kTolMechanics,
             std::max(std::abs(d.omega_rob_pre), 1e-300));

  // The CoPn at B: the foot velocity (free impact) and foot impulse (pinned impact) vanish.
  c.either(exact, "copn.foot_velocity", "(4)", "foot velocity |v_B|, free impact [m/s]", 0.0,
           f.v_B.norm(), kTolFoot, p_pre / d.m_all);
  c.either(exact, "copn.foot_impulse", "(4)", "foot impulse |J_B|, pinned impact [N s]", 0.0,
           p.foot_impulse.norm(), kTolFoot, p_pre);
  // t_f* measured: v_robz ∝ 1/t_f, so the t_f at which the simulated free impact delivers
  // eq. (4)'s v_allz is t_f (v_A . *z) / v_allz.
  c.either(exact, "finish_time", "(13)", "t_f chosen vs t_f* from the free impact [s]",
           d.finish_time, d.finish_time * f.v_A.dot(d.e_l) / d.v_allz_post, kTolMechanics);
  return checks;
}

Verification calcVerification(const Scenario& scenario, DesignMode mode) {
  Verification v = measureVerification(scenario, mode);
  v.checks = calcChecks(v);
  return v;
}

}  // namespace dynlift
