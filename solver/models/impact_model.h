#pragma once

/// @file
/// The grasp impact of Arisumi et al. (ICRA 2007, §III-A; conventions §5) as a planar Simbody
/// multibody system: the robot (all of its mass on the torso) hits the resting object with its
/// hand, and the grasp welds the two into one rigid body. solver/impact/impact.h computes the
/// impulses on this system with Simbody's constraint machinery; this file only builds the
/// system and places it for one scenario.
///
/// Planar mapping, as everywhere in the project: Σ's x ↦ Simbody X, Σ's z ↦ Simbody Y,
/// rotations about +Z. Simbody's Z components of a cross product and of an angular momentum
/// are then the planar ones of conventions §1 (\f$a \times b = a_x b_z - a_z b_x\f$,
/// counter-clockwise positive), so they are read off without a sign change.

#include <array>

#include <Eigen/Core>
#include <Simbody.h>

namespace dynlift {

/// Everything ImpactModel needs to know about one scenario at the impact instant, in Σ
/// (SI units). Velocities are not here: they only touch Stage::Velocity and are set per solve
/// with ImpactModel::setPreImpactVelocity().
struct ImpactModelParameters {
  double m_rob = 0;            ///< Robot (torso) mass [kg], > 0.
  double I_rob = 0;            ///< Torso inertia about its CoM D [kg m²], > 0.
  double m_obj = 0;            ///< Object mass [kg], > 0.
  double I_obj = 0;            ///< Object inertia about its CoM C [kg m²], ≥ 0.
  Eigen::Vector2d D{0, 0};     ///< Torso CoM at impact [m].
  Eigen::Vector2d C{0, 0};     ///< Object CoM = grasp point at impact [m].
  double torso_pitch = 0;      ///< Orientation of the torso frame [rad]; has no dynamic effect.

  /// @param o other parameters. @return true when every field is exactly equal.
  bool operator==(const ImpactModelParameters& o) const {
    return m_rob == o.m_rob && I_rob == o.I_rob && m_obj == o.m_obj && I_obj == o.I_obj &&
           D == o.D && C == o.C && torso_pitch == o.torso_pitch;
  }
  /// @param o other parameters. @return !(*this == o).
  bool operator!=(const ImpactModelParameters& o) const { return !(*this == o); }
};

/// The planar Simbody system of the grasp impact.
///
/// Bodies (both mobilized directly from Ground):
/// - torso: MobilizedBody::Planar, mass \f$m_{rob}\f$, central inertia \f$I_{rob}\f$. Its body
///   frame has its origin at the body point that coincides with B at the impact instant (so
///   the foot constraint and the foot velocity query use station 0 whatever the scenario); its
///   mobilizer frame M sits at the CoM D, so the generalized coordinates and speeds are
///   \f$q = (\theta_{pitch}, D_x, D_z)\f$ and \f$u = (\omega_{rob}, v_{Dx}, v_{Dz})\f$ directly.
/// - object, one of two kinds fixed at construction:
///   - ObjectKind::kRigid (\f$I_{obj} > 0\f$): MobilizedBody::Planar at C, grasped by a
///     Constraint::Weld between a hand frame fixed on the torso at C and the object frame.
///   - ObjectKind::kPoint (\f$I_{obj} = 0\f$): a Planar object with zero rotational inertia has
///     a singular mass matrix M (its spin has no inertia) and Simbody's \f$M^{-1}\f$ operators
///     return NaN, so the point mass rides on a MobilizedBody::Translation at C instead and is
///     grasped by a Constraint::Ball between the hand station and the object origin. That is
///     the same physics: welding a point mass only pins its position, since it has no
///     rotational inertia to take a torque. (The Translation's out-of-plane Z speed is 0
///     before the impact and held to the planar hand's by the Ball's Z row after it.)
/// Constraints, all disabled by default and enabled only in the state that needs them:
/// - the grasp (Weld or Ball, as above);
/// - the foot: a Constraint::Ball between the Ground origin B and the torso body point at B,
///   which holds that point still (the pinned impact of conventions §5).
///
/// Three states are kept, one per ConstraintSet, each realized through Stage::Position for the
/// current parameters when first asked for. A velocity change only invalidates Stage::Velocity,
/// so repeated solves for one scenario cost two Velocity realizations each.
///
/// Mass properties are Topology-stage in Simbody 3.7 (MobilizedBody::getBodyMassProperties()
/// reads the State, but there is no public setter: the rigid-body nodes copy the defaults at
/// realizeTopology()), and the hand frame of a Weld is Topology-stage as well. configure()
/// therefore changes the defaults of the existing bodies and constraints and re-realizes the
/// topology, but only when the parameters changed, which is cheaper than building a new
/// System; a velocity-only change costs nothing here. Putting the torso frame origin at B is
/// what keeps the foot constraint's stations fixed: a Ball station is Instance-stage, and
/// moving it would add an Instance realization to every scenario change.
class ImpactModel {
 public:
  /// Which object body the system carries; see the class comment.
  enum class ObjectKind {
    kRigid,  ///< I_obj > 0: a Planar object welded to the hand.
    kPoint   ///< I_obj = 0: a Translation object held by a Ball.
  };

