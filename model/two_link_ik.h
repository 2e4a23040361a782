#pragma once
/// @file
/// Closed-form inverse kinematics of a planar two-link chain, with its rates and accelerations.
///
/// Root at the origin, links of lengths \f$l_1, l_2\f$ at absolute angles \f$a_1, a_2\f$
/// (counter-clockwise from +x): the end point is
/// \f$p = l_1 u(a_1) + l_2 u(a_2)\f$ with \f$u(a) = (\cos a, \sin a)\f$. Differentiating,
/// \f$\dot p = J \dot a\f$ with \f$J = [l_1 n(a_1),\ l_2 n(a_2)]\f$, \f$n(a) = (-\sin a, \cos a)\f$,
/// and \f$\ddot p = J \ddot a - l_1 \dot a_1^2 u(a_1) - l_2 \dot a_2^2 u(a_2)\f$; both are
/// solved exactly (J is 2×2, singular only when the chain is fully stretched or folded).

#include "model/planar.h"

namespace dynlift {

/// Which of the two mirror solutions: the second link turned counter-clockwise relative to the
/// first (a₂ − a₁ ∈ [0, π], e.g. a knee bent forward, an elbow flexed) or clockwise.
enum class Bend { counter_clockwise, clockwise };

/// One solution of the two-link chain: absolute link angles, their rates and accelerations.
struct TwoLinkSolution {
  double a1;       ///< absolute angle of the first link [rad]
  double a2;       ///< absolute angle of the second link [rad]
  double a1_dot;   ///< [rad/s]
  double a2_dot;   ///< [rad/s]
  double a1_ddot;  ///< [rad/s²]
  double a2_ddot;  ///< [rad/s²]
  double stretch;         ///< |p| / (l1 + l2): 1 is fully stretched
};

/// Solves the chain for an end-point motion.
/// @param l1 first link length, > 0.
/// @param l2 second link length, > 0.
/// @param p end point relative to the root.
/// @param p_dot its velocity.
/// @param p_ddot its acceleration.
/// @param bend which solution.
/// @param out the solution; its rates are NaN when the chain is singular (stretched to rounding).
/// @return false when p is out of reach (|l1 − l2| ≤ |p| ≤ l1 + l2 fails); `out` then holds only
///         its stretch.
bool solveTwoLink(double l1, double l2, const Vec2& p, const Vec2& p_dot, const Vec2& p_ddot,
                  Bend bend, TwoLinkSolution& out);

}  // namespace dynlift
