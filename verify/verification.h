#pragma once
/// @file
/// `dynlift verify`: the closed-form design set against what rigid-body mechanics does with it.
///
/// The impact is measured on Simbody's planar model (solver/impact.h): a *free* impact (the
/// grasp alone) gives the foot velocity, a *pinned* impact (grasp plus the foot holding the
/// body point at B) gives the foot impulse. The post-impact pendulum is integrated with CVODE
/// (solver/pendulum_cvode.h) from the pinned post-impact state, and cross-checked against
/// Simbody's own integrator on a pin model. Every "simulated" number comes from those
/// computations, never from the closed form.
///
/// Each check is an *identity*, which rigid-body mechanics guarantees and must hold to its
/// tolerance (a failure makes `verify` exit 1), or an *approximation*, one of the paper's
/// simplifications (conventions §5), reported with its size and never failing.

#include <map>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/impact.h"
#include "solver/pendulum_cvode.h"

namespace dynlift {

enum class CheckKind { identity, approximation };
const char* toString(CheckKind kind);

/// One line of the verdict. residual = |simulated − closed_form| / scale, with the scale named
/// in `scale_note` (the closed-form value itself unless a quantity is meant to vanish).
struct Check {
  std::string id;        ///< stable identifier, e.g. "eq8.omega_all"
  std::string equation;  ///< "(8)", or "" for a conservation law
  std::string quantity;  ///< what is compared, in words
  double closed_form;
  double simulated;
  double residual;
  double tolerance;  ///< for identities; approximations carry it for reference only
  CheckKind kind;
  bool pass;  ///< residual ≤ tolerance (always true for approximations)
};

/// Everything `verify` measured.
struct Verification {
  Design design;
  ImpactInput impact_input;
  MassProperties mass;
  FreeImpact free_impact;
  PinnedImpact pinned_impact;
  PendulumParams pendulum_params;
  double theta0, thetadot0;  ///< pendulum start: φ_A and −ω_pin (measured)
  PendulumRun pendulum;
  CriticalSearch critical;
  double cross_check_time;       ///< common time of the CVODE/Simbody comparison [s]
  double cross_check_theta_cvode, cross_check_theta_simbody;
  std::vector<Check> checks;
  bool allIdentitiesHold() const;
};

/// The identity checks of a verification: how many there are and which fail.
struct IdentityTally {
  int identities = 0;               ///< checks of kind identity
  std::vector<std::string> failed;  ///< ids of the identities that fail, in check order
};
/// @param checks the checks of one verification.
IdentityTally tallyIdentities(const std::vector<Check>& checks);

/// Test-only: relative perturbations of simulated values by check id, to prove that a failed
/// identity is caught (exit status 1).
using CheckPerturbations = std::map<std::string, double>;

/// Runs the design, both impacts, the pendulum and every check.
/// @param scenario a validated scenario.
/// @param mode the design mode.
/// @param perturb test-only hook; leave empty.
/// @throws InputError when the design is infeasible (as calcDesign()).
Verification calcVerification(const Scenario& scenario, DesignMode mode,
                              const CheckPerturbations& perturb = {});

/// The input of the Simbody impact for a design: torso at D with V_rob_pre, object at rest at C.
ImpactInput makeImpactInput(const Design& design);

}  // namespace dynlift
