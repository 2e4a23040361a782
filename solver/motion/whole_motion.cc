#include "solver/motion/whole_motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/articulated_kinematics.h"
#include "solver/models/articulated_model.h"
#include "model/support_sharing.h"
#include "model/torso_trajectory.h"
#include "model/upright_braking.h"
#include "model/zmp.h"
#include "solver/impact/plastic_impact.h"

namespace dynlift {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kHoldDuration = 0.5;  // s of static hold at the end
// "Practically upright": within 1e-3 of the lift angle, at 1e-3 of the impact rate. On the
// separatrix the rest of the creep takes forever and rounding decides its side.
constexpr double kUprightFraction = 1e-3;
// kReachedFraction (model/lift_verdict.h): a turn-back within 2 % of φ_A of upright counts as reaching it: the angle goes as the square
// root of the momentum shortfall, so a 1e-4 relative shortfall (the light-limb model's limb
// masses) already stops it ≈ 1 % of φ_A short.

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// The floor cannot pull: a sample that asks for a vertical floor reaction ≤ 0 ends the motion.
// Thrown inside this file only, caught by simulateWholeMotion(), which reports it as a result.
struct LeftFloor {
  double t;
  const char* phase;
  double f_z;
};

void requireFloorContact(const std::vector<BodyMotion>& bodies, double g, double t, const char* phase) {
  const double f_z = calcFloorReactionZ(bodies, g);
  if (!(f_z > 0)) throw LeftFloor{t, phase, f_z};
}

PointMotion rigidAboutB(const Vec2& p_impact, double delta, double omega, double alpha) {
  const Vec2 p = rotate(delta, p_impact);
  return {p, crossOmega(omega, p), crossOmega(alpha, p) - omega * omega * p};
}

// Newton–Euler totals from Simbody's body accelerations (robot bodies, the static feet, box).
struct Loads {
  RobotLoad robot;
  std::vector<BodyMotion> all;
  Vec2 box_F;  // m_box (a_box + g ẑ): what holds the box up and accelerates it
};

Loads calcLoads(const Scenario& s, const ArticulatedModel& model, SimTK::State& state,
                const ArticulatedState& k, const PointMotion& box, double box_angle,
                double box_omega, double box_alpha) {
  const double g = s.world.gravity;
  model.setState(state, k, box, box_angle, box_omega);
  const SimTK::Vector udot = model.calcUDot(state, k, box.a, box_alpha);
  const auto bodies = model.calcBodyAccelerations(state, udot);
  Loads L;
  L.robot = {Vec2(0, s.legs.foot_mass * g), 0.0};  // feet: static at x = 0 (under the ankle)
  L.all.push_back({s.legs.foot_mass, 0, Vec2(0, s.legs.ankle_height / 2), Vec2(0, 0), 0});
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto& b = bodies[i];
    L.all.push_back(b);
    const Vec2 F = b.m * (b.acceleration + Vec2(0, g));
    if (i + 1 == bodies.size()) {
      L.box_F = F;
      continue;
    }
    L.robot.F_rob += F;
    L.robot.M_rob += b.I * b.omega_dot + b.m * cross(b.position, b.acceleration) + b.m * g * b.position.x();
  }
  return L;
}

void fillPose(MotionSample& m, const ArticulatedState& k, const PointMotion& box) {
  m.torso = k.torso.com.p;
  m.torso_pitch = -k.torso.angle;
  std::copy(k.q, k.q + 7, m.q);
  m.object = box.p;
}

// Box on the floor: the support is shared by the policy.
MotionSample sampleOnFloor(const Scenario& s, const Loads& L, const Vec2& C, double t) {
  requireFloorContact(L.all, s.world.gravity, t, "preliminary");
  MotionSample m{};
  const SupportSharing sh = calcSupportSharing(s, L.robot, C);
  m.zmp_x = calcZmpX(L.all, s.world.gravity);
  m.foot_cop_x = sh.foot_cop_x;
  m.f_foot = sh.f_foot;
  m.f_hand = sh.f_hand;
  m.margins = calcConstraintMargins(s, sh.f_hand, 0, sh.f_foot);
  m.support_feasible = sh.feasible;
  return m;
}

