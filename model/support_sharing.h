#pragma once
/// @file
/// How foot and box share the support while the box is on the floor (paper §III-D, Fig. 14).
///
/// The prescribed motion fixes the whole-system floor reaction and its ZMP, not how they split
/// between the foot and the box: the hand force \f$f_h\f$ on the box is free. Policy: the
/// smallest hand force that keeps the foot's own centre of pressure inside the foot, subject
/// to (15)–(20):
/// \f[ \min_{f_h} |f_h|^2 \quad\text{s.t.}\quad S_h R_{fz} \le M_{rob} + C \times f_h \le S_t R_{fz},
///     \ \text{margins (15)–(20)} \ge 0, \f]
/// with the floor reaction on the foot \f$R_f = F_{rob} + f_h\f$ and
/// \f$F_{rob} = \sum m_i(a_i + g\hat z)\f$, \f$M_{rob} = \sum [I_i\dot\omega_i + m_i r_i \times a_i + m_i g x_i]\f$
/// over the robot's bodies (Newton–Euler about B). Every constraint is linear in \f$f_h\f$
/// (the friction cones split in two), so this is a two-variable QP, solved exactly by
/// enumerating the minimum-norm point of every active set of at most two constraints.

#include "model/planar.h"
#include "model/scenario.h"

namespace dynlift {

/// Newton–Euler totals of the robot's bodies about B.
struct RobotLoad {
  Vec2 F_rob;    ///< Σ m (a + g ẑ) [N]
  double M_rob;  ///< Σ [I ω̇ + m r × a + m g x] [N m]
};

/// The support split at one instant.
struct SupportSharing {
  Vec2 f_hand;       ///< force of the hand on the box [N]
  Vec2 f_foot;       ///< force of the foot on the floor = −(F_rob + f_hand) [N]
  double foot_cop_x;  ///< the foot's own centre of pressure [m]
  bool feasible;      ///< false: no hand force meets every constraint; f_hand is the least-violating one
  double worst_violation;  ///< largest constraint violation [N or N m], 0 when feasible
};

/// @param s the scenario (foot, box geometry, friction).
/// @param load the robot's Newton–Euler totals at this instant.
/// @param C the grasp point (hand) in Σ.
/// @return the split, or the least-violating one when none meets every constraint.
SupportSharing calcSupportSharing(const Scenario& s, const RobotLoad& load, const Vec2& C);

}  // namespace dynlift
