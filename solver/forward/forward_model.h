#pragma once
/// @file
/// The lift in forward dynamics: the articulated robot of the paper's Fig. 3 standing on a free
/// foot, holding a free box, both on a floor with unilateral frictional contacts.
///
/// Planar mapping (project-wide): Σ's x ↦ Simbody X, z ↦ Y, rotations about +Z; forces in N in
/// Σ, x forward, z up; a contact's normal force \f$N \ge 0\f$ pushes the body up, its friction
/// \f$F_t\f$ is the floor's force on the body along +x.
///
/// Tree: Ground → foot (Planar: \f$\theta_f, x_f, z_f\f$; frame origin at B on the sole) → shank
/// (Pin J1 at the ankle) → thigh (Pin J2) → torso (Pin J3; J4 is rigid) → upper arm (Pin J5)
/// → forearm with hand (Pin J6; J7 is rigid) → box (Pin at the grasp point, the box frame at
/// its CoM C). The hand holds the box at C from the start; before the impact the box may turn
/// in the hand (the plan keeps it level while the forearm turns), at the impact the grasp
/// locks with J5 and J6 (paper §III-C: the stretched arm "does not yield").
///
/// Contacts at the heel \f$S_h\f$, the toe \f$S_t\f$ (μ_foot) and the box's two base corners
/// (μ_obj):
/// - *compliant*: Hunt–Crossley spheres of radius r on a half-space (Simbody's
///   CompliantContactSubsystem), normal force
///   \f$N = \tfrac43 E^* \sqrt{r}\,\delta^{3/2}(1 + \tfrac32 c\,\dot\delta)\f$ and a Stribeck
///   friction with transition velocity \f$v_t\f$; the lock is a stiff damped joint stop
///   \f$\tau = -k (q - q_{lock}) - c\,\dot q\f$ on J5, J6 and the grasp, engaged at t_f/2.
/// - *rigid*: Simbody's PointPlaneContact (unilateral, Coulomb, restitution 0), advanced by
///   SemiExplicitEulerTimeStepper with the PGS impulse solver. The lock's plastic impact
///   (applyUnilateralLockImpact()) is one PGS solve of ConstantSpeed 0 on J5, J6 and the grasp
///   (unconditional) with the stepper's own contacts near the floor (unilateral, frictional:
///   each holds, slides or releases); after it the three mobilizers are locked (holdLock()),
///   since the stepper passes no bilateral constraint to its impulse solver.
///
/// The foot: mass legs.foot_mass, CoM at (0, ankle_height/2), inertia of a uniform block
/// \f$m (L^2 + h^2)/12\f$ with L = toe − heel, h = ankle_height (*assumed*: the scenario gives
/// none). The box: object.inertia, or when it is 0 (the paper's point mass, singular for a
/// body that can turn) that of a uniform block \f$m (d_{obj}^2 + (2 z_c)^2)/12\f$ whose centre
/// is the CoM (*assumed*), see forwardBoxInertia().

#include <array>
#include <functional>
#include <memory>

#include <Simbody.h>

#include "model/articulated_kinematics.h"
#include "model/scenario.h"

namespace dynlift {

/// How the floor contacts and the arm lock are modelled (see the file comment).
enum class ContactModel {
  compliant,  ///< Hunt–Crossley spheres and a stiff damped joint stop: the validated lift model
  rigid       ///< PointPlaneContact on the time-stepper, a PGS plastic lock impact, then locked mobilizers
};
/// @param model the contact model.
/// @return its name as the summary writes it: "compliant" or "rigid".
const char* toString(ContactModel model);

/// What the model contains (the passive tests switch parts off).
struct ForwardModelOptions {
  ContactModel contact = ContactModel::compliant;  ///< floor contact and arm lock model
  bool gravity = true;   ///< false: no gravity (passive tests)
  bool contacts = true;  ///< false: no floor contacts (passive tests); the lock is then the joint stop
};

/// The box inertia the forward model uses about the CoM.
/// @param s the scenario (object.inertia, object.mass, object.base_length, object.grasp).
/// @return object.inertia, or when it is 0 that of a uniform block about its centre [kg m²].
double forwardBoxInertia(const Scenario& s);

/// The four contact points, in this order everywhere.
enum ContactPoint {
  kHeel = 0,     ///< the foot's heel S_h
  kToe = 1,      ///< the foot's toe S_t
  kBoxNear = 2,  ///< the box's base corner nearer the robot (edge 1)
  kBoxFar = 3    ///< the box's base corner farther from the robot (edge 2, S_b)
};
/// Number of contact points (the size of every per-contact array).
constexpr int kNumContacts = 4;
/// PGS convergence of the lock impact: the RMS of the enforced rows' velocity error [m/s, rad/s].
/// Far below the stepper's own 1e-6 (its per-step solve), so the impact's identities hold to
/// rounding of the momenta (the test's 1e-9), yet reachable in a few hundred sweeps.
constexpr double kLockImpactPgsTol = 1e-12;
/// PGS sweeps allowed for the lock impact (reported through LockImpact::solver_converged).
constexpr int kLockImpactPgsIterations = 100000;
/// The five actuated joints J1, J2, J3, J5, J6 and the grasp pin, in this order everywhere.
constexpr int kNumActuated = 5;

/// One contact's force on the body, in Σ.
struct ContactForce2 {
  double normal = 0;    ///< N ≥ 0, up [N]
  double friction = 0;  ///< along +x [N]
};

/// The Simbody system of the forward lift: robot, foot and box on the floor (see the file comment).
class ForwardModel {
 public:
  /// Builds the system and realizes its topology.
  /// @param s the scenario: robot, links, object and the [contact] parameters.
  /// @param options which contact model, and whether gravity and contacts are present.
  /// @pre s.has_articulated.
  ForwardModel(const Scenario& s, const ForwardModelOptions& options);
  ForwardModel(const ForwardModel&) = delete;
  ForwardModel& operator=(const ForwardModel&) = delete;
  ~ForwardModel();

