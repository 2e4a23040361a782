// The number policy (verify/report/number_format.h): each rule with a case that must print
// differently without it.
#include "verify/report/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace dynlift {
namespace {

TEST(NumberFormat, QuantitiesHaveFourSignificantDigits) {
  EXPECT_EQ(formatQuantity(14.888512), "14.89");
  EXPECT_EQ(formatQuantity(0.557964), "0.558");  // %g drops the trailing zero
  EXPECT_EQ(formatQuantity(173.09111), "173.1");
  EXPECT_EQ(formatQuantity(0.5579, 3), "0.558");
  EXPECT_EQ(formatQuantity(std::numeric_limits<double>::quiet_NaN()), "n/a");
}

TEST(NumberFormat, RoundingOfZeroIsZero) {
  // A margin of -7.11e-15 N against m g = 49 N is rounding; 1e-6 of it is not.
  EXPECT_EQ(formatQuantity(-7.11e-15, 49.0, 3), "0");
  EXPECT_EQ(formatQuantity(4.44e-14, 100.0, 3), "0");
  EXPECT_EQ(formatQuantity(-4.9e-5, 49.0, 3), "-4.9e-05");
}

TEST(NumberFormat, ResidualsAreBounds) {
  EXPECT_EQ(formatResidual(3.2e-15), "< 1e-12");
  EXPECT_EQ(formatResidual(-3.2e-15), "< 1e-12");
  EXPECT_EQ(formatResidual(3.2e-9), "< 1e-8");
  EXPECT_EQ(formatResidual(9.99e-9), "< 1e-8");
  EXPECT_EQ(formatResidual(1e-8), "< 1e-7");  // strictly above
  EXPECT_EQ(formatResidual(0.02), "< 1e-1");
}

TEST(NumberFormat, NoLengthBelowTheResolution) {
  // The rigid foot lift of 5.11e-10 m (5.11e-07 mm) is 0; a 0.38 mm flight is not.
  EXPECT_EQ(formatLength(5.11e-10, 1e-3), "0");
  EXPECT_EQ(formatLength(-9e-7, 1e-3), "0");
  EXPECT_EQ(formatLength(3.8e-4, 1e-3), "0.38");
  EXPECT_EQ(formatLength(7.3e-4, 1e-3), "0.73");
  EXPECT_EQ(formatLength(1.2e-6, 1e-3), "0.0012");
}

}  // namespace
}  // namespace dynlift
