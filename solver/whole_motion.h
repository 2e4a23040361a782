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

#include <cstddef>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/constraints.h"
#include "model/scenario.h"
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

/// left_floor: the motion asks for a vertical floor reaction ≤ 0 (the floor cannot pull), so the
/// robot would leave the floor; the simulation stops at that instant (WholeMotion::left_floor_time).
enum class LiftOutcome { reached_upright, braked_after_upright, held_short_of_upright, fell_back, left_floor };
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

/// The most samples (CSV rows) one motion may have: the memory of a simulation is about 0.5 kB
/// per sample (the sample and its CSV row), so 10^6 samples stay below 0.6 GB and ~10 s.
constexpr std::size_t kMaxSamples = 1000000;
/// The coarsest sample spacing [s]: coarser than 20 ms under-samples the impact's neighbourhood
/// and the braking (tens of ms) and a 50 ms preliminary motion.
constexpr double kMaxSampleSpacing = 0.02;

/// The one rule of a sample spacing: 0 < dt ≤ kMaxSampleSpacing, and a motion of `duration`
/// seconds sampled at dt has at most kMaxSamples samples (dt ≥ duration / kMaxSamples).
/// @param quantity the name in the message ("sample spacing dt").
/// @param duration the length of the sampled motion [s] (0: check the range only).
/// @throws InputError naming the quantity (also as InputError::quantity()), the cap and the
///         smallest allowed dt.
void checkSampleSpacing(double dt, double duration, const std::string& quantity = "sample spacing dt");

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
  /// outcome left_floor: when and in which phase the floor reaction fails, and the vertical
  /// floor reaction the motion asks for then [N] (≤ 0). The samples end before that instant; the
  /// impact and pendulum fields are set only if those phases were reached.
  double left_floor_time = 0;
  std::string left_floor_phase;
  double left_floor_reaction_z = 0;
  bool impact_reached = false, pendulum_reached = false;
};

/// @param s scenario with the articulated sections.
/// @param mode design mode.
/// @param dt sample spacing [s] (checkSampleSpacing() against the whole motion's duration).
/// @throws InputError when the scenario has no articulated robot, or a pose is out of reach
///         (naming the phase and the time), or the design is infeasible, or dt breaks
///         checkSampleSpacing(). A motion that leaves the floor is a result
///         (LiftOutcome::left_floor), not an error.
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
  /// The robot would leave the floor: its vertical foot force (robot weight + the hand force)
  /// is ≤ 0 at left_floor_time (pushing down on the box harder than it weighs); the samples end there.
  bool left_floor = false;
  double left_floor_time = 0;
};
StaticLift simulateStaticLift(const Scenario& s, DesignMode mode, double dt = 1e-3,
                              double duration = 1.0);

}  // namespace dynlift
