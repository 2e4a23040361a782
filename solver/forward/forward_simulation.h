#pragma once
/// @file
/// The whole lift in forward dynamics (paper §III–IV): the robot of forward_model.h, driven by
/// the tracking controller from t = 0 through the plan of simulateWholeMotion and a hold, with
/// the arm lock at t_f/2. Nothing is prescribed: the foot may lift, slide or turn, the box may
/// slide, tip or fall. Measures and outcome classes in forward_result.h.
///
/// Time: the controller is continuous (its torque is evaluated at every force evaluation of the
/// integrator: a zero-order hold on the light floating foot's rocking mode was unstable); a
/// sample is taken every dt and the impact time t_f/2 is a tick of its own.
/// - compliant: CPODES' implicit BDF (Simbody's CPodesIntegrator) with relative accuracy
///   contact.accuracy, stopping at every tick (no interpolation). The system is stiff (the
///   Stribeck friction's sticking slope μN/v_t, the arm lock): an explicit Runge–Kutta–Merson
///   gives the same lift in about ten times the steps;
/// - rigid: SemiExplicitEulerTimeStepper (PGS, restitution 0, contacts proximal within
///   kRigidProximity) at one of two steps. The step is set by the controller, not by the
///   contacts: the stepper evaluates the torque once per step. While the foot is free (a contact
///   of heel or toe released or sliding) the loop through the light foot diverges at 4e-5 s
///   (measured: the paper design hops and tumbles at 1e-3, 1e-4 and 4e-5 s, is lifted at 2e-5 s
///   and 1e-5 s); ForwardModel::calcFreeFootStepBound() gives that bound, 2.5e-5 s for
///   data/hrp2_box.toml and 2e-9 s for the light limbs' 0.28 g foot, and rigid_step must stay
///   below it: a run whose foot leaves the floor with rigid_step above the bound stops
///   (NumericalError). While heel and toe are both pressed and sticking, the controller's
///   fixed-foot model is the robot's and one explicit step is stable below about 2 / k_d
///   (33 ms at k_d = 60 /s): there the stepper takes rigid_held_step (1 ms, one sample spacing),
///   or rigid_box_step (0.5 ms) while the box also rests on the floor: the box's creep before
///   the impact is first order in that step (measured 0.29 / 0.16 / 0.08 / 0.04 mm at 1, 0.5,
///   0.25, 0.125 ms; 6.5 µm at 20 µs), and 0.5 ms keeps step halving within a tenth of its
///   1 mm threshold. It returns to a held step only after the foot has held, and no contact
///   changed state, for kRigidHeldDwell; the lock restarts that wait. Halving every step moves
///   the default design's foot lift and slip by < 10 µm (tests).

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/forward/forward_result.h"

