#pragma once
/// @file
/// `dynlift verify`: the closed-form design set against what rigid-body mechanics does with it.
///
/// The impact is measured on Simbody's planar model (solver/impact/impact.h): a *free* impact (the
/// grasp alone) gives the foot velocity, a *pinned* impact (grasp plus the foot holding the
/// body point at B) gives the foot impulse. The post-impact pendulum is integrated with CVODE
/// (solver/cvode/pendulum_cvode.h) from the pinned post-impact state, and cross-checked against
/// Simbody's own integrator on a pin model. Every "simulated" number comes from those
/// computations, never from the closed form.
///
/// Each check is an *identity*, which rigid-body mechanics guarantees and must hold to its
/// tolerance (a failure makes `verify` exit 1), or an *approximation*, one of the paper's
/// simplifications (conventions §5), reported with its size and never failing.

#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/impact/impact.h"
#include "solver/cvode/pendulum_cvode.h"

namespace dynlift {

/// What a failed check means.
enum class CheckKind {
  identity,      ///< rigid-body mechanics guarantees it: a failure makes `verify` exit 1
  approximation  ///< one of the paper's simplifications: reported with its size, never fails
};
/// @param kind a check kind.
/// @return "identity" or "approximation".
const char* toString(CheckKind kind);

/// One line of the verdict. residual = |simulated − closed_form| / scale, with the scale named
/// in `scale_note` (the closed-form value itself unless a quantity is meant to vanish).
struct Check {
  std::string id;        ///< stable identifier, e.g. "eq8.omega_all"
  std::string equation;  ///< "(8)", or "" for a conservation law
  std::string quantity;  ///< what is compared, in words
  double closed_form;    ///< the closed form's value
  double simulated;      ///< Simbody's or CVODE's value
  double residual;       ///< |simulated − closed_form| / scale
  double tolerance;  ///< for identities; approximations carry it for reference only
  CheckKind kind;    ///< identity or approximation
  bool pass;  ///< residual ≤ tolerance (always true for approximations)
};

/// Everything `verify` measured.
struct Verification {
  Design design;                   ///< the closed-form design
  ImpactInput impact_input;        ///< what the Simbody impact was given
  MassProperties mass;             ///< Simbody's mass properties of torso + object
  FreeImpact free_impact;          ///< grasp only: the foot velocity
  PinnedImpact pinned_impact;      ///< grasp and foot: the foot impulse
  PendulumParams pendulum_params;  ///< the post-impact pendulum, from Simbody's mass properties
  double theta0;                   ///< pendulum start: φ_A [rad]
  double thetadot0;                ///< pendulum start: −ω_pin of the pinned impact [rad/s]
  PendulumRun pendulum;            ///< the CVODE run from the pinned post-impact state
  CriticalSearch critical;         ///< critical_L_B, found by integration
  double cross_check_time;         ///< common time of the CVODE/Simbody comparison [s]
  double cross_check_theta_cvode;    ///< θ_A then, by CVODE [rad]
  double cross_check_theta_simbody;  ///< θ_A then, by Simbody's CPodes on a pin model [rad]
  double torso_path_sampled;       ///< |D(t_f/2) − D(0)| of the sampled torso trajectory [m]
  double v_robz_sampled;           ///< the sampled torso speed along l1 at t_f/2 [m/s]
  double omega_rob_sampled;        ///< the sampled torso rate at t_f/2 [rad/s]
  std::vector<Check> checks;       ///< every check, in report order
  /// @return true when every identity passes.
  bool allIdentitiesHold() const;
};

/// The identity checks of a verification: how many there are and which fail.
struct IdentityTally {
  int identities = 0;               ///< checks of kind identity
  std::vector<std::string> failed;  ///< ids of the identities that fail, in check order
};
/// @param checks the checks of one verification.
/// @return the tally.
IdentityTally tallyIdentities(const std::vector<Check>& checks);

/// Runs the design, both impacts, the pendulum and the sampled torso trajectory: every
/// measurement, no checks yet.
/// @param scenario a validated scenario.
/// @param mode the design mode.
/// @return the measurements (`checks` empty).
/// @throws InputError when the design is infeasible (as calcDesign()).
Verification measureVerification(const Scenario& scenario, DesignMode mode);

/// Sets every measurement against the closed form: identities with their tolerances, the
/// paper's approximations with their sizes.
/// @param measured measureVerification()'s result (or one with a measurement changed, to
///        see a check fail).
/// @return the checks, in report order.
std::vector<Check> calcChecks(const Verification& measured);

/// measureVerification(), then calcChecks().
/// @param scenario a validated scenario.
/// @param mode the design mode.
/// @return the measurements and their checks.
/// @throws InputError when the design is infeasible (as calcDesign()).
Verification calcVerification(const Scenario& scenario, DesignMode mode);

/// @param design a closed-form design.
/// @return the input of the Simbody impact: torso at D with V_rob_pre, object at rest at C.
ImpactInput makeImpactInput(const Design& design);

}  // namespace dynlift