  /// @return the multibody system, for integrators and steppers.
  const SimTK::MultibodySystem& system() const { return system_; }
  /// @return the matter subsystem, for mass, momentum and constraint queries.
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  /// @return the options the model was built with.
  const ForwardModelOptions& options() const { return options_; }

  /// A state from J1, J2, J3, J5, J6 angles and rates: the foot flat at B and at rest, the box
  /// level (its grasp pin turns against the forearm), realized through Stage::Velocity.
  /// @param q J1, J2, J3, J5, J6 Pin angles [rad].
  /// @param u their rates [rad/s].
  /// @return the new state.
  SimTK::State makeState(const std::array<double, kNumActuated>& q, const std::array<double, kNumActuated>& u) const;

  /// Pin coordinates of J1, J2, J3, J5, J6 and the grasp (relative angles, counter-clockwise).
  /// @param s a state realized through Stage::Position or later.
  /// @return the six angles [rad].
  std::array<double, 6> getJointQ(const SimTK::State& s) const;
  /// Rates of the Pin coordinates of getJointQ().
  /// @param s a state realized through Stage::Velocity or later.
  /// @return the six rates [rad/s].
  std::array<double, 6> getJointU(const SimTK::State& s) const;
  /// The joint torques of the controller (held until set again). Invalidates Stage::Dynamics.
  /// @param s the state to change.
  /// @param tau torques at J1, J2, J3, J5, J6 [N m].
  void setJointTorques(SimTK::State& s, const std::array<double, kNumActuated>& tau) const;
  /// The held torques of setJointTorques() (not those of the joint law).
  /// @param s the state.
  /// @return torques at J1, J2, J3, J5, J6 [N m].
  std::array<double, kNumActuated> getJointTorques(const SimTK::State& s) const;

  /// A continuous joint controller, evaluated by every force evaluation of the integrator
  /// (added to the held torques of setJointTorques()): τ(t, q, u) for J1, J2, J3, J5, J6.
  using JointLaw = std::function<std::array<double, kNumActuated>(double, const std::array<double, kNumActuated>&,
                                                                  const std::array<double, kNumActuated>&)>;
  /// Installs the joint law for all later force evaluations (an empty law applies none).
  /// @param law τ(t [s], q [rad], u [rad/s]) [N m] at J1, J2, J3, J5, J6.
  void setJointLaw(JointLaw law) const;

  /// Engages the arm lock (J5, J6, grasp) at the present joint angles: the compliant joint stop,
  /// or the rigid ConstantSpeed constraints (then call applyUnilateralLockImpact() or
  /// applyLockImpact(), which leave the mobilizers locked).
  /// @param s the state to lock; its Stage::Model is invalidated for the rigid model.
  void engageLock(SimTK::State& s) const;
  /// @param s the state.
  /// @return whether engageLock() has engaged the arm lock in `s`.
  bool isLocked(const SimTK::State& s) const;

