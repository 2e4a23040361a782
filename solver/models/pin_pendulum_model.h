#pragma once

/// @file
/// The post-impact pendulum of Arisumi et al. (ICRA 2007, §III-A) as a Simbody multibody
/// model: an independent second implementation of
/// \f$ I_{allB}\,\ddot\theta_A = m_{all}\, g\, |r_{AB}| \sin\theta_A \f$ (conventions §5),
/// whose separatrix is the paper's eq. (1),
/// \f$ L_B = \sqrt{2 I_{allB} m_{all} g |r_{AB}| (1-\cos\phi_A)} \f$. It exists so that the
/// CVODE integration in solver/cvode/pendulum_cvode.h can be checked against equations of motion
/// that Simbody derives itself from mass properties and a joint, not against a copy of the
/// same right-hand side.
///
/// Model: one rigid body (mass \f$m_{all}\f$, CoM A at distance \f$|r_{AB}|\f$ from B,
/// central inertia \f$I_{all} = I_{allB} - m_{all}|r_{AB}|^2\f$) on a MobilizedBody::Pin
/// whose axis passes through B, the ground origin; Force::UniformGravity pulls along −Y.
///
/// Planar mapping, as everywhere in the project: Σ's x ↦ Simbody X, Σ's z ↦ Simbody Y,
/// rotations about +Z, so a counter-clockwise rotation (x towards z) is positive, like the
/// paper's ω. The body frame sits at B with A on its +Y axis, so with pin angle q the CoM is
/// at \f$|r_{AB}|(-\sin q, \cos q)\f$, i.e.
/// \f[ \theta_A = -q, \qquad \dot\theta_A = -\dot q, \f]
/// which is \f$\theta_A = \theta_0 - (q - q_0)\f$ with \f$q_0 = -\theta_0\f$: a
/// counter-clockwise pin rotation (the raising motion after the impact) decreases θ_A.

#include <vector>

namespace dynlift {

/// One output sample of simulatePinPendulumSimbody(), in the pendulum's own angle.
struct PinPendulumSample {
  double t;         ///< Time [s].
  double theta;     ///< θ_A [rad] (= −q).
  double thetadot;  ///< θ̇_A [rad/s] (= −q̇).
};

/// Simulates the pinned body with Simbody and reports θ_A, θ̇_A at the requested times.
/// @param I_allB Inertia about B [kg m²], finite and ≥ m_all r_AB² (to rounding: a point mass
///        at A has I_allB = m_all r_AB²).
/// @param m_all Mass [kg], finite and > 0.
/// @param g Gravity [m/s²], finite and > 0.
/// @param r_AB Distance B–A [m], finite and > 0.
/// @param theta0 θ_A(0) [rad], finite.
/// @param thetadot0 θ̇_A(0) [rad/s], finite (−ω_pin after the impact).
/// @param times Output times [s], finite, ≥ 0, non-decreasing; 0 gives the initial state.
/// @param accuracy Simbody integrator accuracy (finite, > 0).
/// @param use_cpodes true: CPodesIntegrator (Simbody's bundled SUNDIALS-derived BDF code,
///        which is what exercises the symbol isolation of dynlift_cvode); false:
///        RungeKuttaMersonIntegrator.
/// @return one sample per requested time, in the same order.
/// @pre As stated for each parameter.
/// @throws std::invalid_argument if a precondition fails; std::runtime_error if the
///         integrator stops before a requested time.
std::vector<PinPendulumSample> simulatePinPendulumSimbody(
    double I_allB, double m_all, double g, double r_AB, double theta0, double thetadot0,
    const std::vector<double>& times, double accuracy = 1e-12, bool use_cpodes = true);

}  // namespace dynlift