namespace dynlift {

/// The rigid stepper's proximity band (its constraint tolerance) [m]: a contact point at most
/// this high takes part in the step. The stepper enforces a proximal contact at velocity level,
/// so a point that enters the band hovers up to this high; its default, 1e-3 m, held the paper
/// design's foot 0.3 mm above the floor for the whole hold.
constexpr double kRigidProximity = 1e-6;
/// The rigid stepper's PGS convergence: the RMS velocity error of the enforced contact rows
/// [m/s]. Its default, 1e-6 m/s, let the light-limbed robot's toe creep out of the proximity
/// band before its impact (0.9 µm in 0.35 s) and lose its support; at 1e-9 m/s a 3 s run
/// drifts by nanometres.
constexpr double kRigidPgsTol = 1e-9;
/// PGS sweeps per solve allowed to the rigid stepper (ForwardResult::impulse_solver_failures
/// counts the solves that stop here).
constexpr int kRigidPgsIterations = 1000;
/// How long the heel and the toe must have held, and every contact kept its state, before the
/// rigid stepper takes its held step again [s]: a contact that just landed or stopped sliding
/// may bounce or slip once more, and the free-foot step must see that through; the lock impact
/// (every joint's rate jumps, the box leaves the floor) restarts the wait.
constexpr double kRigidHeldDwell = 0.01;

/// The wall-clock limit of one forward run on the command line (`simulate --forward`, `report`)
/// [s]: some 15 times the slowest rigid run of data/hrp2_box.toml measured (18 s). The library's
/// default is none: a time limit makes a result depend on the machine.
constexpr double kForwardComputeLimit = 300;
/// ForwardOptions::max_steps by default.
constexpr long kForwardMaxSteps = 200000;

/// How simulateForward() runs the lift.
struct ForwardOptions {
  ContactModel contact = ContactModel::compliant;  ///< floor contact and arm lock model
  double dt = 1e-3;       ///< sample spacing [s]
  double rigid_step = 2e-5; ///< rigid: the free-foot step [s], below ForwardResult::rigid_step_bound; a sample spacing takes ⌈dt / rigid_step⌉ equal steps
  double rigid_held_step = 1e-3; ///< rigid: the held step [s], taken while heel and toe stick and the box is off the floor (see simulateForward()); a sample spacing takes ⌈dt / rigid_held_step⌉ equal steps
  double rigid_box_step = 5e-4;  ///< rigid: the held step while a box corner is also on the floor [s]
  double hold = 1.0;      ///< hold after the plan ends [s]
  bool controller = true; ///< false: zero torques (passive tests)
  double t_stop = 1e9;    ///< stop the run here if it comes before the end of the hold [s] (shortened runs)
  /// The world's arm lock engages this long after the plan's t_f/2 [s] (negative: before): an
  /// error of the impact instant, which the controller does not know of.
  double lock_time_offset = 0;
  /// Wall-clock time the run may take [s] (0: no limit): past it the run stops with a
  /// NumericalError, checked after every sample and (compliant) every 200 internal steps of
  /// the integrator, so that one crawling sample cannot hold it. A server's per-request limit
  /// and the command line's kForwardComputeLimit; the cost a scenario sets (contact.accuracy,
  /// contact.transition_velocity, the control gains, the length of the plan) is otherwise
  /// bounded only by max_steps.
  double compute_limit = 0;
  /// Steps the run may take (0: no limit): the rigid stepper's, or the compliant integrator's
  /// attempted ones (kept or rejected); past it the run stops with a NumericalError. The default
  /// is 13 times the compliant run of data/hrp2_box.toml (15,700 steps) and 36 times its rigid
  /// run (5,500); a machine-independent bound, unlike compute_limit.
  long max_steps = kForwardMaxSteps;
};

/// Runs the lift forward from t = 0 (after a settling of the contacts) to the end of the hold.
/// @param s the scenario; it must have the articulated robot.
/// @param mode the design mode of the plan (simulateWholeMotion).
/// @param options contact model, sample spacing, hold and stop time.
/// @return the samples, the measures and the outcome classes.
/// @throws InputError as simulateWholeMotion, when the scenario has no [legs], [torso] and
///         [arms], for dt outside (0, 0.01] s, or (rigid) for a rigid_step that is not positive
///         or a rigid_held_step or rigid_box_step below it.
/// @throws NumericalError (rigid) when the foot leaves the floor while rigid_step exceeds
///         ForwardResult::rigid_step_bound, when the lock impact's PGS solve does not converge,
///         or (either model) when the run takes longer than options.compute_limit or more
///         than options.max_steps steps, or the compliant integrator fails.
/// @throws std::runtime_error when the compliant integrator stops before the end.
ForwardResult simulateForward(const Scenario& s, DesignMode mode, const ForwardOptions& options);

/// Runs the lift of a robot that believes the `nominal` scenario in the `world` scenario (model
/// error, as in a robustness study): the plan (simulateWholeMotion) and the controller's model
/// come from `nominal`, the controller's gains ([control]) and the simulated bodies, contacts
/// and lock from `world`. With world = nominal this is simulateForward(nominal, mode, options).
/// @param nominal the scenario the robot was designed for; it must have the articulated robot.
/// @param world the true scenario; it must have the articulated robot.
/// @param mode the design mode of the plan.
/// @param options contact model, sample spacing, hold, stop time and the lock's time offset.
/// @return the samples, the measures and the outcome classes (plan measures from `nominal`).
/// @throws InputError, NumericalError, std::runtime_error as simulateForward(s, mode, options);
///         InputError when |lock_time_offset| is not below t_f/4 of the plan.
ForwardResult simulateForward(const Scenario& nominal, const Scenario& world, DesignMode mode, const ForwardOptions& options);

/// The events of a finished run (documented thresholds in OutcomeThresholds): evidence, not a verdict.
/// @param r the run's measures (samples are not read).
/// @return the class names, in OutcomeThresholds' order; empty when none applies.
std::vector<std::string> classifyForward(const ForwardResult& r);

/// What a forward run measured, as the one criterion's evidence: the foot's lift, flight, slip
/// and tip, the box's disturbance before the impact, the final lean against the design's upright
/// (the plan's φ_A sets the tolerance) and the box's rise against the design's z_lift − C_z.
/// @param r a forward run.
/// @return its evidence (LiftEvidence's prescribed-only quantities stay unmeasured).
LiftEvidence calcLiftEvidence(const ForwardResult& r);

}  // namespace dynlift
