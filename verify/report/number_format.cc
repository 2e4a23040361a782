#include "verify/report/number_format.h"

#include <cmath>
#include <cstdio>

namespace dynlift {

std::string formatQuantity(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string formatQuantity(double v, double scale, int digits) {
  if (std::isfinite(v) && std::abs(v) <= kRoundingFraction * std::abs(scale)) return "0";
  return formatQuantity(v, digits);
}

std::string formatResidual(double r) {
  if (std::isnan(r)) return "n/a";
  const double a = std::abs(r);
  if (a < kResidualFloor) return "< 1e-12";
  if (std::isinf(a)) return "inf";
  // The smallest power of ten strictly above |r|.
  int e = static_cast<int>(std::floor(std::log10(a))) + 1;
  if (std::pow(10.0, e - 1) > a) --e;  // log10 rounding just above a power of ten
  char b[24];
  std::snprintf(b, sizeof b, "< 1e%d", e);
  return b;
}

std::string formatLength(double metres, double unit, int digits) {
  if (std::isfinite(metres) && std::abs(metres) < kLengthResolution) return "0";
  return formatQuantity(metres / unit, digits);
}

}  // namespace dynlift
