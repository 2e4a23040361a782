#pragma once
/// @file
/// What the forward lift measured (solver/forward/forward_simulation.h). SI units, Σ: x forward,
/// z up, angles counter-clockwise; contact forces are the floor's on the body (normal up ≥ 0,
/// friction along +x). Heights are above the floor (negative: a compliant sphere's penetration).

#include <array>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "solver/forward/forward_model.h"

namespace dynlift {

struct ForwardSample {
  double t;
  const char* phase;  ///< "preliminary" | "after_impact"
  std::array<double, 6> q, u;             ///< J1, J2, J3, J5, J6, grasp (Pin coordinates)
  std::array<double, kNumActuated> tau;   ///< J1, J2, J3, J5, J6 [N m]
  std::array<double, 3> foot, box;        ///< (x, z, θ)
  std::array<ContactForce2, kNumContacts> contact;  ///< heel, toe, box near, box far
  std::array<double, kNumContacts> height;
  double zmp_x, foot_zmp_x;  ///< NaN when no normal force
  double tracking_error;     ///< max |q_d − q| over the actuated joints [rad]
  double energy;             ///< kinetic + gravity (+ contact and lock potential) [J]
};

/// Outcome thresholds: documented here, used by classifyForward(). Measured over t ≥ 0 (the
/// settling before t = 0 is not part of the lift).
/// - `lifted`: the box's CoM rose at least kLiftedFraction of the plan's final rise, both box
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
  static constexpr double kHop = 1e-3;           ///< heel or toe above the floor [m]
  static constexpr double kSlip = 1e-3;          ///< foot horizontal drift [m]
  static constexpr double kTumble = 5.0 * kPi / 180;  ///< foot rotation [rad]
  static constexpr double kBoxSlide = 1e-3;      ///< box horizontal drift before the impact [m]
  static constexpr double kBoxTip = 1e-3;        ///< a box corner above the floor before the impact [m]
  static constexpr double kLiftedFraction = 0.8; ///< box CoM rise against the plan's final rise
  static constexpr double kClear = 1e-3;         ///< both box corners above the floor at the end [m] (beyond a compliant penetration)
  static constexpr double kUpright = 5.0 * kPi / 180; ///< |θ_A − plan's final θ_A| at the end [rad]
  static constexpr double kTracking = 0.1;       ///< joint tracking error [rad]
  static constexpr double kRestRate = 0.05;      ///< every generalized rate below this at the end: at rest [rad/s, m/s]
};

struct ForwardResult {
  ContactModel contact;
  DesignMode mode;
  double dt;           ///< sample spacing [s]
  double step;         ///< rigid: the stepper's step; compliant: the integrator's accuracy-controlled steps' mean [s]
  int steps = 0;       ///< integrator or stepper steps
  double t_impact, t_end;
  double box_inertia;  ///< what the model used [kg m²]
  std::vector<ForwardSample> samples;
  std::vector<std::string> outcomes;
  // Measures.
  double foot_lift_max = 0, heel_lift_max = 0, toe_lift_max = 0;
  double foot_slip_max = 0, foot_rotation_max = 0;  ///< |θ_f| max [rad]
  double foot_airborne_time = 0;  ///< time with no normal force on heel and toe (a flight under kHop still counts) [s]
  double box_slide_max = 0;       ///< before the impact
  double box_corner_lift_max = 0; ///< before the impact
  double box_liftoff_time = -1;   ///< both corners above kClear; −1: never
  double box_final_height = 0;    ///< lower corner above the floor at the end
  double box_rise = 0;            ///< box CoM height at the end minus at t = 0 [m]
  double upper_com_x = 0;         ///< upper-body CoM at the end, ahead of the foot frame's origin [m]
  double system_com_x = 0;        ///< whole-system CoM at the end, ahead of the foot frame's origin [m]
  double foot_theta_min = 0, foot_theta_max = 0;  ///< the foot's pitch range (negative: toe down) [rad]
  double final_angle = 0;         ///< θ_A of the upper-body CoM about the foot centre, from vertical, positive ahead [rad]
  double max_tracking_error = 0, max_torque = 0;
  double energy_start = 0, energy_end = 0;
  double zmp_min = 0, zmp_max = 0, foot_zmp_min = 0, foot_zmp_max = 0;
  bool at_rest = false;
  // The impact (rigid: the explicit plastic impulse; compliant: over the lock's first 50 ms).
  std::array<ContactForce2, kNumContacts> impact_impulse{};
  bool impact_friction_cone_holds = true;
  double impact_kkt_difference = 0;
  // The prescribed plan (simulateWholeMotion) for comparison.
  double plan_final_angle = 0, plan_foot_impulse_x = 0, plan_foot_impulse_z = 0;
  double plan_box_rise = 0;  ///< the plan's box CoM rise at its end [m]
  double heel = 0, toe = 0;  ///< S_h, S_t in the foot frame [m]
  std::string plan_outcome;
};

}  // namespace dynlift