// Box in the hand: everything stands on the foot.
MotionSample sampleLifted(const Scenario& s, const Loads& L, double t, const char* phase) {
  requireFloorContact(L.all, s.world.gravity, t, phase);
  MotionSample m{};
  m.zmp_x = calcZmpX(L.all, s.world.gravity);
  m.foot_cop_x = m.zmp_x;
  m.f_hand = L.box_F;
  m.f_foot = L.robot.F_rob + L.box_F;
  m.margins = {kNaN, kNaN, kNaN, kNaN, calcMargin19(s, m.f_foot), calcMargin20(m.f_foot)};
  m.support_feasible = m.margins.m19 >= 0 && m.margins.m20 >= 0 && m.zmp_x >= s.robot.heel &&
                       m.zmp_x <= s.robot.toe;
  return m;
}

ArticulatedState solveOrThrow(const Scenario& s, const TorsoMotion& torso, const PointMotion& hand,
                              const char* phase, double t) {
  ArticulatedState k;
  KinematicsFailure f;
  if (!solveArticulated(s, torso, hand, k, f))
    throw InputError("simulate: the pose is out of reach in the " + std::string(phase) +
                     " phase at t = " + fmt(t) + " s: " + f.chain + ": " + f.why);
  return k;
}

TorsoMotion preliminaryTorso(const Design& d, double t) {
  const TorsoState ts = calcTorsoState(d, t);
  return {{ts.position, ts.velocity, ts.acceleration}, ts.lean, -ts.omega, -ts.alpha_dot};
}

}  // namespace

const char* toString(MotionPhase phase) {
  switch (phase) {
    case MotionPhase::preliminary: return "preliminary";
    case MotionPhase::pendulum: return "pendulum";
    case MotionPhase::hold: return "hold";
    case MotionPhase::static_lift: return "static";
  }
  return "?";
}

LiftEvidence calcLiftEvidence(const WholeMotion& w) {
  LiftEvidence e;
  for (const MotionSample& m : w.samples) {
    const bool on_floor = m.phase == MotionPhase::preliminary;
    e.zmp_inside_support = e.zmp_inside_support && m.zmp_x >= w.heel && m.zmp_x <= (on_floor ? w.support_front : w.toe);
    e.constraints_hold = e.constraints_hold && m.support_feasible;
  }
  if (w.impact_reached) {
    e.foot_impulse = w.impact.foot_impulse;
    e.impulse_scale = w.impact.linear_momentum_pre.norm();
    e.phi_A = std::atan2(w.impact.A_upper.x(), w.impact.A_upper.y());
    // The held foot's impulse against μ_foot; the forces of the phases are (19)'s, in constraints_hold.
    const Vec2 J = w.impact.foot_impulse;
    e.mu_foot = w.mu_foot;
    e.friction_demand = J.y() > 0 ? std::abs(J.x()) / J.y() : 0;
  }
  e.left_floor = w.outcome == LiftOutcome::left_floor;
  e.left_floor_time = w.left_floor_time;
  e.fell_back = w.outcome == LiftOutcome::fell_back;
  e.final_angle = w.final_angle;
  e.box_rise = w.samples.empty() ? 0 : w.samples.back().object.y() - w.samples.front().object.y();
  e.design_rise = w.design.z_lift - w.design.C.y();
  return e;
}

LiftVerdict calcLiftVerdict(const WholeMotion& w) { return calcLiftVerdict(calcLiftEvidence(w)); }

RobotLoad calcRobotLoad(const MotionSample& m, const Vec2& C) {
  const double R_z = m.f_foot.y();
  return {m.f_foot - m.f_hand, m.foot_cop_x * R_z - cross(C, m.f_hand)};
}

const char* toString(LiftOutcome o) {
  switch (o) {
    case LiftOutcome::reached_upright: return "reached_upright";
    case LiftOutcome::braked_after_upright: return "braked_after_upright";
    case LiftOutcome::held_short_of_upright: return "held_short_of_upright";
    case LiftOutcome::fell_back: return "fell_back";
    case LiftOutcome::left_floor: return "left_floor";
  }
  return "?";
}

void checkSampleSpacing(double dt, double duration, const std::string& quantity) {
  if (!(dt > 0 && dt <= kMaxSampleSpacing))
    throw InputError(quantity + " = " + fmt(dt) + " s: must be in (0, " + fmt(kMaxSampleSpacing) +
                                           "] s (coarser under-samples the impact and the braking)",
                     quantity);
  if (duration > 0 && duration / dt > static_cast<double>(kMaxSamples))
    throw InputError(quantity + " = " + fmt(dt) + " s: the " + fmt(duration) + " s motion would take " +
                                           fmt(duration / dt) + " samples, above the cap of " +
                                           std::to_string(kMaxSamples) + " samples (CSV rows): dt must be >= " +
                                           fmt(duration / static_cast<double>(kMaxSamples)) + " s",
                     quantity);
}

