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

#include <Simbody.h>

#include "model/articulated_kinematics.h"
#include "model/scenario.h"

namespace dynlift {

class ArticulatedModel {
 public:
  /// @param s scenario with the articulated sections.
  /// @param impact the pose at the impact: fixes the grasp frame and the torso's B station.
  /// @pre s.has_articulated.
  ArticulatedModel(const Scenario& s, const ArticulatedState& impact);

  ArticulatedModel(const ArticulatedModel&) = delete;
  ArticulatedModel& operator=(const ArticulatedModel&) = delete;

  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  double gravity() const { return g_; }

  /// A default state with the impact constraints as asked.
  SimTK::State makeState(bool impact_constraints) const;

  /// Sets Q and U from the kinematics and the box motion (box angle 0 until lifted).
  /// Leaves `s` realized through Stage::Velocity.
  void setState(SimTK::State& s, const ArticulatedState& k, const PointMotion& box, double box_angle,
                double box_omega) const;

  /// The generalized accelerations that the kinematics prescribe.
  SimTK::Vector calcUDot(const SimTK::State& s, const ArticulatedState& k, const Vec2& box_acc,
                         double box_alpha) const;

  /// Each body's CoM acceleration and angular acceleration for the given u̇, from Simbody's
  /// calcBodyAccelerationFromUDot. Order: shank, thigh, torso, upper arm, forearm, box.
  struct BodyAcceleration {
    double m, I;
    Vec2 com, com_acc;
    double alpha;
  };
  std::vector<BodyAcceleration> calcBodyAccelerations(const SimTK::State& s,
                                                      const SimTK::Vector& udot) const;

  /// Joint angles and torso / hand / box points read back from Simbody (forward kinematics).
  Vec2 findTorsoCoM(const SimTK::State& s) const;
  double findTorsoAngle(const SimTK::State& s) const;
  Vec2 findHandPoint(const SimTK::State& s) const;
  Vec2 findBoxCoM(const SimTK::State& s) const;
  double findBoxAngle(const SimTK::State& s) const;
  /// ω of the torso, a rigid part of the upper body after the impact.
  double findTorsoOmega(const SimTK::State& s) const;
  /// Linear momentum and angular momentum about B (Ground origin) of everything.
  void calcMomentum(const SimTK::State& s, Vec2& p, double& L_B) const;
  /// Mass, CoM and inertia about B of torso + arms + box (the post-impact rigid upper body).
  void calcUpperBodyMassProperties(const SimTK::State& s, double& m, Vec2& com, double& I_B) const;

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
  std::vector<SimTK::Constraint> impact_constraints_;
};

}  // namespace dynlift