  /// The rigid lock's plastic impact, as applyUnilateralLockImpact() or applyLockImpact() found it.
  struct LockImpact {
    std::array<ContactForce2, kNumContacts> impulse;  ///< floor impulse on each body [N s]
    std::array<bool, kNumContacts> active{};  ///< the contact carries impulse (held or slid)
    bool friction_cone_holds = true;  ///< |λ_t| ≤ μ λ_n at every contact
    double kkt_max_difference = 0;    ///< sticking solve: against a dense KKT solve from calcM, calcG; PGS: 0
    double residual = 0;              ///< PGS: max velocity error left on the locks and held contacts; sticking: 0
    bool solver_converged = true;     ///< PGS: reached kLockImpactPgsTol; sticking: true
    SimTK::Vector u_pre;   ///< generalized speeds before the impact
    SimTK::Vector u_post;  ///< generalized speeds after the impact
  };
  /// The rigid lock's plastic impact through the time-stepper's impulse solver: one PGS solve
  /// (Simbody's PGSImpulseSolver, as SemiExplicitEulerTimeStepper uses it) of
  /// \f$G M^{-1} G^T \pi = G u^-\f$ with the three locks unconditional and every PointPlaneContact
  /// within `contact_tol` of the floor unilateral with Coulomb friction (μ_foot or μ_obj,
  /// restitution 0): the solver decides which contacts hold, slide or release; then
  /// \f$u^+ = u^- - M^{-1} G^T \pi\f$ and the mobilizers are locked (holdLock()).
  /// @param s the state, after engageLock() on the rigid model with contacts; left with the
  ///        post-impact speeds and locked mobilizers, realized through Stage::Velocity.
  /// @param contact_tol a contact point at most this high above the floor takes part [m].
  /// @param transition_velocity the solver's rolling-to-sliding speed, the stepper's [m/s].
  /// @return the impulses, the contacts that carry impulse, the residual and convergence.
  LockImpact applyUnilateralLockImpact(SimTK::State& s, double contact_tol, double transition_velocity) const;
  /// The rigid lock's plastic impact with sticking contacts, the reference for
  /// applyUnilateralLockImpact(): the enabled constraints are the three locks and, for every
  /// contact point within `contact_tol` of the floor, a sticking contact (PointInPlane normal,
  /// NoSlip1D tangential). A contact whose normal impulse would pull is dropped and the impulse
  /// solved again (largest pull first); friction is checked, not enforced. Each solve is
  /// Simbody's: solveForConstraintImpulses, multiplyByGTranspose, multiplyByMInv.
  /// @param s the state, after engageLock() on the rigid model; left with the post-impact
  ///        speeds and locked mobilizers, realized through Stage::Velocity.
  /// @param hold_foot keep the foot's contacts as bilateral (the comparison with a held foot).
  /// @param contact_tol a contact point at most this high above the floor takes part [m].
  /// @return the impulses, the active set and the checks.
  LockImpact applyLockImpact(SimTK::State& s, bool hold_foot, double contact_tol) const;

  /// The largest step at which a controller evaluated once per step stays stable while the
  /// foot is off the floor. Its velocity feedback is \f$\hat M K_d \dot e\f$ with \f$\hat M\f$
  /// the fixed-foot joint inertia; on a free foot the joints respond through the free-foot
  /// inertia \f$M_{free}\f$ (the foot and the grasp pin eliminated), so one explicit step
  /// multiplies the rate error by \f$1 - h K_d \mu\f$ per mode, μ the generalized eigenvalues
  /// of \f$(\hat M, M_{free})\f$, and stays stable for \f$h < 2 / (K_d \mu_{max})\f$.
  /// @param s a state realized through Stage::Position or later (locked mobilizers left out).
  /// @param kd the controller's velocity gain control.kd [1/s].
  /// @return the bound [s].
  double calcFreeFootStepBound(const SimTK::State& s, double kd) const;

