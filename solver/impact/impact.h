#pragma once

/// @file
/// The grasp impact of Arisumi et al. (ICRA 2007, §III-A), solved by Simbody: the robot torso
/// hits the resting object, the grasp welds them into one rigid body (a perfectly plastic
/// impact), either with no external impulse (free impact) or with the foot holding the body's
/// point at B still (pinned impact). Conventions §5 states what this must reproduce; the
/// closed forms there are what tests/impact_test.cc checks these numbers against, and nothing
/// here evaluates them.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "solver/models/impact_model.h"
#include "solver/impact/plastic_impact.h"

namespace dynlift {

/// One impact scenario, in the sagittal frame Σ (origin B, x forward, z up, conventions §1),
/// SI units, angles counter-clockwise positive. The object is at rest before the impact.
struct ImpactInput {
  double m_rob = 0;              ///< Robot mass [kg], all of it on the torso; > 0.
  double I_rob = 0;              ///< Torso inertia about its CoM D [kg m²]; > 0.
  double m_obj = 0;              ///< Object mass [kg]; > 0.
  double I_obj = 0;              ///< Object inertia about its CoM C [kg m²]; ≥ 0 (0 = point).
  Eigen::Vector2d D{0, 0};       ///< Torso CoM at impact [m].
  Eigen::Vector2d C{0, 0};       ///< Object CoM = grasp point at impact [m].
  Eigen::Vector2d v_D{0, 0};     ///< Pre-impact torso CoM velocity [m/s].
  double omega_rob = 0;          ///< Pre-impact torso angular velocity [rad/s].
  double torso_pitch = 0;        ///< Orientation of the torso frame [rad]; only cosmetic.
};

/// Mass properties of torso + object as one body, measured by Simbody
/// (calcSystemMass, calcSystemMassCenterLocationInGround, calcSystemCentralInertiaInGround,
/// calcSystemMassPropertiesInGround: B is the Ground origin).
struct MassProperties {
  double m_all;        ///< \f$m_{rob} + m_{obj}\f$ [kg].
  Eigen::Vector2d A;   ///< Whole-body CoM [m].
  double I_all;        ///< Inertia about A [kg m²].
  double I_allB;       ///< Inertia about B [kg m²].
};

/// Free impact: grasp only, no external impulse. "pre" is just before, "post" just after.
struct FreeImpact {
  Eigen::Vector2d v_A;                  ///< Post-impact CoM velocity [m/s].
  double omega;                         ///< Post-impact angular velocity [rad/s].
  Eigen::Vector2d v_B;                  ///< Post-impact velocity of the body point at B [m/s].
  Eigen::Vector2d linear_momentum_pre;  ///< [kg m/s].
  Eigen::Vector2d linear_momentum_post; ///< [kg m/s].
  double angular_momentum_A_pre;        ///< About the (fixed) point A [kg m²/s].
  double angular_momentum_A_post;       ///< [kg m²/s].
  double L_B_pre;                       ///< About B [kg m²/s].
  double L_B_post;                      ///< [kg m²/s].
  Eigen::Vector2d hand_impulse;         ///< Impulse the hand applies to the object [N s].
  double kinetic_energy_pre;            ///< [J].
  double kinetic_energy_post;           ///< [J].
  double constraint_error_post;         ///< max |G u⁺| left in the grasp equations [m/s, rad/s].
  double kkt_max_difference;            ///< max |u⁺(Simbody) − u⁺(dense KKT)|; NaN if skipped.
};

/// Pinned impact: grasp plus the foot holding the body point at B still.
struct PinnedImpact {
  double omega;                         ///< Post-impact angular velocity ω_pin [rad/s].
  double L_B_pre;                       ///< Angular momentum about B [kg m²/s].
  double L_B_post;                      ///< [kg m²/s].
  Eigen::Vector2d linear_momentum_pre;  ///< [kg m/s].
  Eigen::Vector2d linear_momentum_post; ///< [kg m/s].
  Eigen::Vector2d foot_impulse;         ///< J_B: impulse the foot/ground applies to the robot [N s].
  Eigen::Vector2d hand_impulse;         ///< Impulse the hand applies to the object [N s].
  double kinetic_energy_pre;            ///< [J].
  double kinetic_energy_post;           ///< [J].
  Eigen::Vector2d v_B_post;             ///< Post-impact velocity of the body point at B [m/s].
  Eigen::Vector2d v_A;                  ///< Post-impact CoM velocity [m/s].
  double constraint_error_post;         ///< max |G u⁺| left in grasp + foot equations [m/s, rad/s].
  double kkt_max_difference;            ///< max |u⁺(Simbody) − u⁺(dense KKT)|; NaN if skipped.
};

/// Options of ImpactSolver.
struct ImpactSolverOptions {
  /// Cross-check every impulse solve against a dense KKT solve built from Simbody's calcM and
  /// calcG (reported as kkt_max_difference). It costs about as much as the solve, so
  /// benchmarks turn it off.
  bool cross_check_kkt = true;
  /// How W = G M⁻¹ Gᵀ (the Schur complement of the impact's KKT system) is factored.
  /// true (default): form W with calcProjectedMInv and factor it with SimTK::FactorQTZ at the
  /// rank tolerance solveForConstraintImpulses uses (impulseRankTolerance()) — the two steps
  /// that function takes — once per scenario and constraint set, then only back-substitute per
  /// solve. W depends on q and the mass properties only (holonomic, scleronomic constraints),
  /// which configure() fixes per scenario, not on the pre-impact speeds. false: every solve
  /// calls SimbodyMatterSubsystem::solveForConstraintImpulses, which forms W again (m columns
  /// of O(n) operators, most of a solve) and factors it. Both give the same numbers to the bit
  /// (tests/impact_test.cc checks it on random scenarios and velocities); `false` is the
  /// reference path.
  bool reuse_factorization = true;
  /// How many scenarios keep a System of their own (least recently used is re-placed when
  /// full; ≥ 1). A scenario change on a kept System costs a topology realization (Simbody 3.7
  /// keeps mass properties at Stage::Topology); coming back to a scenario that
  /// still has its System costs nothing.
  int max_scenarios = 8;
};

/// Solves the grasp impact of Arisumi et al., "Dynamic Lifting Motion of Humanoid Robots",
/// ICRA 2007, §III-A, on the planar Simbody system of ImpactModel (conventions §5).
///
/// Symbols (Σ of conventions §1, B = origin = foot centre): torso mass \f$m_{rob}\f$, inertia
/// \f$I_{rob}\f$ about its CoM D, pre-impact velocity \f$v_D\f$ and angular velocity
/// \f$\omega_{rob}\f$; object mass \f$m_{obj}\f$, inertia \f$I_{obj}\f$ about its CoM C, at rest;
/// \f$m_{all} = m_{rob} + m_{obj}\f$, whole-body CoM A, inertia \f$I_{all}\f$ about A and
/// \f$I_{allB}\f$ about B; \f$M\f$ the mass matrix and \f$G\f$ the constraint Jacobian of the
/// enabled constraints, \f$u\f$ the generalized speeds.
///
/// The grasp is a perfectly plastic impact: the post-impact speeds are the
/// kinetic-energy-metric projection of the pre-impact ones onto the constraint manifold,
/// \f[ \begin{bmatrix} M & G^T \\ G & 0 \end{bmatrix}
///     \begin{bmatrix} u^+ \\ \lambda \end{bmatrix} =
///     \begin{bmatrix} M u^- \\ 0 \end{bmatrix}, \f]
/// solved with Simbody's own operators as
/// \f$ G M^{-1} G^T \lambda = G u^- \f$ (the two steps of
/// SimbodyMatterSubsystem::solveForConstraintImpulses, calcProjectedMInv and SimTK::FactorQTZ,
/// kept per scenario; see ImpactSolverOptions::reuse_factorization),
/// \f$ u^+ = u^- - M^{-1} G^T \lambda \f$ (multiplyByGTranspose, multiplyByMInv). The
/// constraints are scleronomic, so the velocity error of the pre-impact state is exactly
/// \f$G u^-\f$. Simbody's sign convention is \f$M\dot u + G^T\lambda = f\f$, so the impulse the
/// constraints apply is \f$-G^T\lambda\f$ and the body impulses come from
/// calcConstraintForcesFromMultipliers() with the sign flipped.
///
/// Redundancy: the Weld has 6 equations, of which the out-of-plane ones (rotation about X and
/// Y, translation along Z) have identically zero rows in G for planar mobilizers, and the foot
/// Ball has one such row (Z); the point-object grasp Ball has none (its Z row is the
/// Translation's Z speed). W = G M⁻¹ Gᵀ is then singular with exactly zero rows and columns;
/// Simbody's factorization (FactorQTZ, rank-revealing) returns the least-squares,
/// minimum-norm λ, which is exactly zero on those rows, and the rank it keeps is the planar
/// one (3 for the grasp, 5 with the foot). Nothing is removed by hand; the dense KKT
/// cross-check uses a complete orthogonal decomposition for the same reason. The rank test
/// has a tolerance (1/cond(W) ≥ m ε^{3/4}): a W so ill-conditioned that it fails, e.g. from an
/// I_obj > 0 ten orders below the other inertias, would silently lose a constraint, so the
/// post-impact residual is checked and such a solve throws.
///
/// Accuracy: the error of u⁺ is about ε cond(W) (cond(W) ≤ 2e4 for bodies whose radius of
/// gyration is 5–50 cm, giving ≤ 1e-13 relative; a 1 g m² inertia on a 20 kg body gives
/// 4e5 and ~4e-12).
///
/// Not System::projectU(): it projects with its own unit weights, not the mass matrix, so it
/// does not conserve momentum (tests/impact_test.cc shows it).
///
/// Every reported number is a Simbody query on the realized state (momentum, kinetic energy,
/// station velocities, system mass properties, constraint impulses); pre-impact ones are read
/// from the impact state before the solve, which gives the same numbers as the unconstrained
/// state since they are sums over bodies.
///
/// Cost: each scenario (masses, inertias, D, C, pitch) gets a System of its own, built on its
/// first call and kept for the next ones (up to ImpactSolverOptions::max_scenarios; then the
/// least recently used one is re-placed, which re-realizes its topology because Simbody 3.7
/// keeps mass properties and Weld frames at Stage::Topology). A call on a kept scenario only
/// sets the speeds, re-realizes Stage::Velocity and back-substitutes with the scenario's
/// factorization of W (ImpactSolverOptions::reuse_factorization). tests/benchmarks.cc measures
/// each of these costs.
class ImpactSolver {
 public:
  /// @param options see ImpactSolverOptions.
  /// @throws std::invalid_argument if options.max_scenarios < 1.
  explicit ImpactSolver(ImpactSolverOptions options = ImpactSolverOptions());

