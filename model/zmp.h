#pragma once
/// @file
/// The whole-system ZMP from body accelerations (conventions §7): the point P = (p, 0) on the
/// floor about which gravity and inertial forces have no moment,
/// \f[ p = \frac{\sum_i m_i x_i (\ddot z_i + g) - \sum_i m_i z_i \ddot x_i + \sum_i I_i \dot\omega_i}
///              {\sum_i m_i (\ddot z_i + g)}, \f]
/// with ω counter-clockwise positive (a body accelerating its backward pitch pushes the ZMP
/// forward). It is the centre of pressure of all floor reactions, foot and object together.

#include <vector>

#include "model/planar.h"

namespace dynlift {

/// One rigid body's contribution.
struct BodyMotion {
  double m;            ///< mass [kg]
  double I;            ///< inertia about its CoM [kg m²]
  Vec2 position;       ///< CoM in Σ [m]
  Vec2 acceleration;   ///< CoM acceleration [m/s²]
  double omega_dot;    ///< angular acceleration, counter-clockwise [rad/s²]
};

/// The total vertical floor reaction the motion asks for, \f$\sum_i m_i (\ddot z_i + g)\f$ [N].
/// The floor can only push: where this is ≤ 0 the bodies leave the floor (a result, not an error).
/// @param bodies every body with its motion.
/// @param g gravity [m/s²].
/// @return the vertical floor reaction [N].
double calcFloorReactionZ(const std::vector<BodyMotion>& bodies, double g);

/// @param bodies every body resting (directly or through others) on the floor.
/// @param g gravity [m/s²].
/// @return p, the x of the ZMP [m].
/// @pre the total vertical floor reaction Σ m_i (z̈_i + g) is positive.
/// @throws std::domain_error when it is not.
double calcZmpX(const std::vector<BodyMotion>& bodies, double g);

}  // namespace dynlift
