#include "model/cam_curve.h"

#include "model/planar.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dynlift {
namespace {


// First half of the curve; the second half follows by point symmetry about (1/2, 1/2).
CamSample firstHalf(double T) {
  const double Am = camAm();
  const double w = 8 * kPi;
  if (T <= 1.0 / 16) {
    return {(Am / w) * (T - std::sin(w * T) / w), (Am / w) * (1 - std::cos(w * T)),
            Am * std::sin(w * T)};
  }
  if (T <= 0.25) {
    const double u = T - 1.0 / 16;
    // S(1/16) = (Am/8π)(1/16 − sin(π/2)/8π).
    const double S_1_16 = (Am / w) * (1.0 / 16 - 1 / w);
    const double k = w / 3;
    return {S_1_16 + (Am / w) * u + (9 * Am / (64 * kPi * kPi)) * (1 - std::cos(k * u)),
            Am / w + (3 * Am / w) * std::sin(k * u), Am * std::cos(k * u)};
  }
  return {camVm() * T - (3 * kPi - 4) / (2 * (5 * kPi + 4)), camVm(), 0.0};
}
}  // namespace

double camVm() { return 8 * kPi / (5 * kPi + 4); }
double camAm() { return 16 * kPi * kPi / (5 * kPi + 4); }

CamSample calcCam(double T) {
  if (!(T >= 0 && T <= 1))
    throw std::domain_error("cam curve: T = " + std::to_string(T) + " is outside [0, 1]");
  if (T <= 0.75) {
    // [1/4, 3/4] is one analytic piece; the symmetric formula is only needed past 3/4.
    return firstHalf(T);
  }
  const CamSample m = firstHalf(1 - T);
  return {1 - m.S, m.V, -m.A};
}

}  // namespace dynlift
