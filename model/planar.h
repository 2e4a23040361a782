#pragma once
/// @file
/// Planar sagittal geometry in the frame Σ of conventions §1: origin at B (foot centre on the
/// floor), x forward, z up, angles counter-clockwise (rotating +x towards +z) positive.
///
/// The lifting frame Σ* for a lifting direction φ has \f${}^*z = e_l = (\cos\varphi, \sin\varphi)\f$
/// and \f${}^*x = (\sin\varphi, -\cos\varphi)\f$, with the same handedness as Σ, so
/// \f${}^*x \times {}^*z = 1\f$.

#include <Eigen/Core>
#include <cmath>

namespace dynlift {

/// A point or vector [x, z] in Σ.
using Vec2 = Eigen::Vector2d;

/// Planar cross product \f$a \times b = a_x b_z - a_z b_x\f$ (counter-clockwise positive).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// \f$\omega \hat{y} \times r\f$ in the plane: the velocity of a body point at r from the
/// rotation centre when the body turns at ω (counter-clockwise).
inline Vec2 crossOmega(double omega, const Vec2& r) { return omega * Vec2(-r.y(), r.x()); }

/// Counter-clockwise rotation of v by angle (radians).
inline Vec2 rotate(double angle, const Vec2& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// The lifting direction \f$e_l = {}^*z = (\cos\varphi, \sin\varphi)\f$.
inline Vec2 liftAxisZ(double phi) { return {std::cos(phi), std::sin(phi)}; }

/// The across-lift axis \f${}^*x = (\sin\varphi, -\cos\varphi)\f$.
inline Vec2 liftAxisX(double phi) { return {std::sin(phi), -std::cos(phi)}; }

/// Rot(φ) of the paper: maps Σ* components \f$[{}^*v_x, {}^*v_z]\f$ to Σ.
inline Vec2 rotStarToSigma(double phi, double vx_star, double vz_star) {
  return vx_star * liftAxisX(phi) + vz_star * liftAxisZ(phi);
}

constexpr double kPi = 3.14159265358979323846;
inline double degToRad(double deg) { return deg * (kPi / 180.0); }
inline double radToDeg(double rad) { return rad * (180.0 / kPi); }

}  // namespace dynlift
