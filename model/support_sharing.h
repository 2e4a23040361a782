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

#include <array>

#include "model/planar.h"
#include "model/scenario.h"

namespace dynlift {

/// Newton–Euler totals of the robot's bodies about B.
struct RobotLoad {
  Vec2 F_rob;    ///< Σ m (a + g ẑ) [N]
  double M_rob;  ///< Σ [I ω̇ + m r × a + m g x] [N m]
};

/// Which constraint a half-plane of the support belongs to (the two-sided ones have two).
enum class SupportConstraint {
  m15,      ///< (15) the box does not slip
  m16,      ///< (16) the box does not tip back about edge 1
  m17,      ///< (17) the box does not tip forward about edge 2
  m18,      ///< (18) the box stays on the floor
  m19,      ///< (19) the foot does not slip
  m20,      ///< (20) the foot stays on the floor
  foot_cop  ///< the foot's own centre of pressure inside [S_h, S_t]
};

/// One constraint on the hand force \f$f_h\f$ while the box is on the floor:
/// \f$a \cdot f_h \le b\f$, with the natural scale of its margin \f$b - a \cdot f_h\f$.
struct SupportHalfPlane {
  Vec2 a;    ///< the constraint's normal in force space
  double b;  ///< its bound [N or N m]
  double scale;  ///< m_obj g for (15), (18); m_obj g d_obj for (16), (17); m_all g for (19), (20); m_all g L_foot for the foot CoP
  SupportConstraint id;  ///< the constraint it belongs to
};

/// Every constraint of the support split, linear in \f$f_h\f$: the foot CoP (two), (15) (two),
/// (16), (17), (18), (19) (two), (20).
using SupportHalfPlanes = std::array<SupportHalfPlane, 10>;

/// @param s the scenario (foot, box geometry, friction).
/// @param load the robot's Newton–Euler totals at this instant.
/// @param C the grasp point (hand) in Σ.
/// @return the ten half-planes.
SupportHalfPlanes calcSupportHalfPlanes(const Scenario& s, const RobotLoad& load, const Vec2& C);

/// The smallest normalised margin \f$\min_k (b_k - a_k \cdot f_h)/\mathrm{scale}_k\f$.
/// @param H the half-planes.
/// @param f_hand the hand force [N].
/// @return the smallest margin (negative: a constraint is broken).
double calcMinSupportMargin(const SupportHalfPlanes& H, const Vec2& f_hand);

/// The minimum-force policy's result.
struct SupportSharing {
  Vec2 f_hand;       ///< force of the hand on the box [N]
  Vec2 f_foot;       ///< force of the floor on the foot = F_rob + f_hand [N]
  double foot_cop_x;  ///< the foot's own centre of pressure [m]
  bool feasible;      ///< false: no hand force meets every constraint; f_hand is the least-violating one
  double worst_violation;  ///< largest constraint violation [N or N m], 0 when feasible
};

/// The minimum-force policy: \f$\min |f_h|^2\f$ subject to every half-plane.
/// @param s the scenario (foot, box geometry, friction).
/// @param load the robot's Newton–Euler totals at this instant.
/// @param C the grasp point (hand) in Σ.
/// @return the split, or the least-violating one when none meets every constraint.
SupportSharing calcSupportSharing(const Scenario& s, const RobotLoad& load, const Vec2& C);

/// The max-margin split: the hand force that maximises the smallest normalised margin t,
/// \f$\max_{f_h, t} t\f$ s.t. \f$b_k - a_k \cdot f_h \ge \mathrm{scale}_k\, t\f$ (the Chebyshev
/// centre of the feasible region in the scaled metric). A three-variable LP: its optimum is a
/// vertex where three rows are tight, so the 120 triples of the ten rows are enumerated, each
/// scored by its true minimum margin (no feasibility test is needed).
struct MaxMarginSupport {
  double t;     ///< the largest smallest margin; t ≥ 0 iff some hand force meets every constraint
  Vec2 f_hand;  ///< the hand force that achieves it [N]
  std::array<double, 7> margin;  ///< each SupportConstraint's smallest normalised margin there
  std::array<double, 7> raw;     ///< the same in N or N m
};
/// @param H the half-planes (calcSupportHalfPlanes()).
/// @return the optimal split.
MaxMarginSupport calcMaxMarginSupport(const SupportHalfPlanes& H);

}  // namespace dynlift
