#include "solver/forward/forward_claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace dynlift {
namespace {

std::string mm(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3g mm", 1e3 * v);
  return b;
}

bool has(const ForwardResult& r, const char* outcome) {
  return std::find(r.outcomes.begin(), r.outcomes.end(), outcome) != r.outcomes.end();
}

ClaimVerdict atMost(const char* id, const char* claim, double value, double limit) {
  return {id, claim, value <= limit, mm(value) + " (limit " + mm(limit) + ")"};
}

}  // namespace

std::vector<ClaimVerdict> calcClaimVerdicts(const ForwardResult& r) {
  using T = OutcomeThresholds;
  using C = ClaimThresholds;
  std::vector<ClaimVerdict> out;
  // Before the impact: the box corners' greatest heights. Edge 1 is the near corner: the box
  // leans backward (towards the robot) when it turns about edge 1, lifting the far corner.
  double near_up = -std::numeric_limits<double>::infinity(), far_up = near_up;
  double both_up_at = -1;
  for (const ForwardSample& m : r.samples) {
    if (m.t >= r.t_impact) break;
    near_up = std::max(near_up, m.height[kBoxNear]);
    far_up = std::max(far_up, m.height[kBoxFar]);
    if (both_up_at < 0 && std::min(m.height[kBoxNear], m.height[kBoxFar]) > T::kClear) both_up_at = m.t;
  }
  out.push_back(atMost("box_no_slip", "the box does not slip before the impact", r.box_slide_max, T::kBoxSlide));
  out.push_back(atMost("box_no_backward_lean", "the box does not lean backward (towards the robot) before the impact",
                       std::max(far_up, 0.0), T::kBoxTip));
  out.push_back(atMost("box_no_forward_lean", "the box does not lean forward (away from the robot) before the impact",
                       std::max(near_up, 0.0), T::kBoxTip));
  {
    char b[64];
    std::snprintf(b, sizeof b, "both corners up at t = %.4g s", both_up_at);
    out.push_back({"box_stays_down", "the box does not leave the floor before the impact", both_up_at < 0,
                   both_up_at < 0 ? "stays down until t_f/2" : b});
  }
  out.push_back(atMost("foot_no_slip", "the foot does not slip", r.foot_slip_max, T::kSlip));
  out.push_back(atMost("foot_no_hop", "the foot does not hop", r.foot_lift_max, T::kHop));
  {
    std::string which;
    for (const char* o : {"tumbled_forward", "tumbled_backward", "fell_back"})
      if (has(r, o)) which += std::string(which.empty() ? "" : ", ") + o;
    char b[96];
    std::snprintf(b, sizeof b, "foot pitch within [%.2g, %.2g] deg", r.foot_theta_min * 180 / kPi,
                  r.foot_theta_max * 180 / kPi);
    out.push_back({"no_tumble", "the robot does not tumble", which.empty(), which.empty() ? b : which});
  }
  {
    // The foot's CoP against the foot's present edges (x_f + S cos θ_f, to within the contact
    // radius times sin θ_f), wherever the foot carries load; after the impact window the box
    // must carry none.
    double margin = std::numeric_limits<double>::infinity();
    double box_down_at = -1;
    for (const ForwardSample& m : r.samples) {
      if (std::isfinite(m.foot_zmp_x)) {
        const double c = std::cos(m.foot[2]);
        margin = std::min({margin, m.foot_zmp_x - (m.foot[0] + r.heel * c), m.foot[0] + r.toe * c - m.foot_zmp_x});
      }
      if (box_down_at < 0 && m.t > r.t_impact + C::kZmpWindow &&
          m.contact[kBoxNear].normal + m.contact[kBoxFar].normal > 0)
        box_down_at = m.t;
    }
    std::string measured = "foot CoP at least " + mm(margin) + " inside heel and toe (limit " + mm(C::kZmpEdge) + ")";
    if (box_down_at >= 0) {
      char b[96];
      std::snprintf(b, sizeof b, "; the box still rests on the floor at t = %.4g s", box_down_at);
      measured += b;
    }
    out.push_back({"zmp_in_support",
                   "the ZMP stays in the support: between heel and box before the impact, in the foot after",
                   margin >= C::kZmpEdge && box_down_at < 0, measured});
  }
  {
    double before = std::numeric_limits<double>::quiet_NaN(), jump = 0;
    for (const ForwardSample& m : r.samples) {
      if (m.t < r.t_impact) {
        before = m.zmp_x;
      } else if (m.t <= r.t_impact + C::kZmpWindow && std::isfinite(m.zmp_x) && std::isfinite(before)) {
        jump = std::max(jump, std::abs(m.zmp_x - before));
      }
    }
    const double limit = C::kZmpJumpFraction * (r.toe - r.heel);
    out.push_back({"zmp_small_change", "the ZMP changes little at the impact", std::isfinite(before) && jump <= limit,
                   "moves up to " + mm(jump) + " within " + std::to_string(static_cast<int>(1e3 * C::kZmpWindow)) +
                       " ms of the lock (limit " + mm(limit) + ", a tenth of the foot)"});
  }
  return out;
}

}  // namespace dynlift
