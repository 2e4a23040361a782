#pragma once
/// @file
/// The paper's claims about the lift, tested on a forward run. The paper (§IV, §V) says the
/// robot lifts the box "without any slip, tumble and hop of the whole system", that before the
/// impact the box neither slips nor leans nor leaves the floor, that "the ZMP stays in the area
/// between edge of the box and heel of the robot before impact, and it stays in the area of foot
/// after impact", and that "change of the ZMP for impact is very small". Each claim becomes one
/// measured verdict with a documented threshold (ClaimThresholds, OutcomeThresholds).
///
/// A ZMP measured from contact forces lies inside the contacts' hull by construction, so "in the
/// support" is tested where it can fail: after the impact the box must be off the floor (else the
/// ZMP is not in the foot), and the foot's centre of pressure must keep a margin from heel and
/// toe (on an edge the foot starts to turn).

#include <string>
#include <vector>

#include "solver/forward/forward_result.h"

namespace dynlift {

/// Thresholds of the claims that OutcomeThresholds does not already set.
struct ClaimThresholds {
  static constexpr double kZmpEdge = 1e-3;  ///< the foot's CoP closer than this to heel or toe is on the edge [m]
  /// The ZMP "changes little" at the impact: its largest move from just before the lock over
  /// kZmpWindow is at most this fraction of the foot's length.
  static constexpr double kZmpJumpFraction = 0.1;
  static constexpr double kZmpWindow = 0.05;  ///< the impact's window [s] (the compliant lock's transient)
};

/// One claim, measured.
struct ClaimVerdict {
  std::string id;        ///< stable key, e.g. `foot_no_hop`
  std::string claim;     ///< the claim in words
  bool holds = false;    ///< the measurement satisfies it
  std::string measured;  ///< what was measured, with units, e.g. "0.38 mm (limit 1 mm)"
};

/// Tests the paper's claims on one run.
/// @param r a finished run of simulateForward(), with its samples.
/// @return one verdict per claim, in the order of the file comment: box no slip, no backward
///         lean, no forward lean, no lift-off before the impact; foot no slip, no hop; no
///         tumble; ZMP in the support; small ZMP change at the impact.
std::vector<ClaimVerdict> calcClaimVerdicts(const ForwardResult& r);

}  // namespace dynlift
