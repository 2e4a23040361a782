// The brake after an upright crossing (model/upright_braking.h) against first principles: the
// kinematics of constant deceleration, and the ZMP peak minimised over the braking rate.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/upright_braking.h"

namespace dynlift {
namespace {

// The ZMP's distance behind B at the stop, for a brake β: I_B β/(m g) + r θ̇0²/(2β).
double peakBehindB(double beta, double rate, double m, double I_B, double r, double g) {
  return I_B * beta / (m * g) + r * rate * rate / (2 * beta);
}

TEST(UprightBraking, StopsWhereConstantDecelerationStopsAndMinimisesTheZmpPeak) {
  std::mt19937 rng(1503);
  std::uniform_real_distribution<double> mass(5, 150), inertia_factor(1.0, 3.0), radius(0.1, 1.5),
      gravity(1.6, 25), rate(0.01, 3);
  for (int i = 0; i < 200; ++i) {
    const double m = mass(rng), r = radius(rng), g = gravity(rng), I_B = m * r * r * inertia_factor(rng);
    const double w0 = -rate(rng);
    const UprightBraking b = calcUprightBraking(w0, m, I_B, r, g);
    // θ̇(T) = θ̇0 + β T = 0 and θ(T) = θ̇0 T + β T²/2 = −θ_p, to rounding.
    EXPECT_NEAR(w0 + b.deceleration * b.duration, 0, 1e-15 * std::abs(w0)) << i;
    const double theta_T = w0 * b.duration + 0.5 * b.deceleration * b.duration * b.duration;
    EXPECT_NEAR(theta_T, -b.angle_past_upright, 1e-14 * b.angle_past_upright) << i;
    // The closed-form peak is the peak of the chosen brake, and no other brake does better.
    const double peak = peakBehindB(b.deceleration, w0, m, I_B, r, g);
    EXPECT_NEAR(b.zmp_peak_behind_B, peak, 1e-14 * peak) << i;
    for (const double f : {0.999, 1.001, 0.5, 2.0})
      EXPECT_GT(peakBehindB(f * b.deceleration, w0, m, I_B, r, g), peak) << i << " factor " << f;
  }
}

}  // namespace
}  // namespace dynlift
