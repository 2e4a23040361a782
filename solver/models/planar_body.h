#pragma once
/// @file
/// The planar conventions of dynlift's Simbody models in one place: Σ's x ↦ Simbody X, Σ's z ↦
/// Simbody Y, rotations about +Z.

#include <Simbody.h>

#include "model/planar.h"

namespace dynlift {

/// @param v a vector of Σ [x, z].
/// @return it in Simbody's frame, [X, Y, 0].
inline SimTK::Vec3 v3(const Vec2& v) { return SimTK::Vec3(v.x(), v.y(), 0); }

/// @param v a vector in Simbody's frame.
/// @return its planar part in Σ, [x, z].
inline Vec2 v2(const SimTK::Vec3& v) { return Vec2(v[0], v[1]); }

/// A planar body's mass properties: I about the CoM around Z (the X, Y moments, I/2 each, keep
/// the 3-D inertia physical; they never enter a planar motion).
/// @param m mass [kg].
/// @param com the CoM in the body frame [m].
/// @param I inertia about the CoM around Z [kg m²].
/// @return the Simbody body.
inline SimTK::Body::Rigid planarBody(double m, const Vec2& com, double I) {
  const SimTK::Vec3 c = v3(com);
  return SimTK::Body::Rigid(SimTK::MassProperties(m, c, SimTK::Inertia(I / 2, I / 2, I).shiftFromMassCenter(-c, m)));
}

}  // namespace dynlift
