#pragma once
/// @file
/// The articulated sagittal robot of the paper's Fig. 3 and the box as a planar Simbody system.
///
/// Planar mapping (project-wide): Σ's x ↦ Simbody X, z ↦ Y, rotations about +Z. The foot is
/// part of Ground (flat on the floor). Mobilizers: Pin J1 (Ground → shank, at the ankle), Pin J2
/// (→ thigh), Pin J3 (→ torso, a rigid waist–chest–head: J4 is constant), Pin J5 (→ upper arm),
/// Pin J6 (→ forearm with the hand: J7 is constant). The box is a Planar body (a Translation
/// body when I_obj = 0, where a Planar one would have a singular mass matrix).
///
/// Impact constraints, disabled until the impact: the grasp (Weld of the box to the hand frame,
/// or Ball for a point box), the arm locks (ConstantSpeed 0 on J5 and J6: the arms are nearly
/// stretched and "do not yield", paper §III-C) and the pendulum pivot (Ball holding the
/// torso's material point at B still: the legs realise the rotation about B, §III-A). The leg
/// joints stay free: they follow the upper body, as the IK makes them do afterwards.
///
/// Two impacts use them (ImpactConstraints): the *held-foot* impact is the physical one, what
/// forward dynamics performs (the grasp and the arm locks engage, the foot stays on the floor,
/// the leg joints are passive during the impulse), so its change of momentum is the floor's
/// impulse on the robot; the *pinned* impact adds the pivot at B that the pendulum plan assumes,
/// and its change of momentum is the floor's and the pivot's impulse together.

#include <Simbody.h>

#include "model/articulated_kinematics.h"
#include "model/scenario.h"
#include "model/zmp.h"

namespace dynlift {

/// Which impact constraints a state enables.
enum class ImpactConstraints {
  none,       ///< none: the free system of the prescribed motion's inverse dynamics
  held_foot,  ///< the grasp and the arm locks: the floor holds the foot, the legs are passive
  pinned      ///< held_foot plus the pivot holding the torso's material point at B still
};

/// The articulated robot and the box as one Simbody system, with the impact constraints.
class ArticulatedModel {
 public:
  /// @param s scenario with the articulated sections.
  /// @param impact the pose at the impact: fixes the grasp frame and the torso's B station.
  /// @pre s.has_articulated.
  ArticulatedModel(const Scenario& s, const ArticulatedState& impact);

  ArticulatedModel(const ArticulatedModel&) = delete;
  ArticulatedModel& operator=(const ArticulatedModel&) = delete;

  /// @return the Simbody system.
  const SimTK::MultibodySystem& system() const { return system_; }
  /// @return its matter subsystem.
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  /// @return g [m/s²].
  double gravity() const { return g_; }

  /// @param impact_constraints which impact constraints to enable.
  /// @return a default state with the impact constraints as asked.
  SimTK::State makeState(ImpactConstraints impact_constraints) const;

  /// The impulse the pivot at B applies to the robot (the torso) in an impact whose
  /// constraint-space impulses are λ (PlasticImpactSolve::lambda, Simbody's sign: the applied
  /// generalized impulse is −Gᵀλ).
  /// @param s the impact state, made by makeState(ImpactConstraints::pinned), realized through
  ///        Stage::Position.
  /// @param lambda the impulses of every enabled constraint.
  /// @return the pivot's impulse on the robot, in Σ [N s].
  Vec2 calcPivotImpulse(const SimTK::State& s, const SimTK::Vector& lambda) const;

  /// Sets Q and U from the kinematics and the box motion (box angle 0 until lifted).
  /// Leaves `s` realized through Stage::Velocity.
  /// @param s the state to set.
  /// @param k the robot's pose and rates.
  /// @param box the box CoM's motion.
  /// @param box_angle the box's rotation [rad].
  /// @param box_omega its rate [rad/s].
  void setState(SimTK::State& s, const ArticulatedState& k, const PointMotion& box, double box_angle,
                double box_omega) const;

  /// The generalized accelerations that the kinematics prescribe.
  /// @param s a state set by setState().
  /// @param k the robot's pose, rates and accelerations.
  /// @param box_acc the box CoM's acceleration [m/s²].
  /// @param box_alpha the box's angular acceleration [rad/s²].
  /// @return u̇.
  SimTK::Vector calcUDot(const SimTK::State& s, const ArticulatedState& k, const Vec2& box_acc,
                         double box_alpha) const;

  /// Each body's CoM acceleration and angular acceleration for the given u̇, from Simbody's
  /// calcBodyAccelerationFromUDot, as the ZMP of model/zmp.h reads them.
  /// @param s a realized state.
  /// @param udot the generalized accelerations.
  /// @return each body's motion; order: shank, thigh, torso, upper arm, forearm, box.
  std::vector<BodyMotion> calcBodyAccelerations(const SimTK::State& s, const SimTK::Vector& udot) const;

  // Points and angles read back from Simbody (forward kinematics), each from a realized state.
  /// @param s a state realized through Stage::Position. @return the torso CoM D [m].
  Vec2 findTorsoCoM(const SimTK::State& s) const;
  /// @param s a state realized through Stage::Position. @return the torso's rotation [rad].
  double findTorsoAngle(const SimTK::State& s) const;
  /// @param s a state realized through Stage::Position. @return the grasp point on the hand [m].
  Vec2 findHandPoint(const SimTK::State& s) const;
  /// @param s a state realized through Stage::Position. @return the box CoM [m].
  Vec2 findBoxCoM(const SimTK::State& s) const;
  /// @param s a state realized through Stage::Position. @return the box's rotation [rad].
  double findBoxAngle(const SimTK::State& s) const;
  /// @param s a state realized through Stage::Velocity.
  /// @return ω of the torso, a rigid part of the upper body after the impact [rad/s].
  double findTorsoOmega(const SimTK::State& s) const;
  /// @param s a state realized through Stage::Velocity.
  /// @return the velocity of the torso's material point that is at B at the impact (the
  ///         pivot's station): zero after an impact the pendulum about B can follow [m/s].
  Vec2 findPivotVelocity(const SimTK::State& s) const;
  /// Linear momentum and angular momentum about B (Ground origin) of everything.
  /// @param s a state realized through Stage::Velocity.
  /// @param p set to the linear momentum [kg m/s].
  /// @param L_B set to the angular momentum about B [kg m²/s].
  void calcMomentum(const SimTK::State& s, Vec2& p, double& L_B) const;
  /// Mass properties of torso + arms + box (the post-impact rigid upper body).
  /// @param s a state realized through Stage::Position.
  /// @param m set to its mass [kg].
  /// @param com set to its CoM [m].
  /// @param I_B set to its inertia about B [kg m²].
  void calcUpperBodyMassProperties(const SimTK::State& s, double& m, Vec2& com, double& I_B) const;

  /// @return true when the box is a point mass (a Translation body, I_obj = 0).
  bool pointBox() const { return point_box_; }

 private:
  double g_;
  bool point_box_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody::Pin shank_, thigh_, torso_, upper_arm_, forearm_;
  SimTK::MobilizedBody box_;
  SimTK::Vec3 hand_in_forearm_;
  SimTK::Vec3 B_in_torso_;  // the torso's material point at B at the impact, in the torso frame
  std::vector<SimTK::Constraint> impact_constraints_;  // grasp, lock J5, lock J6, pivot (last)
};

}  // namespace dynlift
