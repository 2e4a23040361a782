#pragma once
/// @file
/// Braking a rigid body that crosses upright while it pivots about B (the pendulum phase of the
/// whole lift, when the impact delivered more angular momentum than eq. (1) asks for).
///
/// Model: the upper body (mass m, inertia \f$I_B\f$ about B, CoM at |r_AB| from B) crosses
/// θ = 0 with rate \f$\dot\theta_0 < 0\f$ and is braked at a constant angular deceleration β until
/// it stops \f$\theta_p = \dot\theta_0^2 / (2\beta)\f$ behind upright. Near upright the ZMP sits at
/// \f$x_{zmp} \approx -I_B\beta/(m g) - |r_{AB}|\theta\f$: a hard brake moves it by the first term,
/// a soft one lets the CoM run further behind B. Its peak distance behind B,
/// \f$I_B\beta/(m g) + |r_{AB}|\dot\theta_0^2/(2\beta)\f$, is smallest at
/// \f[ \beta^* = |\dot\theta_0| \sqrt{m g |r_{AB}| / (2 I_B)}, \qquad
///     x^*_{peak} = |\dot\theta_0| \sqrt{2 I_B |r_{AB}| / (m g)}. \f]

namespace dynlift {

/// The constant-rate brake that keeps the ZMP closest to B.
struct UprightBraking {
  double deceleration;        ///< β* [rad/s²]
  double duration;            ///< |θ̇0| / β* [s]
  double angle_past_upright;  ///< θ_p = θ̇0² / (2 β*) [rad], how far behind upright it stops
  double zmp_peak_behind_B;   ///< x*_peak [m], the ZMP's largest distance behind B
};

/// @param rate_at_upright θ̇0 as it crosses upright [rad/s] (any sign; its size is used).
/// @param m mass of the braked body [kg].
/// @param I_B its inertia about B [kg m²].
/// @param r_AB distance of its CoM from B [m].
/// @param g gravity [m/s²].
/// @pre rate_at_upright ≠ 0; m, I_B, r_AB, g > 0.
/// @return the brake.
UprightBraking calcUprightBraking(double rate_at_upright, double m, double I_B, double r_AB, double g);

}  // namespace dynlift
