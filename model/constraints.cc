#include "model/constraints.h"

#include <algorithm>
#include <cmath>

namespace dynlift {

double calcMargin15(const Scenario& s, const Vec2& f_h) {
  return s.object.mu * (s.object.mass * s.world.gravity - f_h.y()) - std::abs(f_h.x());
}

double calcMargin16(const Scenario& s, const Vec2& f_h, double tau_h) {
  const double tau_edg1 = tau_h - s.object.mass * s.world.gravity * s.object.com_from_edge +
                          f_h.y() * s.object.handle.x() - f_h.x() * s.object.handle.y();
  return -tau_edg1;
}

double calcMargin17(const Scenario& s, const Vec2& f_h, double tau_h) {
  const double d = s.object.base_length;
  return tau_h + s.object.mass * s.world.gravity * (d - s.object.com_from_edge) -
         f_h.y() * (d - s.object.handle.x()) - f_h.x() * s.object.handle.y();
}

double calcMargin18(const Scenario& s, const Vec2& f_h) {
  return s.object.mass * s.world.gravity - f_h.y();
}

double calcMargin19(const Scenario& s, const Vec2& f_foot) {
  return s.robot.mu_foot * f_foot.y() - std::abs(f_foot.x());
}

double calcMargin20(const Vec2& f_foot) { return f_foot.y(); }

double ConstraintMargins::min() const { return std::min({m15, m16, m17, m18, m19, m20}); }

ConstraintMargins calcConstraintMargins(const Scenario& s, const Vec2& f_h, double tau_h,
                                        const Vec2& f_foot) {
  return {calcMargin15(s, f_h),    calcMargin16(s, f_h, tau_h), calcMargin17(s, f_h, tau_h),
          calcMargin18(s, f_h),    calcMargin19(s, f_foot),     calcMargin20(f_foot)};
}

}  // namespace dynlift