namespace {

void simulateInto(WholeMotion& w, const Scenario& s, DesignMode mode, double dt);

}  // namespace

WholeMotion simulateWholeMotion(const Scenario& s, DesignMode mode, double dt) {
  if (!s.has_articulated)
    throw InputError("simulate: the scenario has no articulated robot: add the [legs], [torso] and [arms] sections (see data/hrp2_box.toml)");
  checkSampleSpacing(dt, 0);
  WholeMotion w{};
  try {
    simulateInto(w, s, mode, dt);
  } catch (const LeftFloor& lf) {
    w.outcome = LiftOutcome::left_floor;
    w.left_floor_time = lf.t;
    w.left_floor_phase = lf.phase;
    w.left_floor_reaction_z = lf.f_z;
    if (!w.impact_reached) w.zmp_before_impact = w.zmp_after_impact = 0;
    if (!w.pendulum_reached) w.zmp_after_impact = w.zmp_before_impact;
    w.final_angle = 0;
  }
  return w;
}

namespace {

void simulateInto(WholeMotion& w, const Scenario& s, DesignMode mode, double dt) {
  w.design = calcDesign(s, mode);
  w.dt = dt;
  w.heel = s.robot.heel;
  w.toe = s.robot.toe;
  w.mu_foot = s.robot.mu_foot;
  w.support_front = s.objectFarEdgeX();
  const Design& d = w.design;
  const double g = s.world.gravity;
  const double t_imp = d.finish_time / 2;
  const PointMotion C_rest{d.C, Vec2(0, 0), Vec2(0, 0)};
  checkSampleSpacing(dt, t_imp + kHoldDuration);

  // The pose at the impact fixes the model's grasp frame and pivot station.
  const ArticulatedState k_imp = solveOrThrow(s, preliminaryTorso(d, t_imp), C_rest, "impact", t_imp);
  const ArticulatedModel model(s, k_imp);
  SimTK::State free_state = model.makeState(ImpactConstraints::none);

  // --- Preliminary -------------------------------------------------------------------------
  std::size_t n = 0;
  for (; n * dt < t_imp; ++n) {
    const double t = n * dt;
    const ArticulatedState k = solveOrThrow(s, preliminaryTorso(d, t), C_rest, "preliminary", t);
    const Loads L = calcLoads(s, model, free_state, k, C_rest, 0, 0, 0);
    MotionSample m = sampleOnFloor(s, L, d.C, t);
    m.t = t;
    m.phase = MotionPhase::preliminary;
    fillPose(m, k, C_rest);
    w.samples.push_back(m);
  }
  {
    const Loads L = calcLoads(s, model, free_state, k_imp, C_rest, 0, 0, 0);
    requireFloorContact(L.all, g, t_imp, "preliminary");
    w.zmp_before_impact = calcZmpX(L.all, g);
  }
  w.impact_reached = true;

  // --- Impact --------------------------------------------------------------------------------
  ArticulatedImpact& imp = w.impact;
  {  // The physical impact: the foot held by the floor, the legs passive.
    SimTK::State sf = model.makeState(ImpactConstraints::held_foot);
    model.setState(sf, k_imp, C_rest, 0, 0);
    model.calcMomentum(sf, imp.linear_momentum_pre, imp.L_B_pre);
    imp.kinetic_energy_pre = model.system().calcKineticEnergy(sf);
    const PlasticImpactSolve solve = applyPlasticImpact(model.system(), sf, true);
    Vec2 p_post;
    double L_post = 0;
    model.calcMomentum(sf, p_post, L_post);
    imp.foot_impulse = p_post - imp.linear_momentum_pre;
    imp.foot_moment_B = L_post - imp.L_B_pre;
    imp.pivot_velocity_free = model.findPivotVelocity(sf);
    imp.foot_kkt_max_difference = solve.kkt_max_difference;
    imp.foot_constraint_error_post = solve.constraint_error_post;
  }
  // The plan's impact: the pivot at B added.
  SimTK::State st = model.makeState(ImpactConstraints::pinned);
  model.setState(st, k_imp, C_rest, 0, 0);
  const PlasticImpactSolve solve = applyPlasticImpact(model.system(), st, true);
  model.calcMomentum(st, imp.linear_momentum_post, imp.L_B_post);
  imp.kinetic_energy_post = model.system().calcKineticEnergy(st);
  imp.plan_impulse = imp.linear_momentum_post - imp.linear_momentum_pre;
  imp.pin_impulse = model.calcPivotImpulse(st, solve.lambda);
  imp.omega_post = model.findTorsoOmega(st);
  imp.kkt_max_difference = solve.kkt_max_difference;
  imp.constraint_error_post = solve.constraint_error_post;
  imp.arm_stretch = k_imp.arm_stretch;
  model.calcUpperBodyMassProperties(st, imp.m_upper, imp.A_upper, imp.I_upperB);

  // --- Pendulum: the rigid upper body about B, from CVODE --------------------------------------
  const double r_u = imp.A_upper.norm();
  const PendulumParams pp{imp.I_upperB, imp.m_upper, g, r_u};
  const double theta0 = std::atan2(imp.A_upper.x(), imp.A_upper.y());
  const double thetadot0 = -imp.omega_post;
  w.pendulum = runPendulum(pp, theta0, thetadot0);
  const double k_grav = imp.m_upper * g * r_u / imp.I_upperB;
  // Every branch below ends within the pendulum's event, a braking of √(2/k) and the hold.
  checkSampleSpacing(dt, t_imp + w.pendulum.event_time + std::sqrt(2 / k_grav) + kHoldDuration);
  w.pendulum_reached = true;

  std::vector<double> taus;
  for (std::size_t j = n; (j * dt - t_imp) <= w.pendulum.event_time; ++j) taus.push_back(j * dt - t_imp);
  const auto traj = integratePendulum(pp, theta0, thetadot0, taus);

  // Everything the upper body carries, at the impact: torso CoM, lean, the grasp point.
  const double lean_imp = -k_imp.torso.angle;
  auto upperBodyPose = [&](double theta, double thetadot, double thetaddot, double t, MotionPhase phase) {
    const double delta = theta0 - theta, omega = -thetadot, alpha = -thetaddot;
    TorsoMotion tm{rigidAboutB(k_imp.torso.com.p, delta, omega, alpha), lean_imp - delta, -omega, -alpha};
    const PointMotion hand = rigidAboutB(d.C, delta, omega, alpha);
    const ArticulatedState k = solveOrThrow(s, tm, hand, toString(phase), t);
    const Loads L = calcLoads(s, model, free_state, k, hand, delta, omega, alpha);
    MotionSample m = sampleLifted(s, L, t, toString(phase));
    m.t = t;
    m.phase = phase;
    fillPose(m, k, hand);
    return m;
  };

  w.outcome = LiftOutcome::fell_back;
  double theta_end = theta0, t_end = t_imp;
  bool stopped_upright = false;
  for (std::size_t i = 0; i < taus.size(); ++i) {
    const double th = traj[i][0], thd = traj[i][1];
    w.samples.push_back(upperBodyPose(th, thd, k_grav * std::sin(th), t_imp + taus[i], MotionPhase::pendulum));
    if (i == 0) w.zmp_after_impact = w.samples.back().zmp_x;
    theta_end = th;
    t_end = t_imp + taus[i];
    if (std::abs(th) <= kUprightFraction * theta0 && std::abs(thd) <= kUprightFraction * std::abs(thetadot0)) {
      stopped_upright = true;
      break;
    }
  }
  std::size_t j = static_cast<std::size_t>(std::llround(t_end / dt)) + 1;  // next grid index

  if (stopped_upright || w.pendulum.outcome == PendulumOutcome::approaches_upright) {
    w.outcome = LiftOutcome::reached_upright;
  } else if (w.pendulum.outcome == PendulumOutcome::crosses_upright) {
    // Brake at the constant rate that keeps the ZMP closest to B (model/upright_braking.h).
    Braking& b = w.braking;
    b.braked = true;
    b.start_time = t_imp + w.pendulum.event_time;
    b.rate_at_upright = w.pendulum.rate_at_upright;
    const UprightBraking plan = calcUprightBraking(b.rate_at_upright, imp.m_upper, imp.I_upperB, r_u, g);
    b.deceleration = plan.deceleration;
    b.duration = plan.duration;
    b.angle_past_upright = plan.angle_past_upright;
    b.torque = imp.I_upperB * b.deceleration;
    for (;; ++j) {
      const double tau = j * dt - b.start_time;
      if (tau > b.duration) break;
      const double th = b.rate_at_upright * tau + 0.5 * b.deceleration * tau * tau;
      const double thd = b.rate_at_upright + b.deceleration * tau;
      w.samples.push_back(upperBodyPose(th, thd, b.deceleration, j * dt, MotionPhase::pendulum));
    }
    theta_end = -b.angle_past_upright;
    t_end = b.start_time + b.duration;
    w.outcome = LiftOutcome::braked_after_upright;
  } else {
    // Turned back: it can be held there if its CoM is over the foot.
    theta_end = w.pendulum.extreme_angle;
    t_end = t_imp + w.pendulum.event_time;
    const double x_com = r_u * std::sin(theta_end);
    w.outcome = x_com > s.robot.toe                  ? LiftOutcome::fell_back
                : theta_end <= kReachedFraction * theta0 ? LiftOutcome::reached_upright
                                                         : LiftOutcome::held_short_of_upright;
  }
  w.final_angle = theta_end;

  // --- Hold ------------------------------------------------------------------------------------
  if (w.outcome != LiftOutcome::fell_back) {
    for (;; ++j) {
      const double t = j * dt;
      if (t < t_end) continue;
      if (t > t_end + kHoldDuration) break;
      w.samples.push_back(upperBodyPose(theta_end, 0, 0, t, MotionPhase::hold));
    }
  }
}

}  // namespace

