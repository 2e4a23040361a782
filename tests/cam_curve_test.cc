// The MCV50 cam curve (conventions §3) against its defining values, its continuity and its
// own derivatives taken numerically.
#include "model/cam_curve.h"

#include <cmath>

#include <gtest/gtest.h>

namespace dynlift {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(CamCurve, BoundaryAndMidpointValues) {
  EXPECT_EQ(calcCam(0).S, 0.0);
  EXPECT_EQ(calcCam(0).V, 0.0);
  EXPECT_NEAR(calcCam(1).S, 1.0, 1e-15);
  EXPECT_NEAR(calcCam(1).V, 0.0, 1e-15);
  EXPECT_NEAR(calcCam(0.5).S, 0.5, 1e-15);
  EXPECT_NEAR(calcCam(0.5).V, 8 * kPi / (5 * kPi + 4), 1e-15);
  EXPECT_EQ(calcCam(0.5).A, 0.0);  // the impact is at zero acceleration
  EXPECT_NEAR(camVm(), 1.275258, 1e-6);
  EXPECT_NEAR(camAm(), 8.012683, 1e-6);
}

TEST(CamCurve, PeakJerkIsTheDocumentedValue) {
  // Jerk on [0, 1/16] is 8π Am cos 8πT, largest at T = 0: 8π Am ≈ 201.38.
  const double h = 1e-7;
  EXPECT_NEAR((calcCam(h).A - calcCam(0).A) / h, 201.38, 0.01);
}

TEST(CamCurve, ContinuousAtEverySegmentBoundary) {
  for (double Tb : {1.0 / 16, 0.25, 0.75, 15.0 / 16}) {
    const double e = 1e-12;
    const CamSample lo = calcCam(Tb - e), hi = calcCam(Tb + e);
    EXPECT_NEAR(lo.S, hi.S, 1e-11) << "T = " << Tb;
    EXPECT_NEAR(lo.V, hi.V, 1e-10) << "T = " << Tb;
    EXPECT_NEAR(lo.A, hi.A, 1e-9) << "T = " << Tb;
  }
}

TEST(CamCurve, VelocityAndAccelerationAreTheDerivatives) {
  // Central differences, h = 1e-5: truncation ≈ h² |S'''| / 6 ≈ 3.4e-9 at peak jerk; rounding
  // ≈ 1e-16 / h = 1e-11. Tolerance 1e-8 covers both with room, and catches any wrong factor.
  // The jerk jumps at T = 1/4 and 3/4 (A has a corner there), so the grid is offset by half a
  // cell to keep every stencil inside one smooth piece.
  const double h = 1e-5;
  for (int i = 0; i < 1000; ++i) {
    const double T = (i + 0.5) / 1000.0;
    const double dS = (calcCam(T + h).S - calcCam(T - h).S) / (2 * h);
    const double dV = (calcCam(T + h).V - calcCam(T - h).V) / (2 * h);
    EXPECT_NEAR(calcCam(T).V, dS, 1e-8) << "T = " << T;
    EXPECT_NEAR(calcCam(T).A, dV, 2e-7) << "T = " << T;  // |A'''| ≈ (8π)² Am: h² · 5e3 / 6
  }
}

TEST(CamCurve, PointSymmetricAboutTheMidpoint) {
  for (int i = 0; i <= 100; ++i) {
    const double T = i / 100.0;
    EXPECT_NEAR(calcCam(T).S + calcCam(1 - T).S, 1.0, 1e-15);
    EXPECT_NEAR(calcCam(T).V, calcCam(1 - T).V, 1e-14);
    EXPECT_NEAR(calcCam(T).A, -calcCam(1 - T).A, 1e-13);
  }
}

TEST(CamCurve, RejectsTimesOutsideTheUnitInterval) {
  EXPECT_THROW(calcCam(-1e-9), std::domain_error);
  EXPECT_THROW(calcCam(1 + 1e-9), std::domain_error);
  EXPECT_THROW(calcCam(std::nan("")), std::domain_error);
}

}  // namespace
}  // namespace dynlift