  ImpactSolver(const ImpactSolver&) = delete;
  ImpactSolver& operator=(const ImpactSolver&) = delete;

  /// Mass properties of torso + object as one body.
  /// @param in The scenario; velocities are not used.
  /// @return m_all, A, I_all and I_allB, from Simbody.
  /// @pre All fields finite; m_rob, I_rob, m_obj > 0; I_obj ≥ 0.
  /// @throws std::invalid_argument if a precondition fails.
  MassProperties calcMassProperties(const ImpactInput& in);

  /// Free plastic impact (grasp only).
  /// @param in The scenario.
  /// @return the post-impact motion, momenta, energies and residuals.
  /// @pre As calcMassProperties(), and v_D, omega_rob finite.
  /// @throws std::invalid_argument if a precondition fails.
  /// @throws std::runtime_error if the solve leaves the constraints violated (more than 1e-9
  ///         of the pre-impact violation): Simbody's rank-revealing factorization then took W
  ///         for rank-deficient, which an I_obj > 0 about 10 orders of magnitude below the
  ///         other inertias causes (W's condition number passes 1/(m ε^{3/4})); a point mass
  ///         is I_obj = 0.
  FreeImpact calcFreeImpact(const ImpactInput& in);

  /// Pinned plastic impact (grasp and foot).
  /// @param in The scenario.
  /// @return the post-impact motion, the foot and hand impulses, momenta and energies.
  /// @pre As calcFreeImpact().
  /// @throws std::invalid_argument if a precondition fails.
  /// @throws std::runtime_error as calcFreeImpact().
  PinnedImpact calcPinnedImpact(const ImpactInput& in);