  /// Which constraints are enabled in a state.
  enum class ConstraintSet {
    kNone = 0,          ///< Pre-impact: torso and object move independently.
    kGrasp = 1,         ///< Free impact: grasp only.
    kGraspAndFoot = 2,  ///< Pinned impact: grasp and foot.
  };

  /// Builds the system; the parameters are a placeholder until configure().
  /// @param kind the object body it carries.
  explicit ImpactModel(ObjectKind kind);

  ImpactModel(const ImpactModel&) = delete;
  ImpactModel& operator=(const ImpactModel&) = delete;

  /// @return the object body this system carries.
  ObjectKind object_kind() const { return kind_; }

  /// Places the system for one scenario. Rebuilds the topology (and invalidates every state
  /// returned so far) only if `p` differs from the current parameters.
  /// @param p The scenario.
  /// @pre All fields finite; m_rob, I_rob, m_obj > 0; I_obj > 0 for kRigid, I_obj == 0 for
  ///      kPoint.
  /// @throws std::invalid_argument if a precondition fails.
  /// @return true if the topology was rebuilt.
  bool configure(const ImpactModelParameters& p);

  /// @return whether configure() has succeeded at least once.
  bool configured() const { return configured_; }

  /// @return the parameters of the last successful configure().
  const ImpactModelParameters& parameters() const { return params_; }

  /// The state with `which` constraints enabled, realized through Stage::Position for the
  /// current parameters (on first use after a rebuild); its speeds are whatever the last user
  /// left there.
  /// @param which the constraints enabled in it.
  /// @return the state, owned by this model.
  /// @pre configure() has been called.
  /// @throws std::logic_error if it has not.
  SimTK::State& updState(ConstraintSet which);

  /// Sets the pre-impact speeds in `state`: torso CoM velocity v_D and angular velocity
  /// ω_rob, object at rest. Invalidates Stage::Velocity only.
  /// @param state A state of this model (from updState()).
  /// @param v_D Torso CoM velocity in Σ [m/s].
  /// @param omega_rob Torso angular velocity [rad/s], counter-clockwise positive.
  /// @pre v_D and omega_rob finite (not checked here; ImpactSolver checks).
  void setPreImpactVelocity(SimTK::State& state, const Eigen::Vector2d& v_D,
                            double omega_rob) const;

  /// @return the Simbody system.
  const SimTK::MultibodySystem& system() const { return system_; }
  /// @return its matter subsystem.
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  /// @return the torso body.
  const SimTK::MobilizedBody& torso() const { return torso_; }
  /// @return the object body (Planar for kRigid, Translation for kPoint).
  const SimTK::MobilizedBody& object() const { return object_; }
  /// @return the grasp: a Constraint::Weld (kRigid) or Constraint::Ball (kPoint).
  const SimTK::Constraint& grasp() const { return grasp_; }
  /// @return the foot constraint: a Ball holding the torso's point at B still.
  const SimTK::Constraint::Ball& foot() const { return foot_; }

  /// @return the number of topology rebuilds so far (for tests and benchmarks).
  int topology_rebuilds() const { return topology_rebuilds_; }

 private:
  void rebuildTopology();

  ObjectKind kind_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::MobilizedBody::Planar torso_;
  SimTK::MobilizedBody::Planar object_rigid_;       // valid for kRigid only
  SimTK::MobilizedBody::Translation object_point_;  // valid for kPoint only
  SimTK::MobilizedBody object_;                     // whichever of the two is in use
  SimTK::Constraint::Weld weld_;        // valid for kRigid only
  SimTK::Constraint::Ball ball_grasp_;  // valid for kPoint only
  SimTK::Constraint grasp_;             // whichever of the two is in use
  SimTK::Constraint::Ball foot_;

  ImpactModelParameters params_;
  bool configured_ = false;
  int topology_rebuilds_ = 0;
  std::array<SimTK::State, 3> states_;
  std::array<bool, 3> state_valid_{{false, false, false}};
};

}  // namespace dynlift
