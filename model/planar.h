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

/// Planar cross product (counter-clockwise positive).
/// @param a first factor.
/// @param b second factor.
/// @return \f$a \times b = a_x b_z - a_z b_x\f$.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// \f$\omega \hat{y} \times r\f$ in the plane: the velocity of a body point at r from the
/// rotation centre when the body turns at ω (counter-clockwise).
/// @param omega angular velocity [rad/s].
/// @param r the point relative to the rotation centre.
/// @return ω (−r_z, r_x).
inline Vec2 crossOmega(double omega, const Vec2& r) { return omega * Vec2(-r.y(), r.x()); }

/// Counter-clockwise rotation.
/// @param angle [rad].
/// @param v the vector to rotate.
/// @return v rotated by angle.
inline Vec2 rotate(double angle, const Vec2& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// @param phi the lifting direction φ [rad].
/// @return \f$e_l = {}^*z = (\cos\varphi, \sin\varphi)\f$.
inline Vec2 liftAxisZ(double phi) { return {std::cos(phi), std::sin(phi)}; }

/// @param phi the lifting direction φ [rad].
/// @return the across-lift axis \f${}^*x = (\sin\varphi, -\cos\varphi)\f$.
inline Vec2 liftAxisX(double phi) { return {std::sin(phi), -std::cos(phi)}; }

/// Rot(φ) of the paper: maps Σ* components \f$[{}^*v_x, {}^*v_z]\f$ to Σ.
/// @param phi the lifting direction φ [rad].
/// @param vx_star the *x component.
/// @param vz_star the *z component.
/// @return the vector in Σ.
inline Vec2 rotStarToSigma(double phi, double vx_star, double vz_star) {
  return vx_star * liftAxisX(phi) + vz_star * liftAxisZ(phi);
}

/// π.
constexpr double kPi = 3.14159265358979323846;
/// @param deg an angle [deg]. @return it in radians.
inline double degToRad(double deg) { return deg * (kPi / 180.0); }
/// @param rad an angle [rad]. @return it in degrees.
inline double radToDeg(double rad) { return rad * (180.0 / kPi); }

}  // namespace dynlift
