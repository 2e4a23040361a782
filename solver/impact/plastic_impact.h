#pragma once
/// @file
/// A perfectly plastic impact on any Simbody system, in the kinetic-energy metric.
///
/// With the impact constraints enabled (G their Jacobian, M the mass matrix), the post-impact
/// speeds solve
/// \f[ \begin{bmatrix} M & G^T \\ G & 0 \end{bmatrix}
///     \begin{bmatrix} u^+ \\ \lambda \end{bmatrix} =
///     \begin{bmatrix} M u^- \\ 0 \end{bmatrix}, \f]
/// computed with Simbody's operators: \f$G M^{-1} G^T \lambda = G u^-\f$
/// (solveForConstraintImpulses), then \f$u^+ = u^- - M^{-1} G^T \lambda\f$ (multiplyByGTranspose,
/// multiplyByMInv). Not System::projectU(), which projects with unit weights.
/// @pre the constraints are scleronomic (their velocity error is exactly G u).

#include <Simbody.h>

namespace dynlift {

/// What applyPlasticImpact() found.
struct PlasticImpactSolve {
  SimTK::Vector lambda;          ///< constraint-space impulses (applied impulse is −Gᵀλ)
  double constraint_error_post;  ///< max |G u⁺|
  double kkt_max_difference;     ///< max |u⁺ − u⁺(dense KKT from calcM, calcG)|, NaN if not asked
};

/// The independent route to u⁺: one dense KKT system from Simbody's calcM and calcG, solved
/// with a rank-revealing complete orthogonal decomposition (redundant constraint rows of G are
/// identically zero for planar mobilizers).
/// @param matter the matter subsystem with the impact constraints enabled.
/// @param s the impact state.
/// @param u_pre the pre-impact speeds.
/// @param u_post the post-impact speeds to compare.
/// @return max |u⁺(dense) − u_post|.
/// @pre `s` realized through Stage::Position with the impact constraints enabled.
double calcDenseKktDifference(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                              const SimTK::Vector& u_pre, const SimTK::Vector& u_post);

/// u⁺ = u⁻ − M⁻¹ Gᵀ λ: the speeds after the impulses λ (Simbody's sign: applied = −Gᵀλ).
/// @param matter the matter subsystem with the impact constraints enabled.
/// @param s the impact state.
/// @param u_pre the pre-impact speeds.
/// @param lambda the constraint-space impulses.
/// @return u⁺.
/// @pre `s` realized through Stage::Position with the impact constraints enabled.
SimTK::Vector calcPostImpactU(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                              const SimTK::Vector& u_pre, const SimTK::Vector& lambda);

/// @param v a vector. @return max |v_i|.
double maxAbs(const SimTK::Vector& v);

/// Post-impact constraint residual, relative to the pre-impact violation, above which an impact
/// is refused: far above rounding (~1e-16) and far below a dropped constraint (~1).
constexpr double kImpactResidualFailure = 1e-9;

/// Completes an impact whose impulses are solved: u⁺ = u⁻ − M⁻¹Gᵀλ into `s`, realized through
/// Stage::Velocity, and the post-impact residual max |G u⁺|. A healthy solve leaves rounding;
/// a residual of the order of the violation means the rank-revealing factorization of
/// \f$G M^{-1} G^T\f$ dropped a genuine constraint (its condition number exceeded the
/// factorization's rank tolerance), and the impact is refused rather than reported.
/// @param system the system whose matter subsystem holds the enabled impact constraints.
/// @param s realized through Stage::Velocity with the pre-impact speeds `u_pre`.
/// @param u_pre the pre-impact speeds.
/// @param verr the pre-impact velocity error G u⁻.
/// @param lambda the impulses that solve \f$G M^{-1} G^T \lambda = G u^-\f$.
/// @param cross_check_kkt also solve the dense KKT system and report the largest difference.
/// @return the impulses and the residuals.
/// @throws NumericalError when the residual exceeds kImpactResidualFailure × max |verr|.
PlasticImpactSolve completePlasticImpact(const SimTK::MultibodySystem& system, SimTK::State& s,
                                         const SimTK::Vector& u_pre, const SimTK::Vector& verr,
                                         SimTK::Vector lambda, bool cross_check_kkt);

/// Applies the impact to `s`, with the impulses from Simbody's solveForConstraintImpulses.
/// @param system the system whose matter subsystem holds the enabled impact constraints.
/// @param s a state realized through Stage::Velocity with the pre-impact speeds; on return it
///        holds the post-impact speeds, realized through Stage::Velocity.
/// @param cross_check_kkt also solve the dense KKT system (Eigen, rank-revealing) and report
///        the largest difference.
/// @return the impulses and the residuals.
/// @throws NumericalError as completePlasticImpact().
PlasticImpactSolve applyPlasticImpact(const SimTK::MultibodySystem& system, SimTK::State& s,
                                      bool cross_check_kkt);

}  // namespace dynlift
