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
///   locked, the box welded to the hand and the torso's point at B held (solver/models/articulated_model.h).
/// - *pendulum*: torso + arms + box turn as one rigid body about B along the CVODE solution of
///   \f$I_{uB}\ddot\theta = m_u g |r_{AB}| \sin\theta\f$ (u: that upper body) from the post-impact
///   state; the legs follow by IK. If it crosses upright it is braked at the constant rate that
///   keeps the ZMP closest to B; if it turns back short of upright with its CoM over
///   the foot it is held there (within 2 % of φ_A of upright that counts as reaching it);
///   otherwise it falls back and the lift fails.
/// - *hold*: static at the end.
/// Forces are inverse dynamics: Simbody's body accelerations for the prescribed u̇, summed by
/// Newton–Euler about B. Forces are in N in Σ (conventions §1): f_foot is the force of the
/// floor on the foot (z > 0: it pushes up), f_hand that of the hand on the box.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/constraints.h"
#include "model/lift_verdict.h"
#include "model/scenario.h"
#include "model/support_sharing.h"
#include "solver/cvode/pendulum_cvode.h"

namespace dynlift {

/// The phase a sample belongs to.
enum class MotionPhase {
  preliminary,  ///< the torso builds momentum, the box on the floor (0 ≤ t < t_f/2)
  pendulum,     ///< after the impact: the upper body turns about B (braking included)
  hold,         ///< static at the end
  static_lift   ///< the quasi-static attempt of Fig. 1(b) (StaticLift)
};
/// @param phase a phase.
/// @return its name in motion.csv: "preliminary", "pendulum", "hold" or "static".
const char* toString(MotionPhase phase);

/// One sample of the motion: one row of motion.csv.
struct MotionSample {
  double t;           ///< time since the start of the preliminary motion [s]
  MotionPhase phase;  ///< the phase
  Vec2 torso;         ///< torso CoM D(t) [m]
  double torso_pitch;  ///< forward lean [rad]
  double q[7];        ///< joint angles J1…J7 [rad]
  Vec2 object;        ///< box CoM [m]
  double zmp_x;       ///< whole-system ZMP [m]
  double foot_cop_x;  ///< the foot's own centre of pressure [m]
  Vec2 f_foot;        ///< force of the floor on the foot [N] (z > 0: it pushes up)
  Vec2 f_hand;        ///< force of the hand on the box [N]
  ConstraintMargins margins;  ///< (15)–(18) are NaN once the box is off the floor
  bool support_feasible;      ///< the sharing policy met every constraint
  /// θ_A of the rigid upper body about B [rad], after the impact only (NaN before it): the
  /// pendulum's own state, which the phase portrait draws.
  double theta_A = std::numeric_limits<double>::quiet_NaN();
  /// dθ_A/dt [rad/s], after the impact only (NaN before it).
  double theta_A_rate = std::numeric_limits<double>::quiet_NaN();
};

/// The robot's Newton–Euler load about B at a sample with the box on the floor, recovered from
/// its forces: the floor reaction on the foot is \f$f_{foot} = F_{rob} + f_h\f$ and the foot
/// CoP is \f$(M_{rob} + C \times f_h)/f_{foot,z}\f$.
/// @param m a sample of the preliminary phase.
/// @param C the grasp point.
/// @return the robot's load.
RobotLoad calcRobotLoad(const MotionSample& m, const Vec2& C);

/// How the whole lift ends.
enum class LiftOutcome {
  reached_upright,        ///< stops at upright, or turns back within 2 % of φ_A of it
  braked_after_upright,   ///< crossed upright and was braked behind it
  held_short_of_upright,  ///< turned back short of upright with its CoM over the foot, held there
  fell_back,              ///< turned back with its CoM ahead of the toe: the lift fails
  left_floor              ///< the motion asks for a vertical floor reaction ≤ 0 (the floor cannot
                          ///< pull): the robot would leave the floor, and the simulation stops there
};
/// @param outcome a lift outcome.
/// @return its name as in summary.json, e.g. "reached_upright".
const char* toString(LiftOutcome outcome);

/// The impact on the articulated model, measured by Simbody: two plastic impacts from the same
/// pre-impact state (solver/models/articulated_model.h). The *held-foot* impact is the physical
/// one (the grasp and the arm locks engage, the floor holds the foot, the legs are passive): its
/// change of momentum is the floor's impulse on the robot. The *pinned* impact adds the pivot at
/// B that the pendulum plan assumes; the plan continues from its post-impact state, and the
/// pivot's impulse is what that assumption costs, never the foot's.
struct ArticulatedImpact {
  Vec2 linear_momentum_pre;   ///< [kg m/s]
  Vec2 linear_momentum_post;  ///< pinned [kg m/s]
  double L_B_pre;             ///< angular momentum about B [kg m²/s]
  double L_B_post;            ///< pinned [kg m²/s]
  double kinetic_energy_pre;  ///< [J]
  double kinetic_energy_post;  ///< pinned [J]
  /// The floor's impulse on the robot in the held-foot impact: its Δ of the total linear
  /// momentum (the box leaves the floor, which cannot pull it) [N s].
  Vec2 foot_impulse;
  /// The floor's moment about B in the held-foot impact: its Δ L_B. The ankle is passive, so it
  /// is the moment of foot_impulse applied at the ankle: −h_ankle J_x [N m s].
  double foot_moment_B;
  /// The velocity of the torso's material point at B after the held-foot impact: zero when the
  /// physical impact leaves the upper body turning about B, as the plan assumes [m/s].
  Vec2 pivot_velocity_free;
  double foot_kkt_max_difference;     ///< held-foot: max |u⁺(Simbody) − u⁺(dense KKT)|
  double foot_constraint_error_post;  ///< held-foot: max |G u⁺| left in its constraints
  /// The pinned impact's change of the total linear momentum: the floor's and the pivot's
  /// impulse together [N s].
  Vec2 plan_impulse;
  Vec2 pin_impulse;   ///< the pivot's share of plan_impulse, on the robot (the torso) [N s]
  double omega_post;  ///< angular velocity of the upper body after the pinned impact [rad/s]
  double kkt_max_difference;     ///< pinned: max |u⁺(Simbody) − u⁺(dense KKT)|
  double constraint_error_post;  ///< pinned: max |G u⁺| left in the impact constraints
  double arm_stretch;  ///< |shoulder → grasp| / reach at the impact
  // The rigid upper body (torso + arms + box) after the impact, for the pendulum.
  double m_upper;   ///< its mass [kg]
  double I_upperB;  ///< its inertia about B [kg m²]
  Vec2 A_upper;     ///< its CoM [m]
};

/// The brake after an upright crossing (constant deceleration, ZMP kept closest to B).
struct Braking {
  bool braked = false;     ///< the pendulum crossed upright and was braked
  double start_time = 0;   ///< when it crossed upright [s]
  double duration = 0;     ///< [s]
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
/// @param dt the sample spacing [s].
void checkSampleSpacing(double dt, double duration, const std::string& quantity = "sample spacing dt");

/// The whole lift of simulateWholeMotion().
struct WholeMotion {
  Design design;                      ///< the closed-form design it realises
  double dt;                          ///< sample spacing [s]
  std::vector<MotionSample> samples;  ///< every phase, in time order
  ArticulatedImpact impact;           ///< the impact, measured by Simbody
  PendulumRun pendulum;               ///< the CVODE run of the upper body about B
  LiftOutcome outcome;                ///< how the lift ends
  Braking braking;                    ///< the brake, when it crossed upright
  double zmp_before_impact;  ///< whole-system ZMP just before the impact [m]
  double zmp_after_impact;   ///< and at the first pendulum sample [m]
  double final_angle;  ///< θ_A of the upper body at the end [rad]
  double heel;           ///< S_h [m]
  double toe;            ///< S_t [m]
  double support_front;  ///< S_b, the box's far edge [m]
  double mu_foot;        ///< μ_foot, foot–floor static friction
  /// outcome left_floor: when and in which phase the floor reaction fails, and the vertical
  /// floor reaction the motion asks for then [N] (≤ 0). The samples end before that instant; the
  /// impact and pendulum fields are set only if those phases were reached.
  double left_floor_time = 0;
  std::string left_floor_phase;       ///< "preliminary", "impact" or "pendulum"
  double left_floor_reaction_z = 0;   ///< [N]
  bool impact_reached = false;        ///< the impact happened before the floor failed
  bool pendulum_reached = false;      ///< the pendulum phase began before the floor failed
};

/// @param s scenario with the articulated sections.
/// @param mode design mode.
/// @param dt sample spacing [s] (checkSampleSpacing() against the whole motion's duration).
/// @return the samples, the impact, the pendulum and the outcome.
/// @throws InputError when the scenario has no articulated robot, or a pose is out of reach
///         (naming the phase and the time), or the design is infeasible, or dt breaks
///         checkSampleSpacing(). A motion that leaves the floor is a result
///         (LiftOutcome::left_floor), not an error.
WholeMotion simulateWholeMotion(const Scenario& s, DesignMode mode, double dt = 1e-3);

/// What the articulated motion measured, for the one criterion (model/lift_verdict.h): the
/// foot impulse of the impact; left_floor; fell_back; the ZMP inside the support ([S_h, S_b]
/// with the box on the floor, [S_h, S_t] after) and the support policy meeting (15)–(20) at
/// every sample; the final θ of the upper body against its own φ_A at the impact; the box's
/// rise from its first to its last sample against the design's z_lift − C_z.
/// @param w a whole motion.
/// @return its evidence.
LiftEvidence calcLiftEvidence(const WholeMotion& w);
/// @param w a whole motion.
/// @return calcLiftVerdict(calcLiftEvidence(w)).
LiftVerdict calcLiftVerdict(const WholeMotion& w);

/// The paper's Fig. 1(b) case, quasi-statically: in the initial posture (t = 0 of the
/// preliminary motion) the robot leans on the box; it starts from the vertical hand force that
/// puts its foot's CoP on B, then the hand force grows linearly to the box's weight m_obj g
/// over `duration` (lifting it), and holds. The foot's CoP leaves the foot when it passes the
/// toe; the whole-system ZMP (the common CoM, nothing moves) stays ahead of the toe.
struct StaticLift {
  std::vector<MotionSample> samples;  ///< phase static_lift
  bool zmp_left_foot;       ///< the foot's CoP passed the toe: a static lift is impossible
  double start_hand_force;  ///< vertical hand force at t = 0 [N] (negative: pushing down)
  double leave_time;        ///< when the foot's CoP passes the toe [s] (NaN if never)
  double leave_hand_force;  ///< vertical hand force then [N]
  double zmp_final;         ///< whole-system ZMP = common CoM [m]
  /// The robot would leave the floor: its vertical foot force (robot weight + the hand force)
  /// is ≤ 0 at left_floor_time (pushing down on the box harder than it weighs); the samples end there.
  bool left_floor = false;
  double left_floor_time = 0;  ///< when the robot would leave the floor [s]
};
/// Simulates the static attempt of Fig. 1(b).
/// @param s scenario with the articulated sections.
/// @param mode design mode (its D0 is the posture).
/// @param dt sample spacing [s], > 0.
/// @param duration time over which the hand force grows to m_obj g [s].
/// @return the samples and when the foot's CoP leaves the foot.
/// @throws InputError as simulateWholeMotion().
StaticLift simulateStaticLift(const Scenario& s, DesignMode mode, double dt = 1e-3,
                              double duration = 1.0);

}  // namespace dynlift
