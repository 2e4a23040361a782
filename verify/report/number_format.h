#pragma once
/// @file
/// The number policy of the report and the page (docs/README.md, "Numbers"): a physical
/// quantity at 4 significant digits (3 in dense tables), a residual as a bound ("< 1e-12"), a
/// value within rounding of zero as 0, and no length below the models' resolution.

#include <string>

namespace dynlift {

/// Significant digits of a physical quantity in prose and tables: the inputs (D, I_rob) are
/// assumed to no better than that.
constexpr int kQuantityDigits = 4;
/// A residual below this prints as "< 1e-12": double rounding of O(1) quantities.
constexpr double kResidualFloor = 1e-12;
/// A value within this fraction of its natural scale is rounding and prints as 0.
constexpr double kRoundingFraction = 1e-9;
/// The finest length the models resolve [m]: the forward contact models' proximity band and
/// the integrators' accuracy are ~1 µm, so a smaller lift or slip is 0.
constexpr double kLengthResolution = 1e-6;

/// @param v a physical quantity.
/// @param digits significant digits.
/// @return v in the shortest of "%.{digits}g" ("n/a" for NaN, "inf"/"-inf").
std::string formatQuantity(double v, int digits = kQuantityDigits);

/// @param v a quantity whose size is judged against scale (e.g. a margin against m g).
/// @param scale its natural size (> 0).
/// @param digits significant digits.
/// @return "0" when |v| ≤ kRoundingFraction × scale, else formatQuantity(v, digits).
std::string formatQuantity(double v, double scale, int digits);

/// @param r a residual (an identity's error).
/// @return a bound: "< 1e-12" below kResidualFloor, else "< 1eN" for the smallest power of ten
///         above |r|.
std::string formatResidual(double r);

/// @param metres a length [m].
/// @param unit the printed unit in metres (1e-3 for mm).
/// @param digits significant digits.
/// @return "0" below kLengthResolution, else the length in that unit.
std::string formatLength(double metres, double unit, int digits = 3);

}  // namespace dynlift
