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
  Vec2 p{0, 0}, v{0, 0}, a{0, 0};
};

/// One rigid link's motion: its CoM and its absolute rotation.
struct LinkMotion {
  PointMotion com;
  double angle = 0, omega = 0, alpha = 0;  ///< absolute, counter-clockwise [rad, rad/s, rad/s²]
  double m = 0, I = 0;                     ///< mass, inertia about the CoM
};

/// The torso's prescribed motion.
struct TorsoMotion {
  PointMotion D;  ///< torso CoM
  double lean = 0, lean_dot = 0, lean_ddot = 0;  ///< forward lean and its rates
};

/// The whole articulated pose at one instant.
struct ArticulatedState {
  LinkMotion shank, thigh, torso, upper_arm, forearm;  ///< forearm includes the hand
  PointMotion ankle, knee, hip, shoulder, elbow, wrist, hand;
  double q[7] = {0, 0, 0, 0, 0, 0, 0};      ///< joint angles J1…J7 [rad]
  double q_dot[7] = {0, 0, 0, 0, 0, 0, 0};  ///< joint rates [rad/s]
  double arm_stretch = 0;  ///< |shoulder → grasp| / reach: 1 is fully stretched
  double leg_stretch = 0;  ///< |ankle → hip| / (shank + thigh)
};

/// Where the kinematics cannot follow: which chain, and why.
struct KinematicsFailure {
  bool failed = false;
  std::string chain;  ///< "legs" or "arms"
  std::string why;
};

/// Motion of a point fixed on a rigid body (position r_b in the body frame).
PointMotion pointOnBody(const PointMotion& origin, double angle, double omega, double alpha,
                        const Vec2& r_b);

/// Legs from a hip motion (ankle fixed above B): fills shank, thigh, knee, q1, q2.
/// @return false (with `failure`) when the hip is out of the legs' reach.
bool solveLegs(const Scenario& s, const PointMotion& hip, ArticulatedState& out,
               KinematicsFailure& failure);

/// Arm from the shoulder motion to a hand target (J7 fixed): fills upper_arm, forearm, elbow,
/// wrist, hand, q5, q6, q7 and arm_stretch. Needs out.torso filled (q5 is relative to it).
bool solveArm(const Scenario& s, const PointMotion& shoulder, const PointMotion& target,
              ArticulatedState& out, KinematicsFailure& failure);

/// The whole pose from the torso motion and a hand target (the preliminary motion).
/// @pre s.has_articulated.
bool solveArticulated(const Scenario& s, const TorsoMotion& torso, const PointMotion& hand_target,
                      ArticulatedState& out, KinematicsFailure& failure);

/// Reach of the arm from J5 to the grasp point with J7 at its fixed angle.
double armReach(const Scenario& s);

}  // namespace dynlift
