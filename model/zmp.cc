#include "model/zmp.h"

#include <stdexcept>

namespace dynlift {

double calcFloorReactionZ(const std::vector<BodyMotion>& bodies, double g) {
  double f_z = 0;
  for (const BodyMotion& b : bodies) f_z += b.m * (b.acceleration.y() + g);
  return f_z;
}

double calcZmpX(const std::vector<BodyMotion>& bodies, double g) {
  double num = 0, den = 0;
  for (const BodyMotion& b : bodies) {
    const double fz = b.m * (b.acceleration.y() + g);
    num += fz * b.position.x() - b.m * b.position.y() * b.acceleration.x() + b.I * b.omega_dot;
    den += fz;
  }
  if (!(den > 0)) throw std::domain_error("ZMP: no vertical floor reaction (the system is airborne)");
  return num / den;
}

}  // namespace dynlift