StaticLift simulateStaticLift(const Scenario& s, DesignMode mode, double dt, double duration) {
  if (!s.has_articulated)
    throw InputError("simulate: the scenario has no articulated robot: add the [legs], [torso] and [arms] sections (see data/hrp2_box.toml)");
  checkSampleSpacing(dt, duration + kHoldDuration);
  const Design d = calcDesign(s, mode);
  const double g = s.world.gravity, W = s.object.mass * g;
  const PointMotion C_rest{d.C, Vec2(0, 0), Vec2(0, 0)};
  TorsoMotion t0 = preliminaryTorso(d, 0);
  t0.D.v = t0.D.a = Vec2(0, 0);
  t0.lean_dot = t0.lean_ddot = 0;
  const ArticulatedState k = solveOrThrow(s, t0, C_rest, "static", 0);
  const ArticulatedModel model(s, k);
  SimTK::State st = model.makeState(ImpactConstraints::none);
  const Loads L = calcLoads(s, model, st, k, C_rest, 0, 0, 0);

  StaticLift out{};
  out.zmp_final = calcZmpX(L.all, g);
  // Start where the robot stands best: the vertical hand force that puts the foot's CoP on B.
  out.start_hand_force = -L.robot.M_rob / d.C.x();
  auto footCop = [&](double f_z) { return (L.robot.M_rob + d.C.x() * f_z) / (L.robot.F_rob.y() + f_z); };
  // The CoP is monotonic in f_z along the ramp; where does it pass the toe? (M + C_x f)/(F_z + f) = toe.
  const double f_star = (s.robot.toe * L.robot.F_rob.y() - L.robot.M_rob) / (d.C.x() - s.robot.toe);
  out.zmp_left_foot = f_star < W && footCop(W) > s.robot.toe;
  const double ramp = std::max((f_star - out.start_hand_force) / (W - out.start_hand_force), 0.0);
  out.leave_time = out.zmp_left_foot ? ramp * duration : kNaN;
  out.leave_hand_force = out.zmp_left_foot ? f_star : kNaN;
  for (std::size_t i = 0;; ++i) {
    const double t = i * dt;
    if (t > duration + kHoldDuration) break;
    const double f_z = out.start_hand_force + std::min(t / duration, 1.0) * (W - out.start_hand_force);
    // The foot carries the robot's weight plus the hand's reaction; the floor cannot pull it.
    if (!(L.robot.F_rob.y() + f_z > 0)) {
      out.left_floor = true;
      out.left_floor_time = t;
      break;
    }
    MotionSample m{};
    m.t = t;
    m.phase = MotionPhase::static_lift;
    fillPose(m, k, C_rest);
    m.f_hand = Vec2(0, f_z);
    m.f_foot = L.robot.F_rob + m.f_hand;
    m.foot_cop_x = footCop(f_z);
    m.zmp_x = out.zmp_final;
    m.margins = calcConstraintMargins(s, m.f_hand, 0, m.f_foot);
    if (f_z >= W) m.margins.m15 = m.margins.m16 = m.margins.m17 = m.margins.m18 = kNaN;
    m.support_feasible = m.foot_cop_x >= s.robot.heel && m.foot_cop_x <= s.robot.toe;
    out.samples.push_back(m);
  }
  return out;
}

}  // namespace dynlift
