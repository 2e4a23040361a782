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

struct TwoLinkSolution {
  double a1, a2;          ///< absolute link angles [rad]
  double a1_dot, a2_dot;  ///< [rad/s]
  double a1_ddot, a2_ddot;  ///< [rad/s²]
  double stretch;         ///< |p| / (l1 + l2): 1 is fully stretched
};

/// @param l1, l2 link lengths, > 0.
/// @param p end point relative to the root; p_dot, p_ddot its velocity and acceleration.
/// @param bend which solution.
/// @return the solution, or false in `reachable` when |l1 − l2| ≤ |p| ≤ l1 + l2 fails.
/// Rates are NaN when the chain is singular (stretched to rounding).
bool solveTwoLink(double l1, double l2, const Vec2& p, const Vec2& p_dot, const Vec2& p_ddot,
                  Bend bend, TwoLinkSolution& out);

}  // namespace dynlift
