#include "solver/forward/forward_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <Simbody.h>

#include "solver/forward/stdout_silencer.h"
#include "solver/forward/tracking_controller.h"
#include "solver/motion/whole_motion.h"

namespace dynlift {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A contact point this close to the floor takes part in the rigid impact and force recovery:
// ten times the stepper's proximity band, so that a contact the stepper held in any step of a
// sample spacing is included (its position projection keeps resting contacts within ~1e-9 m).
constexpr double kContactTol = 10 * kRigidProximity;

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// SemiExplicitEulerTimeStepper's PGS solver at kRigidPgsTol, counting the solves that stop at
// the iteration limit before reaching it. Its rolling-to-sliding speed is the stepper's default
// rule, twice the constraint tolerance.
//
// Simbody's PGS asserts (aborts the process, Simbody built without NDEBUG) when a friction bound
// μ·|π_N| is not >= 0, which a NaN anywhere in its problem makes it: a non-finite applied force
// turns the rows' right-hand side NaN, the first row update makes π NaN, and the bound after it
// fails. The problem is checked before the solve, and a bad one stops the run (NumericalError).
class CountingPgs : public SimTK::PGSImpulseSolver {
 public:
  CountingPgs() : SimTK::PGSImpulseSolver(2 * kRigidProximity) {
    setConvergenceTol(kRigidPgsTol);
    setMaxIterations(kRigidPgsIterations);
  }
  bool solve(int phase, const SimTK::Array_<SimTK::MultiplierIndex>& participating, const SimTK::Matrix& A,
             const SimTK::Vector& D, const SimTK::Array_<SimTK::MultiplierIndex>& expanding, SimTK::Vector& piExpand,
             SimTK::Vector& verrStart, SimTK::Vector& verrApplied, SimTK::Vector& pi, SimTK::Array_<UncondRT>& unconditional,
             SimTK::Array_<UniContactRT>& uniContact, SimTK::Array_<UniSpeedRT>& uniSpeed, SimTK::Array_<BoundedRT>& bounded,
             SimTK::Array_<ConstraintLtdFrictionRT>& consLtdFriction,
             SimTK::Array_<StateLtdFrictionRT>& stateLtdFriction) const override {
    checkImpulseProblem(A, D, piExpand, verrStart, verrApplied, uniContact, stateLtdFriction);
    const bool converged =
        SimTK::PGSImpulseSolver::solve(phase, participating, A, D, expanding, piExpand, verrStart, verrApplied, pi, unconditional,
                                       uniContact, uniSpeed, bounded, consLtdFriction, stateLtdFriction);
    if (!converged) ++failures;
    return converged;
  }
  mutable int failures = 0;
  double t_step = 0;  // the time the step in progress ends [s], for the error line

