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
/// - rigid: SemiExplicitEulerTimeStepper (PGS, restitution 0) at a fixed step dt/substeps.

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/forward/forward_result.h"

namespace dynlift {

/// How simulateForward() runs the lift.
struct ForwardOptions {
  ContactModel contact = ContactModel::compliant;  ///< floor contact and arm lock model
  double dt = 1e-3;       ///< sample spacing [s]
  int rigid_substeps = 1; ///< stepper steps per control period (rigid)
  double hold = 1.0;      ///< hold after the plan ends [s]
  bool controller = true; ///< false: zero torques (passive tests)
  double t_stop = 1e9;    ///< stop the run here if it comes before the end of the hold [s] (shortened runs)
};

/// Runs the lift forward from t = 0 (after a settling of the contacts) to the end of the hold.
/// @param s the scenario; it must have the articulated robot.
/// @param mode the design mode of the plan (simulateWholeMotion).
/// @param options contact model, sample spacing, hold and stop time.
/// @return the samples, the measures and the outcome classes.
/// @throws InputError as simulateWholeMotion, when the scenario has no [legs], [torso] and
///         [arms], or for dt outside (0, 0.01] s.
/// @throws std::runtime_error when the compliant integrator stops before the end.
ForwardResult simulateForward(const Scenario& s, DesignMode mode, const ForwardOptions& options);

/// The outcome classes of a finished run (documented thresholds in OutcomeThresholds).
/// @param r the run's measures (samples are not read).
/// @return the class names, in OutcomeThresholds' order; empty when none applies.
std::vector<std::string> classifyForward(const ForwardResult& r);

}  // namespace dynlift
