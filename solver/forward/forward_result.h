#pragma once
/// @file
/// What the forward lift measured (solver/forward/forward_simulation.h). SI units, Σ: x forward,
/// z up, angles counter-clockwise; contact forces are the floor's on the body (normal up ≥ 0,
/// friction along +x). Heights are above the floor (negative: a compliant sphere's penetration).

#include <array>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/lift_verdict.h"
#include "solver/forward/forward_model.h"

namespace dynlift {

/// The phase of a forward sample: before or after the arm lock at t_f/2.
enum class ForwardPhase {
  preliminary,  ///< the box on the floor, the arms free
  after_impact  ///< the arms locked (the lock's own instant included)
};
/// @param p a phase. @return its name in forward.csv: "preliminary" or "after_impact".
const char* toString(ForwardPhase p);

/// One sample of the forward run, taken every dt from t = 0 and at the impact time.
struct ForwardSample {
  double t;            ///< time, 0 at the start of the plan [s]
  ForwardPhase phase;  ///< before or after the arm lock
  std::array<double, 6> q;                ///< J1, J2, J3, J5, J6, grasp (Pin coordinates) [rad]
  std::array<double, 6> u;                ///< their rates [rad/s]
  std::array<double, kNumActuated> tau;   ///< J1, J2, J3, J5, J6 [N m]
  std::array<double, 3> foot;             ///< foot pose (x, z, θ) of ForwardModel::getFootPose() [m, m, rad]
  std::array<double, 3> box;              ///< box pose (x, z, θ) of ForwardModel::getBoxPose() [m, m, rad]
  std::array<ContactForce2, kNumContacts> contact;  ///< heel, toe, box near, box far
  std::array<double, kNumContacts> height;  ///< heel, toe, box near, box far above the floor [m]
  double zmp_x;       ///< x of the centre of pressure of all four contacts [m]; NaN when no normal force
  double foot_zmp_x;  ///< x of the centre of pressure of heel and toe [m]; NaN when no normal force
  double tracking_error;     ///< max |q_d − q| over the actuated joints [rad]
  double energy;             ///< kinetic + gravity (+ contact and lock potential) [J]
};

/// Event thresholds: documented here, used by classifyForward(). The events are evidence; the
/// verdict of a run is ForwardResult::verdict, by the one criterion (model/lift_verdict.h). Measured over t ≥ 0 (the
/// settling before t = 0 is not part of the lift).
/// - `followed_plan`: the box's CoM rose at least kLiftedFraction of the plan's final rise, both box
///   corners end above kClear, the robot ends at rest (every generalized rate below kRestRate)
///   with its upper-body angle θ_A within kUpright of the plan's final angle, and neither
///   `tumbled_*` nor `fell_back`;
/// - `foot_hopped`: the heel or the toe rose more than kHop above the floor at any time;
/// - `foot_slipped`: the foot drifted more than kSlip horizontally at any time;
/// - `tumbled_forward` / `tumbled_backward`: the foot turned more than kTumble toe-down /
///   heel-down, or the whole-system CoM ends ahead of the toe / behind the heel (nothing can
///   then stand);
/// - `box_slid`, `box_tipped`: before the impact, the box drifted more than kBoxSlide, or a base
///   corner rose more than kBoxTip;
/// - `fell_back`: the upper body (torso, arms and box) ends with its CoM off the foot, ahead of
///   the toe or behind the heel: it fell back towards the box or over backwards;
/// - `tracking_failed`: a joint left its planned angle by more than kTracking.
struct OutcomeThresholds {
  static constexpr double kHop = kHopLift;       ///< heel or toe above the floor [m]
  static constexpr double kSlip = kSlipDrift;    ///< foot horizontal drift [m]
  static constexpr double kTumble = kTumbleAngle;  ///< foot rotation [rad]
  static constexpr double kBoxSlide = kBoxDisturbance;  ///< box horizontal drift before the impact [m]
  static constexpr double kBoxTip = kBoxDisturbance;    ///< a box corner above the floor before the impact [m]
  static constexpr double kLiftedFraction = 0.8; ///< box CoM rise against the plan's final rise
  static constexpr double kClear = 1e-3;         ///< both box corners above the floor at the end [m] (beyond a compliant penetration)
  static constexpr double kUpright = 5.0 * kPi / 180; ///< |θ_A − plan's final θ_A| at the end [rad]
  static constexpr double kTracking = kTrackingLimit;  ///< joint tracking error [rad]
  static constexpr double kRestRate = 0.05;      ///< every generalized rate below this at the end: at rest [rad/s, m/s]
};

/// What simulateForward() measured: the run's settings, its samples and the measures over t ≥ 0.
struct ForwardResult {
  ContactModel contact;  ///< the contact model of the run
  DesignMode mode;       ///< the design mode of the plan
  double dt;           ///< sample spacing [s]
  double step;         ///< the mean step [s]: rigid, of the adaptive stepper (ForwardOptions); compliant, of the integrator's accuracy-controlled steps
  int steps = 0;       ///< integrator or stepper steps
  int held_steps = 0;  ///< rigid: the steps taken at ForwardOptions::rigid_held_step; compliant: 0
  double rigid_step_bound = 0;  ///< rigid: ForwardModel::calcFreeFootStepBound() before and after the lock, the smaller [s]; compliant: 0
  int impulse_solver_failures = 0;  ///< rigid: stepper PGS solves that stopped at kRigidPgsIterations; compliant: 0
  double t_impact;     ///< the arm lock's time t_f/2 [s]
  double t_end;        ///< where the run stopped: the end of the hold, t_stop or a runaway [s]
  double box_inertia;  ///< what the model used [kg m²]
  std::vector<ForwardSample> samples;  ///< in time order, from t = 0
  std::vector<std::string> outcomes;   ///< the events of classifyForward(): evidence, not a verdict
  LiftVerdict verdict;  ///< the one criterion on this run (calcLiftEvidence(const ForwardResult&))
  // Measures.
  double foot_lift_max = 0;  ///< the larger of heel_lift_max and toe_lift_max [m]
  double heel_lift_max = 0;  ///< the heel's greatest height above the floor [m]
  double toe_lift_max = 0;   ///< the toe's greatest height above the floor [m]
  double foot_slip_max = 0;  ///< the foot's greatest horizontal drift from t = 0 [m]
  double foot_rotation_max = 0;  ///< |θ_f| max [rad]
  double foot_airborne_time = 0;  ///< time with no normal force on heel and toe (a flight under kHop still counts) [s]
  double box_slide_max = 0;       ///< the box's greatest horizontal drift from t = 0, before the impact [m]
  double box_corner_lift_max = 0; ///< a base corner's greatest height above the floor, before the impact [m]
  double box_liftoff_time = -1;   ///< first time both corners are above kClear; −1: never [s]
  double box_final_height = 0;    ///< lower corner above the floor at the end [m]
  double box_rise = 0;            ///< box CoM height at the end minus at t = 0 [m]
  double upper_com_x = 0;         ///< upper-body CoM at the end, ahead of the foot frame's origin [m]
  double system_com_x = 0;        ///< whole-system CoM at the end, ahead of the foot frame's origin [m]
  double foot_theta_min = 0;  ///< the foot's lowest pitch (negative: toe down) [rad]
  double foot_theta_max = 0;  ///< the foot's highest pitch (positive: heel down) [rad]
  double final_angle = 0;         ///< θ_A of the upper-body CoM about the foot centre, from vertical, positive ahead [rad]
  double max_tracking_error = 0;  ///< the largest ForwardSample::tracking_error [rad]
  double max_torque = 0;          ///< the largest |τ| over the samples and joints [N m]
  double energy_start = 0;        ///< ForwardSample::energy of the first sample [J]
  double energy_end = 0;          ///< ForwardSample::energy of the last sample [J]
  double zmp_min = 0;       ///< lowest finite ForwardSample::zmp_x; +∞ when none [m]
  double zmp_max = 0;       ///< highest finite ForwardSample::zmp_x; −∞ when none [m]
  double foot_zmp_min = 0;  ///< lowest finite ForwardSample::foot_zmp_x; +∞ when none [m]
  double foot_zmp_max = 0;  ///< highest finite ForwardSample::foot_zmp_x; −∞ when none [m]
  bool at_rest = false;     ///< every generalized rate below kRestRate at the end
  // The impact (rigid: the explicit plastic impulse; compliant: over the lock's first 50 ms).
  std::array<ContactForce2, kNumContacts> impact_impulse{};  ///< the floor's impulse on each body [N s]
  bool impact_friction_cone_holds = true;  ///< rigid: LockImpact::friction_cone_holds; compliant: not checked, true
  double impact_residual = 0;              ///< rigid: LockImpact::residual of the PGS impact [m/s, rad/s]; compliant: 0
  // The prescribed plan (simulateWholeMotion) for comparison.
  double plan_final_angle = 0;     ///< the plan's final θ_A [rad]
  double plan_foot_impulse_x = 0;  ///< what the plan's pinned impact asks of the floor and the pivot at B together, x [N s] (ArticulatedImpact::plan_impulse)
  double plan_foot_impulse_z = 0;  ///< the same, z [N s]
  double plan_box_rise = 0;  ///< the plan's box CoM rise at its end [m]
  double plan_phi_A = 0;       ///< the plan's θ_A of the upper body at the impact [rad]
  double design_box_rise = 0;  ///< the design's z_lift − C_z [m]
  double heel = 0;  ///< S_h in the foot frame [m]
  double toe = 0;   ///< S_t in the foot frame [m]
  std::string plan_outcome;  ///< the plan's outcome class (simulateWholeMotion)
};

}  // namespace dynlift
