#include "model/support_sharing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dynlift {
namespace {

// a · f ≤ b
struct HalfPlane {
  Vec2 a;
  double b;
};

}  // namespace

SupportSharing calcSupportSharing(const Scenario& s, const RobotLoad& L, const Vec2& C) {
  const double g = s.world.gravity, W = s.object.mass * g;
  const double mu_o = s.object.mu, mu_f = s.robot.mu_foot;
  const double x_obj = s.object.com_from_edge, d = s.object.base_length;
  const double x_h = s.object.handle.x(), z_h = s.object.handle.y();
  // C × f = C_x f_z − C_z f_x  →  as a · f with a = (−C_z, C_x).
  const Vec2 Cx(-C.y(), C.x());
  std::vector<HalfPlane> H = {
      // Foot CoP inside [heel, toe]: heel R_z − (M + C×f) ≤ 0 and (M + C×f) − toe R_z ≤ 0.
      {Vec2(0, s.robot.heel) - Cx, L.M_rob - s.robot.heel * L.F_rob.y()},
      {Cx - Vec2(0, s.robot.toe), s.robot.toe * L.F_rob.y() - L.M_rob},
      // (15) |f_x| ≤ μ_o (W − f_z).
      {Vec2(1, mu_o), mu_o * W},
      {Vec2(-1, mu_o), mu_o * W},
      // (16) −m g x_obj + f_z x_h − f_x z_h ≤ 0.
      {Vec2(-z_h, x_h), W * x_obj},
      // (17) W (d − x_obj) − f_z (d − x_h) − f_x z_h ≥ 0.
      {Vec2(z_h, d - x_h), W * (d - x_obj)},
      // (18) f_z ≤ W.
      {Vec2(0, 1), W},
      // (19) |R_x| ≤ μ_f R_z with R = F_rob + f.
      {Vec2(1, -mu_f), mu_f * L.F_rob.y() - L.F_rob.x()},
      {Vec2(-1, -mu_f), mu_f * L.F_rob.y() + L.F_rob.x()},
      // (20) R_z ≥ 0.
      {Vec2(0, -1), L.F_rob.y()},
  };
  auto violation = [&H](const Vec2& f) {
    double v = 0;
    for (const HalfPlane& h : H) v = std::max(v, h.a.dot(f) - h.b);
    return v;
  };
  // Candidates: the unconstrained minimum, the foot of the perpendicular on every line and
  // every pairwise intersection. The QP's solution is one of them.
  std::vector<Vec2> cand = {Vec2(0, 0)};
  for (const HalfPlane& h : H) cand.push_back(h.b / h.a.squaredNorm() * h.a);
  for (std::size_t i = 0; i < H.size(); ++i)
    for (std::size_t j = i + 1; j < H.size(); ++j) {
      const double det = cross(H[i].a, H[j].a);
      if (std::abs(det) < 1e-14 * H[i].a.norm() * H[j].a.norm()) continue;
      cand.push_back(Vec2((H[i].b * H[j].a.y() - H[j].b * H[i].a.y()) / det,
                          (H[i].a.x() * H[j].b - H[j].a.x() * H[i].b) / det));
    }
  const double tol = 1e-9 * (std::abs(L.F_rob.y()) + W + std::abs(L.M_rob));
  // The QP's solution is the feasible candidate of smallest norm; a candidate no shorter than
  // the best feasible one so far needs no feasibility test.
  Vec2 best(0, 0);
  double best_norm = std::numeric_limits<double>::infinity();
  double best_violation = std::numeric_limits<double>::infinity();
  bool found = false;
  for (const Vec2& f : cand) {
    const double n2 = f.squaredNorm();
    if (found && n2 >= best_norm) continue;
    const double v = violation(f);
    if (v <= tol) {
      best = f, best_norm = n2, best_violation = 0, found = true;
    } else if (!found && v < best_violation) {
      best = f, best_violation = v;
    }
  }
  SupportSharing out;
  out.f_hand = best;
  const Vec2 R = L.F_rob + best;
  out.f_foot = -R;
  out.foot_cop_x = (L.M_rob + cross(C, best)) / R.y();
  out.feasible = found;
  out.worst_violation = found ? 0 : best_violation;
  return out;
}

}  // namespace dynlift