 private:
  static bool finite(const SimTK::Vector& v) {
    for (int i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  }
  void checkImpulseProblem(const SimTK::Matrix& A, const SimTK::Vector& D, const SimTK::Vector& piExpand,
                           const SimTK::Vector& verrStart, const SimTK::Vector& verrApplied,
                           const SimTK::Array_<UniContactRT>& uniContact,
                           const SimTK::Array_<StateLtdFrictionRT>& stateLtdFriction) const {
    const char* bad = nullptr;
    for (int i = 0; i < A.nrow() && !bad; ++i)
      for (int j = 0; j < A.ncol() && !bad; ++j)
        if (!std::isfinite(A(i, j))) bad = "the contact mass matrix";
    if (!bad && !finite(verrStart)) bad = "the contact velocities";
    if (!bad && !finite(verrApplied)) bad = "the applied forces' velocity change (a joint torque or force)";
    if (!bad && !(finite(D) && finite(piExpand))) bad = "the impulse solver's regularization";
    for (const UniContactRT& rt : uniContact)
      if (!bad && !(rt.m_effMu >= 0 && std::isfinite(rt.m_effMu))) bad = "a contact's friction coefficient (its slip speed)";
    for (const StateLtdFrictionRT& rt : stateLtdFriction)
      if (!bad && !(rt.m_effMu >= 0 && std::isfinite(rt.m_effMu) && std::isfinite(rt.m_knownN))) bad = "a friction bound";
    if (bad)
      throw NumericalError(std::string("rigid forward simulation: ") + bad + " is not finite in the step to t = " +
                           fmt(t_step) + " s: the run diverged before the contact impulse solve");
  }
};
// Beyond this the robot has left the floor or fallen: the run stops (and is classified).
constexpr double kRunaway = 0.3;
// Before t = 0 the controller holds the initial pose while the contacts take up the load (the
// state starts with the contacts touching, unloaded); the samples begin at t = 0.
constexpr double kSettle = 0.2;
// A compliant stepTo returns after this many internal steps so that the limits are checked
// within a sample too: a stiff step can take ~10 ms, an ordinary 1 ms sample takes fewer.
constexpr int kInternalStepLimit = 200;

// A library message on one line (Simbody's exceptions span several).
std::string oneLine(const std::string& m) {
  std::string out;
  for (char c : m) {
    if (c == '\n') {
      if (!out.empty() && out.back() != ' ') out += ' ';
      continue;
    }
    out += c;
  }
  return out;
}

std::array<double, kNumActuated> actuated(const std::array<double, 6>& x) { return {x[0], x[1], x[2], x[3], x[4]}; }

double pressureCentre(const std::array<ContactForce2, kNumContacts>& f, const std::array<double, kNumContacts>& x, int n) {
  double N = 0, M = 0;
  for (int i = 0; i < n; ++i) N += f[i].normal, M += f[i].normal * x[i];
  return N > 1e-9 ? M / N : kNaN;
}

}  // namespace

const char* toString(ForwardPhase p) { return p == ForwardPhase::after_impact ? "after_impact" : "preliminary"; }

std::vector<std::string> classifyForward(const ForwardResult& r) {
  using T = OutcomeThresholds;
  std::vector<std::string> out;
  const bool fwd = r.foot_theta_min < -T::kTumble || r.system_com_x > r.toe;
  const bool back = r.foot_theta_max > T::kTumble || r.system_com_x < r.heel;
  const bool fell_back = r.upper_com_x > r.toe || r.upper_com_x < r.heel;
  const bool risen = r.box_rise >= T::kLiftedFraction * r.plan_box_rise && r.box_final_height > T::kClear;
  const bool upright = std::abs(r.final_angle - r.plan_final_angle) <= T::kUpright;
  if (risen && r.at_rest && upright && !fwd && !back && !fell_back) out.push_back("followed_plan");
  if (r.foot_lift_max > T::kHop) out.push_back("foot_hopped");
  if (r.foot_slip_max > T::kSlip) out.push_back("foot_slipped");
  if (fwd) out.push_back("tumbled_forward");
  if (back) out.push_back("tumbled_backward");
  if (r.box_slide_max > T::kBoxSlide) out.push_back("box_slid");
  if (r.box_corner_lift_max > T::kBoxTip) out.push_back("box_tipped");
  if (fell_back) out.push_back("fell_back");
  if (r.max_tracking_error > T::kTracking) out.push_back("tracking_failed");
  return out;
}

ForwardResult simulateForward(const Scenario& s, DesignMode mode, const ForwardOptions& o) {
  return simulateForward(s, s, mode, o);
}

ForwardResult simulateForward(const Scenario& s_in, const Scenario& world_in, DesignMode mode, const ForwardOptions& o) {
  if (!s_in.has_articulated || !world_in.has_articulated)
    throw InputError("simulate: the scenario has no articulated robot: add the [legs], [torso] and [arms] sections (see data/hrp2_box.toml)");
  // The plan checks dt against its duration (checkSampleSpacing); the contact phases ask for 10 ms at most.
  if (!(o.dt > 0 && o.dt <= 0.01))
    throw InputError("sample spacing dt = " + fmt(o.dt) + " s: must be in (0, 0.01] s for the forward simulation",
                     "sample spacing dt");
  if (o.contact == ContactModel::rigid && !(o.rigid_step > 0))
    throw InputError("rigid time step = " + fmt(o.rigid_step) + " s: must be positive", "rigid time step");
  if (o.contact == ContactModel::rigid && !(o.rigid_held_step >= o.rigid_step))
    throw InputError("rigid held time step = " + fmt(o.rigid_held_step) + " s: must be at least the free-foot step " +
                         fmt(o.rigid_step) + " s",
                     "rigid held time step");
  if (o.contact == ContactModel::rigid && !(o.rigid_box_step >= o.rigid_step))
    throw InputError("rigid box-down time step = " + fmt(o.rigid_box_step) + " s: must be at least the free-foot step " +
                         fmt(o.rigid_step) + " s",
                     "rigid box-down time step");
  // One plan: the robot runs exactly `simulate`'s, designed with the scenario's box (the paper's
  // point mass when object.inertia is 0). The forward box turns in the hand before the impact, so
  // the world's box, and the controller's model of it, need an inertia (forward_model.h).
  const Scenario& s = s_in;
  const WholeMotion w = simulateWholeMotion(s, mode, o.dt);
  const JointPlan plan(w, w.design.C.x(), s.control.foot_cop_target);
  // The robot's model is the nominal one; only its servo gains are the world's.
  Scenario believed = s;
  believed.object.inertia = forwardBoxInertia(s_in);
  believed.control = world_in.control;
  const TrackingController ctl(believed, plan);
  Scenario world = world_in;
  world.object.inertia = forwardBoxInertia(world_in);
  const ForwardModel model(world, {o.contact, true, true});
  const SimTK::MultibodySystem& sys = model.system();

  ForwardResult r;
  r.contact = o.contact;
  r.mode = mode;
  r.dt = o.dt;
  r.box_inertia = world.object.inertia;
  r.t_impact = plan.impactTime();
  if (!(std::abs(o.lock_time_offset) < 0.25 * s.preliminary.finish_time))
    throw InputError("lock time offset = " + fmt(o.lock_time_offset) + " s: must be below t_f/4 = " +
                         fmt(0.25 * s.preliminary.finish_time) + " s in magnitude",
                     "lock time offset");
  if (!(o.compute_limit >= 0) || !std::isfinite(o.compute_limit))
    throw InputError("compute limit = " + fmt(o.compute_limit) + " s: must be finite and >= 0 (0: none)", "compute limit");
  if (o.max_steps < 0) throw InputError("step limit = " + std::to_string(o.max_steps) + ": must be >= 0 (0: none)", "step limit");
  const double t_lock = r.t_impact + o.lock_time_offset;
  r.plan_final_angle = w.final_angle;
  r.plan_foot_impulse_x = w.impact.plan_impulse.x();
  r.plan_foot_impulse_z = w.impact.plan_impulse.y();
  r.plan_outcome = toString(w.outcome);
  r.plan_box_rise = w.samples.back().object.y() - w.samples.front().object.y();
  r.plan_phi_A = w.impact_reached ? std::atan2(w.impact.A_upper.x(), w.impact.A_upper.y()) : 0;
  r.design_box_rise = w.design.z_lift - w.design.C.y();
  r.heel = world.robot.heel;
  r.toe = world.robot.toe;

  const JointReference r0 = plan.at(0);
  SimTK::State init = model.makeState(r0.q, r0.qd);
  init.updTime() = -kSettle;
  const auto started = std::chrono::steady_clock::now();
  std::vector<double> ticks;
  const double t_end = std::min(plan.endTime() + o.hold, o.t_stop);
  const long k0 = -static_cast<long>(std::llround(kSettle / o.dt));
  for (long k = k0 + 1; k * o.dt <= t_end + 1e-12; ++k) {
    const double t = k * o.dt;
    if (ticks.empty() ? t_lock < t : (ticks.back() < t_lock && t_lock < t)) ticks.push_back(t_lock);
    ticks.push_back(t);
  }

  const bool rigid = o.contact == ContactModel::rigid;
  std::unique_ptr<SimTK::Integrator> integ;
  std::unique_ptr<SimTK::SemiExplicitEulerTimeStepper> stepper;
  CountingPgs* pgs = nullptr;
  // The rigid stepper prints ~300 DBG lines per step on stdout (Simbody built without NDEBUG);
  // CPODES writes its warnings and errors to stderr. A failure reaches the caller as an exception.
  std::unique_ptr<StdoutSilencer> quiet;
  std::unique_ptr<StderrSilencer> quiet_stderr = std::make_unique<StderrSilencer>();
  if (rigid) {
    quiet = std::make_unique<StdoutSilencer>();
    stepper = std::make_unique<SimTK::SemiExplicitEulerTimeStepper>(sys);
    stepper->setImpulseSolverType(SimTK::SemiExplicitEulerTimeStepper::PGS);
    stepper->setRestitutionModel(SimTK::SemiExplicitEulerTimeStepper::NoRestitution);
    stepper->setConstraintTolerance(kRigidProximity);
    auto* solver = new CountingPgs;
    pgs = solver;
    stepper->setImpulseSolver(solver);  // the stepper owns it
    stepper->initialize(init);
    r.rigid_step_bound = model.calcFreeFootStepBound(init, world.control.kd);
  } else {
    // Implicit BDF: the Stribeck friction's sticking slope μN/v_t and the stiff arm lock make
    // the system stiff; an explicit method's stability, not its accuracy, would set the step.
    integ = std::make_unique<SimTK::CPodesIntegrator>(sys, SimTK::CPodes::BDF);
    integ->setAccuracy(world.contact.accuracy);
    integ->setAllowInterpolation(false);
    // A stepTo returns after this many internal steps (ReachedStepLimit) so that the run's step
    // and time limits are checked between them; the loop below steps on.
    integ->setInternalStepLimit(kInternalStepLimit);
    integ->initialize(init);
  }
  if (o.controller)
    model.setJointLaw([&ctl](double time, const std::array<double, kNumActuated>& q, const std::array<double, kNumActuated>& u) {
      const std::array<double, kNumActuated> tau = ctl.calcTorques(time, q, u);
      // A NaN torque would reach the integrator (or the rigid stepper's impulse solve) as a NaN
      // state: it is the run's failure, named here.
      for (double x : tau)
        if (!std::isfinite(x))
          throw NumericalError("forward simulation: the controller's joint torque is not finite at t = " + fmt(time) + " s");
      return tau;
    });
  auto current = [&]() -> SimTK::State& { return rigid ? stepper->updState() : integ->updAdvancedState(); };

  auto record = [&](const SimTK::State& st, ForwardPhase phase, const std::array<ContactForce2, kNumContacts>& f) {
    sys.realize(st, SimTK::Stage::Velocity);
    ForwardSample m;
    m.t = st.getTime();
    m.phase = phase;
    m.q = model.getJointQ(st);
    m.u = model.getJointU(st);
    m.tau = o.controller ? ctl.calcTorques(m.t, actuated(m.q), actuated(m.u)) : std::array<double, kNumActuated>{};
    m.foot = model.getFootPose(st);
    m.box = model.getBoxPose(st);
    m.contact = f;
    m.height = model.calcContactHeights(st);
    const auto x = model.calcContactX(st);
    m.zmp_x = pressureCentre(f, x, kNumContacts);
    m.foot_zmp_x = pressureCentre(f, x, 2);
    const JointReference ref = plan.at(m.t);
    m.tracking_error = 0;
    for (int i = 0; i < kNumActuated; ++i) m.tracking_error = std::max(m.tracking_error, std::abs(ref.q[i] - m.q[i]));
    m.energy = model.calcEnergy(st);
    r.samples.push_back(m);
  };
  auto compliantForces = [&](const SimTK::State& st) {
    sys.realize(st, SimTK::Stage::Dynamics);
    return model.getCompliantForces(st);
  };

  // Rigid: the held step is taken only while the controller's fixed-foot model is the robot's,
  // that is while heel and toe are both down, pressed (N > 0) and sticking (slower than the
  // stepper's rolling-to-sliding speed), and only after that, with no contact of foot or box
  // changing state, has lasted kRigidHeldDwell; while a box corner is down it is the box-down
  // step; the free-foot step everywhere else.
  std::array<bool, kNumContacts> was_down{};
  double held_for = 0;  // how long the foot has held and no contact changed state [s]
  auto updateHeld = [&](const SimTK::State& st, const std::array<ContactForce2, kNumContacts>& f, double h) {
    sys.realize(st, SimTK::Stage::Velocity);
    const auto height = model.calcContactHeights(st);
    const auto v = model.calcContactVelocities(st);
    const double v_stick = stepper->getDefaultFrictionTransitionVelocityInUse();
    std::array<bool, kNumContacts> down;
    for (int c = 0; c < kNumContacts; ++c) down[c] = height[c] <= kContactTol;
    bool held = down == was_down;
    for (int c : {kHeel, kToe}) held = held && down[c] && f[c].normal > 0 && v[c].norm() < v_stick;
    held_for = held ? held_for + h : 0;
    was_down = down;
  };

  if (rigid) {  // the run starts standing: the foot flat on the floor, at rest, held
    sys.realize(init, SimTK::Stage::Position);
    const auto height = model.calcContactHeights(init);
    for (int c = 0; c < kNumContacts; ++c) was_down[c] = height[c] <= kContactTol;
    held_for = kRigidHeldDwell;
  }

  // On the floor the contacts carry the foot; off it, a free-foot step beyond the bound makes
  // the once-per-step torque diverge (within a sample spacing for the light limbs' foot), and
  // what followed would be the stepper's, not the robot's.
  auto checkStepBound = [&](double time, const std::array<double, kNumContacts>& height) {
    if (o.rigid_step > r.rigid_step_bound && height[kHeel] > kContactTol && height[kToe] > kContactTol)
      throw NumericalError("rigid forward simulation: the foot left the floor at t = " + fmt(time) + " s, and the step " +
                           fmt(o.rigid_step) + " s exceeds 2 / (control.kd mu_max) = " + fmt(r.rigid_step_bound) +
                           " s, above which the torque evaluated once per step diverges through the free foot: use the "
                           "compliant contact");
  };

  // The run's cost is bounded in wall-clock time and in steps, whatever the scenario asks. A
  // compliant step that CPODES rejects (error test or Newton failure) costs as much as one it
  // keeps: at contact.transition_velocity = 1e-12 a third of them are rejected.
  auto attempted = [&]() -> long {
    return static_cast<long>(integ->getNumStepsTaken()) + integ->getNumErrorTestFailures() + integ->getNumConvergenceTestFailures();
  };
  auto checkLimits = [&](double time, long steps) {
    if (o.compute_limit > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > o.compute_limit)
      throw NumericalError("forward simulation: stopped at t = " + fmt(time) + " s simulated, past the limit of " +
                           fmt(o.compute_limit) + " s of computation per run (contact.accuracy, contact.transition_velocity, " +
                           "control.kp, control.kd and preliminary.finish_time set its cost)");
    if (o.max_steps > 0 && steps > o.max_steps)
      throw NumericalError("forward simulation: stopped at t = " + fmt(time) + " s simulated, past the limit of " +
                           std::to_string(o.max_steps) + " integrator steps (attempted) per run (contact.accuracy, " +
                           "contact.transition_velocity, control.kp and control.kd set the step)");
  };

  bool locked = false;
  double t = -kSettle;
  for (const double tn : ticks) {
    SimTK::State& st = current();
    if (!locked && t >= t_lock) {
      model.engageLock(st);
      if (!rigid) integ->reinitialize(SimTK::Stage::Instance, false);
      if (rigid) {
        const ForwardModel::LockImpact imp =
            model.applyUnilateralLockImpact(st, kContactTol, stepper->getDefaultFrictionTransitionVelocityInUse());
        if (!imp.solver_converged)
          throw NumericalError("rigid forward simulation: the lock impact's PGS solve did not converge (residual " +
                               fmt(imp.residual) + " m/s)");
        r.impact_impulse = imp.impulse;
        r.impact_friction_cone_holds = imp.friction_cone_holds;
        r.impact_residual = imp.residual;
        r.rigid_step_bound = std::min(r.rigid_step_bound, model.calcFreeFootStepBound(st, world.control.kd));
      }
      locked = true;
      held_for = 0;  // the lock is an event of its own: the dwell restarts
    }
    // The controller is continuous (model.setJointLaw): a held torque on the floating foot's
    // rocking mode, whose inertia is tiny against the fixed-base model's, is unstable.
    std::array<ContactForce2, kNumContacts> f{};
    if (rigid) {
      const ForwardModel::RigidStepStart s0 = model.calcRigidStepStart(st, kContactTol);
      const bool held = held_for >= kRigidHeldDwell - 1e-12;
      const double h = !held ? o.rigid_step : was_down[kBoxNear] || was_down[kBoxFar] ? o.rigid_box_step : o.rigid_held_step;
      const int n = std::max(1, static_cast<int>(std::ceil((tn - t) / h - 1e-9)));
      for (int j = 1; j <= n; ++j) {
        pgs->t_step = t + (tn - t) * j / n;
        stepper->stepTo(pgs->t_step);
        if (!held && o.rigid_step > r.rigid_step_bound) {  // every step: the divergence is that fast
          const SimTK::State& sj = stepper->getState();
          sys.realize(sj, SimTK::Stage::Position);
          checkStepBound(sj.getTime(), model.calcContactHeights(sj));
        }
      }
      r.steps += n;
      if (held) r.held_steps += n;
      f = model.calcRigidForces(s0, stepper->getState().getU(), tn - t);
      updateHeld(stepper->getState(), f, tn - t);
    } else {
      // After a reinitialize the first call only reports the start of a continuous interval.
      while (integ->getAdvancedTime() < tn) {
        SimTK::Integrator::SuccessfulStepStatus status;
        try {
          status = integ->stepTo(tn);
        } catch (const NumericalError&) {
          throw;
        } catch (const std::exception& e) {
          throw NumericalError("forward simulation: the compliant integrator (CPODES) failed at t = " +
                               fmt(integ->getAdvancedTime()) + " s with contact.accuracy = " + fmt(world.contact.accuracy) +
                               ": " + oneLine(e.what()));
        }
        if (status == SimTK::Integrator::EndOfSimulation)
          throw NumericalError("forward simulation: the integrator stopped at t = " + fmt(integ->getAdvancedTime()) + " s");
        checkLimits(integ->getAdvancedTime(), attempted());
      }
      f = compliantForces(integ->getState());
    }
    t = tn;
    checkLimits(t, rigid ? r.steps : attempted());
    if (t < -1e-12) continue;
    record(current(), locked ? ForwardPhase::after_impact : ForwardPhase::preliminary, f);
    const ForwardSample& m = r.samples.back();
    if (rigid) checkStepBound(m.t, m.height);
    if (!std::isfinite(m.foot[1]) || std::abs(m.foot[1]) > kRunaway || std::abs(m.foot[0]) > kRunaway) break;
  }
  if (!rigid) r.steps = integ->getNumStepsTaken();
  quiet.reset();
  quiet_stderr.reset();
  r.t_end = t;
  r.step = rigid ? (t + kSettle) / r.steps : (r.steps > 0 ? t / r.steps : 0);
  if (rigid) r.impulse_solver_failures = pgs->failures;

  // --- Measures --------------------------------------------------------------------------------
  const ForwardSample& first = r.samples.front();
  r.energy_start = first.energy;
  r.energy_end = r.samples.back().energy;
  r.zmp_min = r.foot_zmp_min = std::numeric_limits<double>::infinity();
  r.zmp_max = r.foot_zmp_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    if (r.samples[i].contact[kHeel].normal <= 0 && r.samples[i].contact[kToe].normal <= 0)
      r.foot_airborne_time += r.samples[i].t - r.samples[i - 1].t;
  for (const ForwardSample& m : r.samples) {
    r.heel_lift_max = std::max(r.heel_lift_max, m.height[kHeel]);
    r.toe_lift_max = std::max(r.toe_lift_max, m.height[kToe]);
    r.foot_slip_max = std::max(r.foot_slip_max, std::abs(m.foot[0] - first.foot[0]));
    r.foot_rotation_max = std::max(r.foot_rotation_max, std::abs(m.foot[2]));
    if (m.t < r.t_impact) {
      r.box_slide_max = std::max(r.box_slide_max, std::abs(m.box[0] - first.box[0]));
      r.box_corner_lift_max = std::max({r.box_corner_lift_max, m.height[kBoxNear], m.height[kBoxFar]});
    }
    r.foot_theta_min = std::min(r.foot_theta_min, m.foot[2]);
    r.foot_theta_max = std::max(r.foot_theta_max, m.foot[2]);
    if (r.box_liftoff_time < 0 && std::min(m.height[kBoxNear], m.height[kBoxFar]) > OutcomeThresholds::kClear)
      r.box_liftoff_time = m.t;
    r.max_tracking_error = std::max(r.max_tracking_error, m.tracking_error);
    for (double x : m.tau) r.max_torque = std::max(r.max_torque, std::abs(x));
    if (std::isfinite(m.zmp_x)) r.zmp_min = std::min(r.zmp_min, m.zmp_x), r.zmp_max = std::max(r.zmp_max, m.zmp_x);
    if (std::isfinite(m.foot_zmp_x))
      r.foot_zmp_min = std::min(r.foot_zmp_min, m.foot_zmp_x), r.foot_zmp_max = std::max(r.foot_zmp_max, m.foot_zmp_x);
  }
  r.foot_lift_max = std::max(r.heel_lift_max, r.toe_lift_max);
  const SimTK::State& last = current();
  sys.realize(last, SimTK::Stage::Velocity);
  const ForwardSample& end = r.samples.back();
  r.box_final_height = std::min(end.height[kBoxNear], end.height[kBoxFar]);
  r.box_rise = end.box[1] - first.box[1];
  const Vec2 A = model.calcUpperBodyCoM(last);
  r.final_angle = std::atan2(A.x() - end.foot[0], A.y() - end.foot[1]);
  // Ahead of the foot frame's origin along the floor (the foot turns little before it tumbles).
  r.upper_com_x = A.x() - end.foot[0];
  r.system_com_x = model.calcSystemCoM(last).x() - end.foot[0];
  double u_max = 0;
  for (int i = 0; i < last.getNU(); ++i) u_max = std::max(u_max, std::abs(last.getU()[i]));
  r.at_rest = u_max < OutcomeThresholds::kRestRate;
  if (!rigid) {  // the compliant impact: the floor's impulse over the lock's first 50 ms
    for (std::size_t i = 1; i < r.samples.size(); ++i) {
      const ForwardSample& m = r.samples[i];
      if (m.t <= r.t_impact || m.t > r.t_impact + 0.05) continue;
      const double h = m.t - r.samples[i - 1].t;
      for (int c = 0; c < kNumContacts; ++c) {
        r.impact_impulse[c].normal += h * m.contact[c].normal;
        r.impact_impulse[c].friction += h * m.contact[c].friction;
      }
    }
  }
  r.outcomes = classifyForward(r);
  r.verdict = calcLiftVerdict(calcLiftEvidence(r));
  return r;
}

LiftEvidence calcLiftEvidence(const ForwardResult& r) {
  LiftEvidence e;
  // No impulse or force is prescribed: the foot's own motion says whether it hopped or slid.
  e.foot_lift = r.foot_lift_max;
  e.foot_airborne_time = r.foot_airborne_time;
  e.foot_slip = r.foot_slip_max;
  e.foot_rotation = std::max(-r.foot_theta_min, r.foot_theta_max);
  e.com_beyond_foot = r.system_com_x > r.toe || r.system_com_x < r.heel;
  e.fell_back = r.upper_com_x > r.toe || r.upper_com_x < r.heel;
  // The contacts' centre of pressure lies between them by construction: the ZMP leaving the
  // support shows as a hop or a tumble, which are checked.
  e.zmp_inside_support = true;
  e.box_slide = r.box_slide_max;
  e.box_corner_lift = r.box_corner_lift_max;
  e.tracking_error = r.max_tracking_error;
  e.phi_A = r.plan_phi_A;
  e.final_angle = r.final_angle;
  e.box_rise = r.box_rise;
  e.design_rise = r.design_box_rise;
  return e;
}

}  // namespace dynlift
