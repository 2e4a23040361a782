#include "model/support_sharing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dynlift {

SupportHalfPlanes calcSupportHalfPlanes(const Scenario& s, const RobotLoad& L, const Vec2& C) {
  const double g = s.world.gravity, W = s.object.mass * g, Wall = (s.robot.mass + s.object.mass) * g;
  const double mu_o = s.object.mu, mu_f = s.robot.mu_foot;
  const double x_obj = s.object.com_from_edge, d = s.object.base_length;
  const double x_h = s.object.handle.x(), z_h = s.object.handle.y();
  const double L_foot = s.robot.toe - s.robot.heel;
  // C × f = C_x f_z − C_z f_x  →  as a · f with a = (−C_z, C_x).
  const Vec2 Cx(-C.y(), C.x());
  using K = SupportConstraint;
  return {{
      // Foot CoP inside [heel, toe]: heel R_z − (M + C×f) ≤ 0 and (M + C×f) − toe R_z ≤ 0.
      {Vec2(0, s.robot.heel) - Cx, L.M_rob - s.robot.heel * L.F_rob.y(), Wall * L_foot, K::foot_cop},
      {Cx - Vec2(0, s.robot.toe), s.robot.toe * L.F_rob.y() - L.M_rob, Wall * L_foot, K::foot_cop},
      // (15) |f_x| ≤ μ_o (W − f_z).
      {Vec2(1, mu_o), mu_o * W, W, K::m15},
      {Vec2(-1, mu_o), mu_o * W, W, K::m15},
      // (16) −m g x_obj + f_z x_h − f_x z_h ≤ 0.
      {Vec2(-z_h, x_h), W * x_obj, W * d, K::m16},
      // (17) W (d − x_obj) − f_z (d − x_h) − f_x z_h ≥ 0.
      {Vec2(z_h, d - x_h), W * (d - x_obj), W * d, K::m17},
      // (18) f_z ≤ W.
      {Vec2(0, 1), W, W, K::m18},
      // (19) |R_x| ≤ μ_f R_z with R = F_rob + f.
      {Vec2(1, -mu_f), mu_f * L.F_rob.y() - L.F_rob.x(), Wall, K::m19},
      {Vec2(-1, -mu_f), mu_f * L.F_rob.y() + L.F_rob.x(), Wall, K::m19},
      // (20) R_z ≥ 0.
      {Vec2(0, -1), L.F_rob.y(), Wall, K::m20},
  }};
}

double calcMinSupportMargin(const SupportHalfPlanes& H, const Vec2& f) {
  double t = std::numeric_limits<double>::infinity();
  for (const SupportHalfPlane& h : H) t = std::min(t, (h.b - h.a.dot(f)) / h.scale);
  return t;
}

MaxMarginSupport calcMaxMarginSupport(const SupportHalfPlanes& rows) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  MaxMarginSupport best{};
  best.t = -kInf;
  const int n = static_cast<int>(rows.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        // Cramer's rule on [a_x a_z scale] (f_x, f_z, t) = b: a pivoting LU per triple would
        // cost more than the simulation step it scores.
        const SupportHalfPlane &p = rows[i], &q = rows[j], &r = rows[k];
        const double c0 = q.a.y() * r.scale - q.scale * r.a.y(), c1 = q.a.x() * r.scale - q.scale * r.a.x();
        const double c2 = q.a.x() * r.a.y() - q.a.y() * r.a.x();
        const double det = p.a.x() * c0 - p.a.y() * c1 + p.scale * c2;
        const double size = (p.a.norm() + p.scale) * (q.a.norm() + q.scale) * (r.a.norm() + r.scale);
        if (!(std::abs(det) > 1e-12 * size)) continue;
        const double fx = (p.b * c0 - p.a.y() * (q.b * r.scale - q.scale * r.b) +
                           p.scale * (q.b * r.a.y() - q.a.y() * r.b)) / det;
        const double fz = (p.a.x() * (q.b * r.scale - q.scale * r.b) - p.b * c1 +
                           p.scale * (q.a.x() * r.b - q.b * r.a.x())) / det;
        const Vec2 f(fx, fz);
        const double t = calcMinSupportMargin(rows, f);
        if (t > best.t) best.t = t, best.f_hand = f;
      }
  best.margin.fill(kInf);
  best.raw.fill(kInf);
  for (const SupportHalfPlane& r : rows) {
    const double raw = r.b - r.a.dot(best.f_hand);
    const int id = static_cast<int>(r.id);
    if (raw / r.scale < best.margin[id]) best.margin[id] = raw / r.scale, best.raw[id] = raw;
  }
  return best;
}

SupportSharing calcSupportSharing(const Scenario& s, const RobotLoad& L, const Vec2& C) {
  const double W = s.object.mass * s.world.gravity;
  const SupportHalfPlanes H = calcSupportHalfPlanes(s, L, C);
  auto violation = [&H](const Vec2& f) {
    double v = 0;
    for (const SupportHalfPlane& h : H) v = std::max(v, h.a.dot(f) - h.b);
    return v;
  };
  // Candidates: the unconstrained minimum, the foot of the perpendicular on every line and
  // every pairwise intersection. The QP's solution is one of them.
  std::vector<Vec2> cand = {Vec2(0, 0)};
  for (const SupportHalfPlane& h : H) cand.push_back(h.b / h.a.squaredNorm() * h.a);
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
  out.f_foot = R;
  out.foot_cop_x = (L.M_rob + cross(C, best)) / R.y();
  out.feasible = found;
  out.worst_violation = found ? 0 : best_violation;
  return out;
}

}  // namespace dynlift
