#pragma once
/// @file
/// The whole lift on the articulated Simbody model (paper §III–IV, Figs. 14–16): preliminary
/// motion, impact, pendulum phase and hold, with the ZMP, the contact forces and the margins of
/// constraints (15)–(20) at every sample.
///
/// Phases:
/// - *preliminary*, \f$0 \le t < t_f/2\f$: the torso follows eqs. (9)–(10) from D0; legs and arm
///   follow by IK, so the hand stays at the grasp point C and the box stays put. The support
///   is shared by the policy of model/support_sharing.h.
/// - *impact* at \f$t_f/2\f$: the plastic grasp impulse on the articulated model, with the arms
///   locked, the box welded to the hand and the torso's point at B held (model/articulated_model.h).
/// - *pendulum*: torso + arms + box turn as one rigid body about B along the CVODE solution of
///   \f$I_{uB}\ddot\theta = m_u g |r_{AB}| \sin\theta\f$ (u: that upper body) from the post-impact
///   state; the legs follow by IK. If it crosses upright it is braked at the constant rate that
///   keeps the ZMP closest to B; if it turns back short of upright with its CoM over
///   the foot it is held there (within 2 % of φ_A of upright that counts as reaching it);
///   otherwise it falls back and the lift fails.
/// - *hold*: static at the end.
/// Forces are inverse dynamics: Simbody's body accelerations for the prescribed u̇, summed by
/// Newton–Euler about B. Forces are in N in Σ (conventions §7): f_foot is the force of the
/// foot on the floor, f_hand that of the hand on the box.

#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/constraints.h"
#include "model/scenario.h"
#include "model/support_sharing.h"
#include "solver/pendulum_cvode.h"

namespace dynlift {

struct MotionSample {
  double t;
  const char* phase;  ///< "preliminary" | "pendulum" | "hold"
  Vec2 torso;         ///< torso CoM D(t)
  double torso_pitch;  ///< forward lean [rad]
  double q[7];
  Vec2 object;
  double zmp_x, foot_cop_x;
  Vec2 f_foot, f_hand;
  ConstraintMargins margins;  ///< (15)–(18) are NaN once the box is off the floor
  bool support_feasible;      ///< the sharing policy met every constraint
};

/// The robot's Newton–Euler load about B at a sample with the box on the floor, recovered from
/// its forces: the floor reaction on the foot is \f$R = F_{rob} + f_h = -f_{foot}\f$ and the foot
/// CoP is \f$(M_{rob} + C \times f_h)/R_z\f$.
/// @param m a sample of the preliminary phase.
/// @param C the grasp point.
RobotLoad calcRobotLoad(const MotionSample& m, const Vec2& C);

enum class LiftOutcome { reached_upright, braked_after_upright, held_short_of_upright, fell_back };
const char* toString(LiftOutcome outcome);

/// The impact on the articulated model, measured by Simbody.
struct ArticulatedImpact {
  Vec2 linear_momentum_pre, linear_momentum_post;
  double L_B_pre, L_B_post;  ///< about B
  double kinetic_energy_pre, kinetic_energy_post;
  Vec2 foot_impulse;  ///< impulse of the floor on the robot: Δ of the total linear momentum [N s]
  double omega_post;  ///< angular velocity of the upper body after the impact
  double kkt_max_difference, constraint_error_post;
  double arm_stretch;  ///< |shoulder → grasp| / reach at the impact
  // The rigid upper body (torso + arms + box) after the impact, for the pendulum.
  double m_upper, I_upperB;
  Vec2 A_upper;
};

struct Braking {
  bool braked = false;
  double start_time = 0, duration = 0;
  double rate_at_upright = 0;     ///< θ̇ when it crossed upright [rad/s]
  double angle_past_upright = 0;  ///< how far behind upright it stops [rad]
  double deceleration = 0;        ///< [rad/s²]
  double torque = 0;              ///< braking torque about B, I_uB × deceleration [N m]
};

struct WholeMotion {
  Design design;
  double dt;
  std::vector<MotionSample> samples;
  ArticulatedImpact impact;
  PendulumRun pendulum;
  LiftOutcome outcome;
  Braking braking;
  double zmp_before_impact, zmp_after_impact;
  double final_angle;  ///< θ_A of the upper body at the end [rad]
  double heel, toe, support_front;  ///< S_h, S_t, S_b: the support lines [m]
};

/// @param s scenario with the articulated sections.
/// @param mode design mode.
/// @param dt sample spacing [s], > 0.
/// @throws InputError when the scenario has no articulated robot, or a pose is out of reach
///         (naming the phase and the time), or the design is infeasible.
WholeMotion simulateWholeMotion(const Scenario& s, DesignMode mode, double dt = 1e-3);

/// The paper's Fig. 1(b) case, quasi-statically: in the initial posture (t = 0 of the
/// preliminary motion) the robot leans on the box; it starts from the vertical hand force that
/// puts its foot's CoP on B, then the hand force grows linearly to the box's weight m_obj g
/// over `duration` (lifting it), and holds. The foot's CoP leaves the foot when it passes the
/// toe; the whole-system ZMP (the common CoM, nothing moves) stays ahead of the toe.
struct StaticLift {
  std::vector<MotionSample> samples;  ///< phase "static"
  bool zmp_left_foot;
  double start_hand_force;  ///< vertical hand force at t = 0 [N] (negative: pushing down)
  double leave_time;        ///< when the foot's CoP passes the toe [s] (NaN if never)
  double leave_hand_force;  ///< vertical hand force then [N]
  double zmp_final;         ///< whole-system ZMP = common CoM [m]
};
StaticLift simulateStaticLift(const Scenario& s, DesignMode mode, double dt = 1e-3,
                              double duration = 1.0);

}  // namespace dynlift
