#include "model/two_link_ik.h"

#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace dynlift {

bool solveTwoLink(double l1, double l2, const Vec2& p, const Vec2& p_dot, const Vec2& p_ddot,
                  Bend bend, TwoLinkSolution& out) {
  const double r = p.norm();
  out.stretch = r / (l1 + l2);
  if (!(r <= l1 + l2 && r >= std::abs(l1 - l2))) return false;
  // Law of cosines for the inner angle between link 1 and the root-to-end line.
  const double cos_b = std::clamp((l1 * l1 + r * r - l2 * l2) / (2 * l1 * r), -1.0, 1.0);
  const double b = std::acos(cos_b);
  const double phi = std::atan2(p.y(), p.x());
  // Counter-clockwise bend: link 1 sits clockwise of the line, link 2 turns back across it.
  out.a1 = bend == Bend::counter_clockwise ? phi - b : phi + b;
  const Vec2 elbow = l1 * Vec2(std::cos(out.a1), std::sin(out.a1));
  const Vec2 d = p - elbow;
  out.a2 = std::atan2(d.y(), d.x());

  Eigen::Matrix2d J;
  J << -l1 * std::sin(out.a1), -l2 * std::sin(out.a2), l1 * std::cos(out.a1), l2 * std::cos(out.a2);
  const double det = J.determinant();
  if (std::abs(det) <= 1e-12 * l1 * l2) {
    out.a1_dot = out.a2_dot = out.a1_ddot = out.a2_ddot = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const Eigen::Vector2d rates = J.inverse() * p_dot;
  out.a1_dot = rates.x();
  out.a2_dot = rates.y();
  const Vec2 centripetal = -l1 * out.a1_dot * out.a1_dot * Vec2(std::cos(out.a1), std::sin(out.a1)) -
                           l2 * out.a2_dot * out.a2_dot * Vec2(std::cos(out.a2), std::sin(out.a2));
  const Eigen::Vector2d acc = J.inverse() * (p_ddot - centripetal);
  out.a1_ddot = acc.x();
  out.a2_ddot = acc.y();
  return true;
}

}  // namespace dynlift
