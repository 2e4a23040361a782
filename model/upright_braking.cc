#include "model/upright_braking.h"

#include <cmath>

namespace dynlift {

UprightBraking calcUprightBraking(double rate_at_upright, double m, double I_B, double r_AB, double g) {
  const double rate = std::abs(rate_at_upright);
  const double k_grav = m * g * r_AB / I_B;  // λ², the upright equilibrium's rate squared
  UprightBraking b;
  b.deceleration = rate * std::sqrt(k_grav / 2);
  b.duration = rate / b.deceleration;
  b.angle_past_upright = rate_at_upright * rate_at_upright / (2 * b.deceleration);
  b.zmp_peak_behind_B = rate * std::sqrt(2 * I_B * r_AB / (m * g));
  return b;
}

}  // namespace dynlift
