#pragma once

/// @file
/// Post-impact inverted pendulum of Arisumi et al., "Dynamic Lifting Motion of Humanoid
/// Robots" (ICRA 2007), §III-A, integrated with SUNDIALS CVODE.
///
/// After the plastic grasp impact the robot's upper body and the object move as one rigid body
/// that pivots about B, the centre of the foot on the floor (conventions §5). With
/// \f$\theta_A\f$ the angle of BA from the vertical (positive when the whole-system CoM A is
/// ahead of B, i.e. towards +x; upright is \f$\theta_A = 0\f$):
/// \f[
///   I_{allB}\,\ddot\theta_A = m_{all}\, g\, |r_{AB}| \sin\theta_A,\qquad
///   \theta_A(0) = \phi_A,\quad \dot\theta_A(0) = -\omega_{pin},
/// \f]
/// where \f$\omega_{pin} > 0\f$ is the counter-clockwise angular velocity just after the impact
/// (it raises the body towards upright, so \f$\theta_A\f$ decreases). The motion conserves
/// \f$E = \tfrac12 I_{allB}\dot\theta_A^2 + m_{all} g |r_{AB}| \cos\theta_A\f$, so the
/// trajectory that creeps to the upright equilibrium in infinite time has
/// \f$E = m_{all} g |r_{AB}|\f$, i.e. the post-impact angular momentum about B is the paper's
/// eq. (1):
/// \f[
///   L_B = I_{allB}\,\omega_{pin} = \sqrt{2 I_{allB}\, m_{all}\, g\, |r_{AB}|\,(1-\cos\phi_A)}.
/// \f]
/// More angular momentum crosses upright (the body falls backwards unless braked); less turns
/// back at \f$\cos\theta_{ext} = \cos\phi_A + L^2/(2 I_{allB} m_{all} g |r_{AB}|)\f$ and falls
/// forward again. findCriticalL_B() locates that separatrix by integration alone, so that
/// eq. (1) can be tested against it rather than assumed.
///
/// Symbols: \f$I_{allB}\f$ inertia of robot + object about B [kg m²]; \f$m_{all}\f$ total mass
/// [kg]; \f$g\f$ gravity [m/s²]; \f$|r_{AB}|\f$ distance A–B [m]; \f$\phi_A\f$ θ_A at impact
/// [rad]; \f$\lambda = \sqrt{m_{all} g |r_{AB}| / I_{allB}}\f$ the linearised growth rate
/// [1/s], the time scale of everything here.
///
/// Everything that touches SUNDIALS lives behind this header in the shared library
/// dynlift_cvode, which links SUNDIALS statically and hides those symbols: Simbody's
/// libSimTKmath exports an older, incompatible copy of SUNDIALS' N_V* and dense routines, and
/// the two must not bind to each other. That is why this header includes no SUNDIALS header
/// and exposes only plain C++ types.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

// The library is built with hidden visibility (so the static SUNDIALS it carries stays
// private); only what carries this macro is exported. Consumers see the same attribute,
// which is harmless for them. DYNLIFT_CVODE_BUILDING is defined while building the library
// but is not needed on ELF, where import and export use the same attribute.
#if defined(__GNUC__)
#define DYNLIFT_CVODE_API __attribute__((visibility("default")))
#else
#define DYNLIFT_CVODE_API
#endif