  /// Contact point heights above the floor (sphere bottoms for the compliant model) [m] and
  /// their x [m].
  /// @param s a state realized through Stage::Position or later.
  /// @return heights in ContactPoint order [m]; negative: a compliant sphere's penetration.
  std::array<double, kNumContacts> calcContactHeights(const SimTK::State& s) const;
  /// @param s a state realized through Stage::Position or later.
  /// @return x of the contact points (sphere centres) in ContactPoint order [m].
  std::array<double, kNumContacts> calcContactX(const SimTK::State& s) const;
  /// Velocities of the contact points (sphere centres) in Σ.
  /// @param s a state realized through Stage::Velocity or later.
  /// @return (ẋ, ż) of each contact point in ContactPoint order [m/s].
  std::array<Vec2, kNumContacts> calcContactVelocities(const SimTK::State& s) const;
  /// Compliant contact forces at the present state.
  /// @pre compliant; realized through Dynamics.
  /// @param s the state.
  /// @return the floor's force on each body in ContactPoint order [N]; zeros without compliant contacts.
  std::array<ContactForce2, kNumContacts> getCompliantForces(const SimTK::State& s) const;
  /// What calcRigidForces() needs of the state at the start of a step, taken before the step
  /// so that the state need not be copied: \f$M\f$, \f$u_0\f$, the bias
  /// \f$c - f_{applied}\f$, and the force directions of the contacts within `contact_tol` and of
  /// the locks.
  struct RigidStepStart {
    SimTK::Matrix M;          ///< mass matrix at the start [kg, kg m, kg m²]
    SimTK::Vector u0;         ///< generalized speeds at the start
    SimTK::Vector bias;       ///< \f$c - f_{applied}\f$: the residual force at \f$\dot u = 0\f$
    SimTK::Matrix A;          ///< one column per unknown force: \f$J_i^T\f$ rows normal, tangent; the locks' unit columns
    std::vector<int> owner;   ///< per column: contact index × 2 + (0 normal, 1 tangent); −1 a lock
  };
  /// @param s0 the state at the start of the step; realized through Stage::Dynamics here.
  /// @param contact_tol a contact point at most this high above the floor may carry force [m].
  /// @return the start of the step for calcRigidForces().
  RigidStepStart calcRigidStepStart(const SimTK::State& s0, double contact_tol) const;
  /// Floor forces inferred over one rigid step from u₀ to u₁ (duration h): the least-squares,
  /// minimum-norm split of \f$M\dot u + c - f_{applied} = \sum_i J_i^T f_i + G_{lock}^T\lambda\f$
  /// over the contacts within the start's `contact_tol` (with a statically indeterminate loop,
  /// foot and box both down, the split is the minimum-norm one).
  /// @param start calcRigidStepStart() of the state at the start of the step.
  /// @param u1 the generalized speeds at the end of the step.
  /// @param h the step's duration [s].
  /// @return the floor's force on each body in ContactPoint order [N].
  std::array<ContactForce2, kNumContacts> calcRigidForces(const RigidStepStart& start, const SimTK::Vector& u1,
                                                          double h) const;

  /// Foot pose in Σ: its frame origin B on the sole and its pitch.
  /// @param s a state realized through Stage::Position or later.
  /// @return (x [m], z [m], θ [rad]).
  std::array<double, 3> getFootPose(const SimTK::State& s) const;
  /// Box pose in Σ: its CoM C and its pitch.
  /// @param s a state realized through Stage::Position or later.
  /// @return (x [m], z [m], θ [rad]).
  std::array<double, 3> getBoxPose(const SimTK::State& s) const;
  /// CoM of torso + arms + box.
  /// @param s a state realized through Stage::Position or later.
  /// @return (x, z) in Σ [m].
  Vec2 calcUpperBodyCoM(const SimTK::State& s) const;
  /// CoM of the whole system (robot and box).
  /// @param s a state realized through Stage::Position or later.
  /// @return (x, z) in Σ [m].
  Vec2 calcSystemCoM(const SimTK::State& s) const;
  /// Linear momentum and angular momentum about the Ground origin B.
  /// @param s a state realized through Stage::Velocity or later.
  /// @param p receives the linear momentum (x, z) [kg m/s].
  /// @param L_B receives the angular momentum about B, counter-clockwise [kg m²/s].
  void calcMomentum(const SimTK::State& s, Vec2& p, double& L_B) const;
  /// Total energy: kinetic, gravity, and the compliant contacts' and lock's potential.
  /// @param s the state; realized through Stage::Dynamics here.
  /// @return the energy [J].
  double calcEnergy(const SimTK::State& s) const;
  /// @return robot mass plus box mass [kg].
  double totalMass() const;

  /// @return the foot's mobilized body (Planar on Ground).
  const SimTK::MobilizedBody& foot() const { return foot_; }
  /// @return the box's mobilized body (Pin at the grasp point).
  const SimTK::MobilizedBody& box() const { return box_; }

 private:
  class LockForce;
  class LawForce;
  Scenario s_;
  ForwardModelOptions options_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::unique_ptr<SimTK::ContactTrackerSubsystem> tracker_;
  std::unique_ptr<SimTK::CompliantContactSubsystem> compliant_;
  SimTK::MobilizedBody::Planar foot_;
  SimTK::MobilizedBody::Pin shank_, thigh_, torso_, upper_arm_, forearm_, box_;
  SimTK::Force::DiscreteForces torques_;
  LockForce* lock_force_ = nullptr;  // owned by the force subsystem
  LawForce* law_force_ = nullptr;    // owned by the force subsystem
  std::vector<SimTK::Constraint> locks_;            // rigid: ConstantSpeed on J5, J6, grasp
  std::vector<SimTK::Constraint> impact_normal_, impact_tangent_;  // one per contact point
  std::array<SimTK::Vec3, kNumContacts> station_;   // contact points (sphere centres) on their body
  double radius_ = 0;                               // sphere radius (0 for rigid)
  double box_inertia_ = 0;
  const SimTK::MobilizedBody& contactBody(int i) const;
  // After a rigid lock impact: the ConstantSpeed locks off, J5, J6 and the grasp locked at u = 0.
  void holdLock(SimTK::State& s) const;
  const SimTK::MobilizedBody& joint(int i) const;
};

}  // namespace dynlift
