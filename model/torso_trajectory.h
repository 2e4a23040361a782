#pragma once
/// @file
/// The preliminary motion of the torso, eqs. (9)–(10): along the path D0 → D parallel to l1,
/// \f[ D(t) = D_0 + \alpha S_c(t/t_f)\, e_l, \qquad q(t) = \beta S_c(t/t_f), \f]
/// with velocities \f$v(t) = (\alpha/t_f) V_c(t/t_f)\f$, \f$\omega(t) = (\beta/t_f) V_c(t/t_f)\f$
/// and accelerations \f$(\alpha/t_f^2) A_c\f$, \f$(\beta/t_f^2) A_c\f$. q is counter-clockwise
/// (raising the upper body), so the torso's forward lean at t is
/// \f$\mathrm{pitch}_{impact} + \beta/2 - q(t)\f$ (conventions §4).

#include "model/closed_form.h"

namespace dynlift {

/// Pose, velocity and acceleration of the torso CoM and its rotation at one instant.
struct TorsoState {
  double t;           ///< time since the start of the preliminary motion [s]
  Vec2 position;      ///< D(t)
  Vec2 velocity;      ///< dD/dt
  Vec2 acceleration;  ///< d²D/dt²
  double q;           ///< eq. (9): rotation since t = 0, counter-clockwise [rad]
  double omega;       ///< eq. (10): dq/dt [rad/s]
  double alpha_dot;   ///< d²q/dt² [rad/s²]
  double lean;        ///< forward lean of the torso axis [rad]
};

/// Samples eqs. (9)–(10) of a design.
/// @param design the closed-form design (α, β, t_f, D0, e_l).
/// @param t time since the start of the preliminary motion.
/// @return the torso's pose and rates at t.
/// @pre 0 ≤ t ≤ t_f (the cam curve is defined on T ∈ [0, 1]; the impact is at t_f/2).
TorsoState calcTorsoState(const Design& design, double t);

}  // namespace dynlift