namespace dynlift {

/// Physical parameters of the post-impact pendulum (all SI, all finite and > 0).
struct PendulumParams {
  double I_allB;  ///< Inertia of robot + object about the pivot B [kg m²].
  double m_all;   ///< Total mass m_rob + m_obj [kg].
  double g;       ///< Gravitational acceleration [m/s²].
  double r_AB;    ///< Distance |r_AB| from B to the whole-system CoM A [m].
};

/// How a post-impact run ends.
enum class PendulumOutcome {
  crosses_upright,    ///< θ_A decreased through 0: more angular momentum than eq. (1).
  falls_back,         ///< θ̇_A rose through 0 with θ_A > 0: less than eq. (1).
  approaches_upright  ///< Neither event before t_max: on the separatrix to within what
                      ///< the horizon can resolve (≈ e^{−λ t_max} relative).
};

/// @param outcome a pendulum outcome.
/// @return the stable spelling used in reports and JSON: "crosses_upright", "falls_back" or
///         "approaches_upright".
DYNLIFT_CVODE_API const char* toString(PendulumOutcome outcome);

/// Which CVODE linear multistep method and nonlinear iteration to use. The problem is not
/// stiff (its eigenvalues are ±λ), so high-order Adams (order ≤ 12) needs far fewer steps than
/// BDF (order ≤ 5) at tight tolerances. The others are kept so the tests can cross-check the
/// integrators.
enum class PendulumMethod {
  adams_newton,       ///< Adams–Moulton, Newton iteration with the analytic dense Jacobian.
  adams_fixed_point,  ///< Adams–Moulton, fixed-point (functional) iteration, no Jacobian.
  bdf_newton          ///< BDF, Newton iteration with the analytic dense Jacobian.
};

/// Integration settings. rtol/atol are CVODE's scalar tolerances on [θ_A, θ̇_A].
struct PendulumOptions {
  double rtol = 1e-12;  ///< Relative tolerance (finite, > 0).
  double atol = 1e-14;  ///< Absolute tolerance [rad, rad/s] (finite, > 0).
  /// Horizon for runPendulum() [s]. 0 means automatic, 40/λ: a trajectory that starts a
  /// relative distance δ from the separatrix reaches its event after ≈ ln(1/δ)/λ, and
  /// e^{−40} ≈ 4e-18 is below double-precision rounding, so with the automatic horizon
  /// "approaches_upright" means "on the separatrix to rounding". Must be finite and ≥ 0.
  double t_max = 0.0;
  PendulumMethod method = PendulumMethod::adams_newton;  ///< See PendulumMethod.
  /** The N_VLinearSum used on the two-element state: false (default) takes dynlift's own,
   which repeats the case analysis of SUNDIALS' N_VLinearSum_Serial operation for operation
   without its per-case dispatch; true takes SUNDIALS' own, the reference. The two must give
   the same runs to the bit (tests/pendulum_test.cc), which catches a SUNDIALS release whose
   N_VLinearSum_Serial computes differently. */
  bool sundials_linear_sum = false;
};

/// Result of one post-impact run.
struct PendulumRun {
  PendulumOutcome outcome;  ///< How the run ended.
  double event_time;       ///< Time of the upright crossing or turn-back [s]; t_max if none.
  double extreme_angle;    ///< θ_A where it turns back [rad]; 0 when it crosses upright.
  double rate_at_upright;  ///< θ̇_A at the upright crossing [rad/s] (< 0); 0 otherwise.
  double theta_end;        ///< θ_A at event_time [rad].
  double thetadot_end;     ///< θ̇_A at event_time [rad/s].
  long steps;              ///< CVODE internal steps taken (0 if decided at t = 0).
};

/// Integrates the pendulum from (θ0, θ̇0) until it crosses upright (θ_A decreasing through
/// 0), turns back (θ̇_A increasing through 0), or reaches the horizon.
/// @param params Physical parameters.
/// @param theta0 θ_A(0) [rad].
/// @param thetadot0 θ̇_A(0) [rad/s]; −ω_pin after an impact that raises the body.
/// @param options Tolerances, horizon and method.
/// @pre All parameters and options finite, parameters > 0; 0 < theta0 < π (A ahead of B,
///      so that the equilibrium the body rises towards is upright, θ_A = 0).
/// @return The run. If thetadot0 ≥ 0 the body is already falling forward at t = 0: outcome
///         falls_back, event_time 0, extreme_angle theta0, steps 0, without calling CVODE.
/// @throws std::invalid_argument if a precondition fails; std::runtime_error if CVODE fails
///         (the message carries CVODE's own).
DYNLIFT_CVODE_API PendulumRun runPendulum(const PendulumParams& params, double theta0,
                                          double thetadot0, const PendulumOptions& options = {});

/// Integrates the pendulum through the requested output times, without stopping at events
/// (so it follows the body past upright or through a turn-back). t_max is not used.
/// @param params Physical parameters.
/// @param theta0 θ_A(0) [rad], any finite value.
/// @param thetadot0 θ̇_A(0) [rad/s], any finite value.
/// @param times Output times [s], each finite, ≥ 0, non-decreasing; a time 0 returns the
///        initial state.
/// @param options Tolerances and method.
/// @pre As stated for each parameter; params finite and > 0.
/// @return [θ_A, θ̇_A] at each of `times`, in the same order.
/// @throws std::invalid_argument if a precondition fails; std::runtime_error if CVODE fails.
DYNLIFT_CVODE_API std::vector<std::array<double, 2>> integratePendulum(
    const PendulumParams& params, double theta0, double thetadot0, const std::vector<double>& times,
    const PendulumOptions& options = {});

/// Result of findCriticalL_B().
struct CriticalSearch {
  double critical_L_B;  ///< Midpoint of the final bracket [kg m²/s].
  double bracket_lo;    ///< Largest L known to fall back [kg m²/s] (0 if no run fell back).
  double bracket_hi;    ///< Smallest L found to cross upright [kg m²/s].
  int runs;             ///< Number of CVODE runs (L = 0 needs none and is not counted).
};

/// Finds by integration alone the post-impact angular momentum about B,
/// L = I_allB ω_pin (θ̇0 = −L/I_allB), that separates falls_back from crosses_upright: the
/// quantity eq. (1) predicts, obtained here without using eq. (1).
///
/// The result is a bracket proven by runs: bracket_lo is an L whose run fell back (or 0, which
/// falls back at once) and bracket_hi one whose run crossed upright. It starts at L = 0 and an
/// upper value that doubles from the natural scale I_allB λ until a run crosses upright, and
/// shrinks until hi − lo ≤ rel_tol · hi.
///
/// Where the next run goes is regula falsi (the Illinois variant) on a signed indicator read
/// off each run's event state, G = −4 sin²(θ_ext/2) if it falls back and G = (θ̇_upright/λ)²
/// if it crosses. Both are 2 (E/(m_all g |r_AB|) − 1), so by energy conservation G is one
/// smooth function through the separatrix, linear in L², and the secant is taken in L². A
/// trial is kept a quarter of the target width inside the bracket, so that a converged
/// estimate lands across the root and closes it; two trials in a row that do not halve the
/// bracket are followed by a bisection step, so convergence never depends on G behaving. On the
/// default scenario this takes 3 runs (bisection alone: 41); over random parameters ≤ 6.
///
/// G only chooses the trial points: whatever it does (a wrong energy law included), the
/// reported bracket rests on the runs' outcomes alone, so eq. (1) can be tested against it.
///
/// A run that ends approaches_upright has hit the band the horizon cannot resolve (with the
/// automatic horizon, rounding): the search stops there and reports that L as critical_L_B
/// and as both bracket ends.
/// @param params Physical parameters.
/// @param theta0 θ_A at impact, φ_A [rad].
/// @param options Tolerances, horizon and method, used for every run.
/// @param rel_tol Relative width of the final bracket (finite, > 0). Below ≈ 1e-15 the
///        search stops when a bisection midpoint no longer differs from an endpoint.
/// @return the final bracket, its midpoint and the number of runs.
/// @pre params finite and > 0; 0 < theta0 < π.
/// @throws std::invalid_argument if a precondition fails; std::runtime_error if CVODE fails.
DYNLIFT_CVODE_API CriticalSearch findCriticalL_B(const PendulumParams& params, double theta0,
                                                 const PendulumOptions& options = {},
                                                 double rel_tol = 1e-11);

}  // namespace dynlift
