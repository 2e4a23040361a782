#pragma once
/// @file
/// Constraints (15)–(20) of the paper (§III-D), each as a margin: positive when the constraint
/// holds, its size the distance to the limit in N or N·m. Conventions §7: f_h is the force the
/// hand applies to the object, τ_h its torque (0 for a point grasp), f_foot the force the floor
/// applies to the robot's foot (f_foot,z > 0 in contact; the paper writes (19), (20) for the
/// foot's force on the floor, the opposite sign). The object frame has its origin at the near
/// edge (edge 1) on the floor; [x_h, z_h] is the grasp, x_obj the CoM, d_obj the base length.

#include "model/planar.h"
#include "model/scenario.h"

namespace dynlift {

/// Eq. (15), no slip of the object: \f$|f_{hx}| < \mu_{obj}(m_{obj} g - f_{hz})\f$.
/// The paper prints the forward half (f_hx < …); a backward slip is as real, so the margin is
/// \f$\mu_{obj}(m_{obj} g - f_{hz}) - |f_{hx}|\f$.
/// @param s the scenario (m_obj, μ_obj, g).
/// @param f_h hand force on the object [N] in Σ.
/// @return the margin [N].
double calcMargin15(const Scenario& s, const Vec2& f_h);

/// Eq. (16), no tipping back about edge 1:
/// \f$\tau_{edg1} = \tau_h - m_{obj} g x_{obj} + f_{hz} x_h - f_{hx} z_h < 0\f$; margin \f$-\tau_{edg1}\f$.
/// @param s the scenario (object geometry, m_obj, g).
/// @param f_h hand force on the object [N] in Σ.
/// @param tau_h hand torque on the object [N m].
/// @return the margin [N m].
double calcMargin16(const Scenario& s, const Vec2& f_h, double tau_h = 0);

/// Eq. (17), no tipping forward about edge 2:
/// \f$\tau_{edg2} = \tau_h + m_{obj} g (d_{obj} - x_{obj}) - f_{hz}(d_{obj} - x_h) - f_{hx} z_h > 0\f$;
/// margin \f$\tau_{edg2}\f$.
/// @param s the scenario (object geometry, m_obj, g).
/// @param f_h hand force on the object [N] in Σ.
/// @param tau_h hand torque on the object [N m].
/// @return the margin [N m].
double calcMargin17(const Scenario& s, const Vec2& f_h, double tau_h = 0);

/// Eq. (18), the object stays on the floor: \f$m_{obj} g - f_{hz} > 0\f$.
/// @param s the scenario (m_obj, g).
/// @param f_h hand force on the object [N] in Σ.
/// @return the margin \f$m_{obj} g - f_{hz}\f$ [N].
double calcMargin18(const Scenario& s, const Vec2& f_h);

/// Eq. (19), the foot does not slip: \f$|f_{foot,x}| < \mu_{foot} f_{foot,z}\f$ (two-sided,
/// as for (15)); margin \f$\mu_{foot} f_{foot,z} - |f_{foot,x}|\f$.
/// @param s the scenario (μ_foot).
/// @param f_foot force of the floor on the foot [N] in Σ.
/// @return the margin [N].
double calcMargin19(const Scenario& s, const Vec2& f_foot);

/// Eq. (20), the foot stays on the floor (the floor can only push): \f$f_{foot,z} > 0\f$.
/// @param f_foot force of the floor on the foot [N] in Σ.
/// @return the margin \f$f_{foot,z}\f$ [N].
double calcMargin20(const Vec2& f_foot);

/// All six margins at one instant.
struct ConstraintMargins {
  double m15;  ///< eq. (15) [N]
  double m16;  ///< eq. (16) [N m]
  double m17;  ///< eq. (17) [N m]
  double m18;  ///< eq. (18) [N]
  double m19;  ///< eq. (19) [N]
  double m20;  ///< eq. (20) [N]
  /// @return the smallest of the six (mixed units: use it for its sign).
  double min() const;
};

/// All six margins for one set of contact forces.
/// @param s the scenario (object geometry, masses, friction).
/// @param f_h hand force on the object [N] in Σ.
/// @param tau_h hand torque on the object [N m].
/// @param f_foot force of the floor on the foot [N] in Σ.
/// @return the six margins.
ConstraintMargins calcConstraintMargins(const Scenario& s, const Vec2& f_h, double tau_h,
                                        const Vec2& f_foot);

}  // namespace dynlift