  /// The model used for `in` (rigid or point object), configured for it; for tests. Its
  /// states keep what the last solve on this scenario left there.
  /// @param in The scenario.
  /// @return the model, owned by this solver.
  /// @pre As calcMassProperties().
  ImpactModel& modelFor(const ImpactInput& in);

  /// The rank tolerance (reciprocal condition number) solveForConstraintImpulses of Simbody
  /// 3.7 gives SimTK::FactorQTZ for m constraint equations.
  /// @param m the number of constraint equations.
  /// @return m ε^{3/4}.
  static double impulseRankTolerance(int m);

 private:
  struct Factorization {
    int topology = -1;  // ImpactModel::topology_rebuilds() when factored; -1 = never
    SimTK::FactorQTZ qtz;
  };
  // One scenario's System and what was derived from it.
  struct Entry {
    explicit Entry(ImpactModel::ObjectKind kind) : model(kind) {}
    ImpactModel model;
    Factorization factorizations[2];  // [pinned?]
    unsigned long long last_use = 0;
  };
  Entry& entryFor(const ImpactInput& in);
  PlasticImpactSolve solvePlasticImpact(Entry& entry, ImpactModel::ConstraintSet set,
                                     SimTK::State& s);

  ImpactSolverOptions options_;
  std::vector<std::unique_ptr<Entry>> entries_;
  unsigned long long clock_ = 0;
};

}  // namespace dynlift
