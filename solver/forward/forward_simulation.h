#pragma once
/// @file
/// The whole lift in forward dynamics (paper §III–IV): the robot of forward_model.h, driven by
/// the tracking controller from t = 0 through the plan of simulateWholeMotion and a hold, with
/// the arm lock at t_f/2. Nothing is prescribed: the foot may lift, slide or turn, the box may
/// slide, tip or fall. Measures and outcome classes in forward_result.h.
///
/// Time: the controller runs at the period dt (zero-order hold, a digital controller) and a
/// sample is taken at every tick; the impact time t_f/2 is a tick of its own.
/// - compliant: Runge–Kutta–Merson with relative accuracy contact.accuracy, stopping at every
///   tick (no interpolation);
/// - rigid: SemiExplicitEulerTimeStepper (PGS, restitution 0) at a fixed step dt/substeps.

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/forward/forward_result.h"

namespace dynlift {

struct ForwardOptions {
  ContactModel contact = ContactModel::compliant;
  double dt = 1e-3;       ///< control period and sample spacing [s]
  int rigid_substeps = 1; ///< stepper steps per control period (rigid)
  double hold = 1.0;      ///< hold after the plan ends [s]
  bool controller = true; ///< false: zero torques (passive tests)
};

/// @throws InputError as simulateWholeMotion, or for dt outside (0, 0.01] s.
ForwardResult simulateForward(const Scenario& s, DesignMode mode, const ForwardOptions& options);

/// The outcome classes of a finished run (documented thresholds in OutcomeThresholds).
std::vector<std::string> classifyForward(const ForwardResult& r);

}  // namespace dynlift
