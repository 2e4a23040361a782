#pragma once
/// @file
/// Kinematics of the articulated sagittal robot of the paper's Fig. 3: foot on the floor,
/// ankle J1, knee J2, hip J3, chest J4 (constant), shoulder J5, elbow J6, wrist J7 (constant).
/// Both legs are lumped into one and both arms into one (paper §II-A: the motion is symmetric).
///
/// The paper drives everything from the torso (§III-C): "all joint angles of the robot are
/// calculated by the inverse kinematics when the position and posture of torso are given",
/// with the ankle and the wrist fixed. Here the legs place the hip J3 for the torso pose with
/// the ankle fixed (two-link IK, knee bent forward); the arm reaches a hand target with J7
/// fixed, so forearm and hand are one rigid link from J6 to the grasp point (two-link IK,
/// elbow flexed).
///
/// Angles: link angles are absolute, counter-clockwise from +x. The torso's forward lean λ is
/// its axis' angle from the vertical, clockwise positive (conventions §4), so the torso body
/// turns by ψ = −λ and a torso-frame point \f$(p_x, p_z)\f$ sits at
/// \f$D + p_x (\cos\lambda, -\sin\lambda) + p_z (\sin\lambda, \cos\lambda)\f$.
/// Joint angles q1…q7 are relative, counter-clockwise: q1 shank from vertical, q2 thigh from
/// shank, q3 torso axis from thigh, q4 = chest (constant), q5 upper arm from the torso axis
/// pointing down, q6 forearm from upper arm, q7 = wrist (constant).

#include <string>

#include "model/planar.h"
#include "model/scenario.h"

namespace dynlift {

/// A point, a velocity and an acceleration.
struct PointMotion {
  Vec2 p{0, 0};  ///< position in Σ [m]
  Vec2 v{0, 0};  ///< velocity [m/s]
  Vec2 a{0, 0};  ///< acceleration [m/s²]
};

/// One rigid link's motion: its CoM and its absolute rotation.
struct LinkMotion {
  PointMotion com;   ///< the link's CoM
  double angle = 0;  ///< absolute, counter-clockwise from +x [rad]
  double omega = 0;  ///< its rate [rad/s]
  double alpha = 0;  ///< its acceleration [rad/s²]
  double m = 0;      ///< mass [kg]
  double I = 0;      ///< inertia about the CoM [kg m²]
};

/// The torso's prescribed motion.
struct TorsoMotion {
  PointMotion D;  ///< torso CoM
  double lean = 0;       ///< forward lean of the torso axis, clockwise positive [rad]
  double lean_dot = 0;   ///< [rad/s]
  double lean_ddot = 0;  ///< [rad/s²]
};

/// The whole articulated pose at one instant.
struct ArticulatedState {
  LinkMotion shank;      ///< both shanks
  LinkMotion thigh;      ///< both thighs
  LinkMotion torso;      ///< waist, chest and head
  LinkMotion upper_arm;  ///< both upper arms
  LinkMotion forearm;    ///< both forearms, hands included
  PointMotion ankle;     ///< J1
  PointMotion knee;      ///< J2
  PointMotion hip;       ///< J3
  PointMotion shoulder;  ///< J5
  PointMotion elbow;     ///< J6
  PointMotion wrist;     ///< J7
  PointMotion hand;      ///< the grasp point
  double q[7] = {0, 0, 0, 0, 0, 0, 0};      ///< joint angles J1…J7 [rad]
  double q_dot[7] = {0, 0, 0, 0, 0, 0, 0};  ///< joint rates [rad/s]
  double arm_stretch = 0;  ///< |shoulder → grasp| / reach: 1 is fully stretched
  double leg_stretch = 0;  ///< |ankle → hip| / (shank + thigh)
};

/// Where the kinematics cannot follow: which chain, and why.
struct KinematicsFailure {
  bool failed = false;  ///< true when a chain could not follow
  std::string chain;    ///< "legs" or "arms"
  std::string why;      ///< in words, with the distance and the reach
};

/// Motion of a point fixed on a rigid body.
/// @param origin motion of the body frame's origin.
/// @param angle body rotation, counter-clockwise [rad].
/// @param omega its rate [rad/s].
/// @param alpha its acceleration [rad/s²].
/// @param r_b the point in the body frame [m].
/// @return the point's position, velocity and acceleration in Σ.
PointMotion pointOnBody(const PointMotion& origin, double angle, double omega, double alpha,
                        const Vec2& r_b);

/// Legs from a hip motion (ankle fixed above B): fills shank, thigh, knee, q1, q2.
/// @param s the scenario (leg lengths and masses).
/// @param hip the hip J3's motion.
/// @param out the pose to fill.
/// @param failure set when the legs cannot follow.
/// @return false (with `failure`) when the hip is out of the legs' reach.
bool solveLegs(const Scenario& s, const PointMotion& hip, ArticulatedState& out,
               KinematicsFailure& failure);

/// Arm from the shoulder motion to a hand target (J7 fixed): fills upper_arm, forearm, elbow,
/// wrist, hand, q5, q6, q7 and arm_stretch. Needs out.torso filled (q5 is relative to it).
/// @param s the scenario (arm lengths and masses).
/// @param shoulder the shoulder J5's motion.
/// @param target the hand target's motion.
/// @param out the pose to fill.
/// @param failure set when the arm cannot follow.
/// @return false (with `failure`) when the target is out of the arm's reach.
bool solveArm(const Scenario& s, const PointMotion& shoulder, const PointMotion& target,
              ArticulatedState& out, KinematicsFailure& failure);

/// The whole pose from the torso motion and a hand target (the preliminary motion).
/// @param s the scenario.
/// @param torso the torso's prescribed motion.
/// @param hand_target the hand target's motion.
/// @param out the pose.
/// @param failure set when a chain cannot follow.
/// @return false (with `failure`) when the legs or the arm cannot follow.
/// @pre s.has_articulated.
bool solveArticulated(const Scenario& s, const TorsoMotion& torso, const PointMotion& hand_target,
                      ArticulatedState& out, KinematicsFailure& failure);

/// @param s the scenario (arm lengths, wrist angle).
/// @return the reach of the arm from J5 to the grasp point with J7 at its fixed angle [m].
double armReach(const Scenario& s);

}  // namespace dynlift
