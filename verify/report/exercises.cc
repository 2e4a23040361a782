#include "verify/report/exercises.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "model/cam_curve.h"
#include "model/closed_form.h"
#include "model/input_error.h"
#include "model/planar.h"

namespace dynlift {

std::string formatExerciseNumber(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

namespace {

std::string n(double v) { return formatExerciseNumber(v); }

// The scenario with one value changed, as `--set key=value` would change it.
Scenario withValue(const Scenario& s, const std::string& key, double value) {
  Scenario t = s;
  setScenarioValue(t, key, value);
  validateScenario(t);
  return t;
}

std::string command(const std::string& sub, const std::string& base, const std::string& rest) {
  std::string c = "dynlift " + sub;
  if (!base.empty()) c += " " + base;
  if (!rest.empty()) c += " " + rest;
  return c;
}

}  // namespace

std::vector<Exercise> calcExercises(const Scenario& s, const std::string& base) {
  std::vector<Exercise> out;
  const Design d = calcDesign(s, DesignMode::paper);

  {  // |r_BF| by hand for another φ.
    const double phi_deg = std::round(d.lift_angle_deg) + 5;
    const std::string key = "impact.lift_angle_deg=" + n(phi_deg);
    const Design e = calcDesign(withValue(s, "impact.lift_angle_deg", phi_deg), DesignMode::paper);
    const double sp = std::sin(e.lift_angle), cp = std::cos(e.lift_angle);
    const Vec2 AC = e.C - e.A;
    out.push_back({"The lever arm |r_{BF}| by hand",
                   "Turn the lifting line to φ = " + n(phi_deg) + "° and keep everything else. Compute |r_{BF}| of eq. "
                   "(6) as mode paper reads it.",
                   {"sin φ = " + n(sp) + ", cos φ = " + n(cp) + "; C = (" + n(e.C.x()) + ", " + n(e.C.y()) +
                        ") m, A = (" + n(e.A.x()) + ", " + n(e.A.y()) + ") m (A does not depend on φ).",
                    "Eq. (5): |r_{BE}| = |x_{c} sin φ − z_{c} cos φ| = " + n(e.r_BE) + " m.",
                    "r_{ACx} = (C − A) · *x with *x = (sin φ, −cos φ): (" + n(AC.x()) + ")(" + n(sp) + ") − (" +
                        n(AC.y()) + ")(" + n(cp) + ") = " + n(e.r_ACx) + " m.",
                    "Eq. (6), mode paper: |r_{BF}| = |r_{BE}| − r_{ACx} = " + n(e.r_BE) + " − " + n(e.r_ACx) + " = " +
                        n(e.r_BF) + " m."},
                   e.r_BF, "m", n(e.r_BF), {key}, command("design", base, "--set " + key),
                   "the line r_BF of the table"});
  }
  {  // φ*.
    const double phi_star = radToDeg(d.phi_star);
    out.push_back({"The lifting direction that spares the foot",
                   "For which φ does the impact leave the foot without any impulse (the CoPn exactly at B)?",
                   {"The body point at B stays still only if the post-impact motion is a pure rotation about B, so A "
                    "must move perpendicular to BA.",
                    "The torso's push is along l_{1}, so l_{1} ⟂ BA: φ* = atan2(A_{z}, A_{x}) + 90° = atan2(" +
                        n(d.A.y()) + ", " + n(d.A.x()) + ") + 90° = " + n(phi_star) + "°.",
                    "At this φ, |r_{BF}| = |r_{AB}| = " + n(d.r_AB) + " m and eq. (8) becomes *ω_{all} = L_{B}/I_{allB}."},
                   phi_star, "deg", n(phi_star), {}, command("verify", base, "--mode exact"),
                   "the foot impulse of the pinned impact: zero to rounding"});
  }
  {  // t_f*.
    const double v_allz = d.r_BF * d.omega_all_post;
    const double v_robz = d.m_all * v_allz / d.m_rob;
    out.push_back({"The finish time that linear momentum fixes",
                   "The paper chooses t_{f} freely. Which t_{f} makes the impact conserve linear momentum along l_{1} "
                   "(the finish time t_{f}*)?",
                   {"After the impact: *v_{allz} = |r_{BF}| *ω_{all} = " + n(d.r_BF) + " · " + n(d.omega_all_post) +
                        " = " + n(v_allz) + " m/s (eq. (4)).",
                    "Linear momentum along l_{1}: m_{rob} *v_{robz} = m_{all} *v_{allz}, so *v_{robz} = " + n(d.m_all) +
                        " · " + n(v_allz) + " / " + n(d.m_rob) + " = " + n(v_robz) + " m/s.",
                    "Eq. (13) solved for t_{f}: t_{f}* = |r_{D0D}| V_{c}(1/2) / (S_{c}(1/2) *v_{robz}) = " +
                        n(d.path_length) + " · " + n(d.V_c_half) + " / (" + n(d.S_c_half) + " · " + n(v_robz) +
                        ") = " + n(d.finish_time_consistent) + " s (the scenario's t_{f} is " + n(d.finish_time) +
                        " s)."},
                   d.finish_time_consistent, "s", n(d.finish_time_consistent),
                   {}, command("verify", base, "--set preliminary.finish_time=" + n(d.finish_time_consistent)),
                   "L_B(pre) against L_B: they agree once t_f = t_f*"});
  }
  {  // A heavier box.
    const double m = s.object.mass + 1;
    const std::string key = "object.mass=" + n(m);
    const Design e = calcDesign(withValue(s, "object.mass", m), DesignMode::paper);
    const bool shorter = e.finish_time_consistent < d.finish_time_consistent;
    out.push_back({"A heavier box",
                   "Add 1 kg to the box (m_{obj} = " + n(m) + " kg). How do L_{B} and t_{f}* change, and why?",
                   {"The box's extra mass moves A towards C and m_{all} grows: |r_{AB}| = " + n(e.r_AB) + " m (was " +
                        n(d.r_AB) + "), φ_{A} = " + n(radToDeg(e.phi_A)) + "° (was " + n(radToDeg(d.phi_A)) +
                        "°), so A must rise by |r_{AB}| (1 − cos φ_{A}) = " +
                        n(e.r_AB * calcOneMinusCosPhiA(e.A, e.r_AB)) + " m (was " +
                        n(d.r_AB * calcOneMinusCosPhiA(d.A, d.r_AB)) + ").",
                    "Eq. (1): L_{B} = " + n(e.L_B) + " kg m^{2}/s (was " + n(d.L_B) + ").",
                    "Eq. (8): *ω_{all} = " + n(e.omega_all_post) + " rad/s; the torso, whose mass is unchanged, must "
                    "carry the box's share of the momentum: *v_{robz} = m_{all} |r_{BF}| *ω_{all} / m_{rob} = " +
                        n(e.m_all * e.r_BF * e.omega_all_post / e.m_rob) + " m/s.",
                    "So t_{f}* = " + n(e.finish_time_consistent) + " s (was " + n(d.finish_time_consistent) + " s): " +
                        (shorter ? "shorter, because the same path must be run faster."
                                 : "not shorter here: the lever arm shrank more than the momentum grew.")},
                   e.finish_time_consistent, "s", n(e.finish_time_consistent), {key},
                   command("design", base, "--set " + key), "L_B and finish_time_consistent"});
  }
  {  // The foot held.
    const double omega_pin = d.L_B_pre / d.I_allB;
    out.push_back({"What if the foot is held",
                   "The real robot's foot stays on the floor through the impact. What angular velocity ω_{pin} does the "
                   "body then have, and why is it not the design's *ω_{all}?",
                   {"With the foot held at B the floor's impulse J_{B} acts at B and has no moment about B: angular "
                    "momentum about B is conserved through the impact.",
                    "After the impact the body turns about B, so L_{B}(pre) = I_{allB} ω_{pin}: ω_{pin} = " +
                        n(d.L_B_pre) + " / " + n(d.I_allB) + " = " + n(omega_pin) + " rad/s.",
                    "The design's eq. (8) assumes the body turns about the CoPn at distance |r_{BF}| = " + n(d.r_BF) +
                        " m, not about B at |r_{AB}| = " + n(d.r_AB) + " m: *ω_{all} = " + n(d.omega_all_post) +
                        " rad/s. The two agree only when |r_{BF}| = |r_{AB}|, at φ*."},
                   omega_pin, "rad/s", n(omega_pin), {}, command("verify", base, "--json"),
                   "pinned_impact.omega (Simbody) against L_B_pre / I_allB"});
  }
  {  // The energy threshold.
    const double ocp = calcOneMinusCosPhiA(d.A, d.r_AB);
    const double E = d.m_all * d.g * d.r_AB * ocp;
    out.push_back({"The energy threshold of eq. (1)",
                   "How much kinetic energy must robot and box have right after the impact to reach upright?",
                   {"Upright raises A by |r_{AB}| (1 − cos φ_{A}) = " + n(d.r_AB) + " · " + n(ocp) + " = " +
                        n(d.r_AB * ocp) + " m.",
                    "Energy: E = m_{all} g |r_{AB}| (1 − cos φ_{A}) = " + n(d.m_all) + " · " + n(d.g) + " · " +
                        n(d.r_AB * ocp) + " = " + n(E) + " J.",
                    "As a rotation about B, E = L_{B}^{2} / (2 I_{allB}) = " + n(d.L_B) + "^{2} / (2 · " + n(d.I_allB) +
                        ") = " + n(d.L_B * d.L_B / (2 * d.I_allB)) + " J: that is eq. (1)."},
                   E, "J", n(E), {}, command("design", base, ""), "L_B and I_allB"});
  }
  {  // The largest box that still reaches upright: L_B(pre) = L_B, by bisection on the closed form.
    const auto f = [&](double m) {
      const Design e = calcDesign(withValue(s, "object.mass", m), DesignMode::paper);
      return e.L_B_pre - e.L_B;
    };
    double lo = 0, hi = 0;
    bool bracketed = false;
    try {
      for (int k = 1; k < 16 && !bracketed; ++k) {
        lo = s.object.mass * 0.25 * k;
        hi = s.object.mass * 0.25 * (k + 1);
        bracketed = f(lo) > 0 && f(hi) < 0;
      }
    } catch (const InputError&) {
      bracketed = false;  // the geometry turned infeasible before the sign changed
    }
    if (bracketed) {
      const double lo0 = lo, hi0 = hi;
      // Bisection to the last bit: f is continuous and changes sign once in [lo, hi].
      for (int i = 0; i < 200 && hi - lo > 4 * std::numeric_limits<double>::epsilon() * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0 ? lo : hi) = mid;
      }
      const Design e = calcDesign(withValue(s, "object.mass", lo), DesignMode::paper);
      const double below = std::floor(lo * 100) / 100;
      out.push_back({"The heaviest box that reaches upright",
                     "Keep t_{f} = " + n(d.finish_time) + " s and mode paper. What is the largest box mass for which "
                     "the impact still delivers the angular momentum of eq. (1), L_{B}(pre) ≥ L_{B}?",
                     {"L_{B} (eq. (1)) grows with m_{obj}; L_{B}(pre) = I_{rob} *ω_{rob} + m_{rob} D × v_{rob}, what the "
                      "torso carries about B, grows more slowly, because t_{f} fixes *v_{robz}.",
                      "At m_{obj} = " + n(s.object.mass) + " kg: L_{B}(pre) − L_{B} = " + n(d.L_B_pre - d.L_B) +
                          " kg m^{2}/s.",
                      "Bisection on m_{obj} between " + n(lo0) + " and " + n(hi0) +
                          " kg for L_{B}(pre) = L_{B}: m_{obj} = " + n(lo) + " kg, where L_{B} = " + n(e.L_B) +
                          " kg m^{2}/s."},
                     lo, "kg", n(lo), {"object.mass=" + n(below)},
                     command("verify", base, "--set object.mass=" + n(below)),
                     "the pendulum's outcome just below that mass"});
    }
  }
  {  // The whole lift with a heavier box.
    const double m = s.object.mass + 1;
    const std::string key = "object.mass=" + n(m);
    const Design e = calcDesign(withValue(s, "object.mass", m), DesignMode::paper);
    out.push_back({"How high the box goes",
                   "At the end of the pendulum phase the hand is at C_{s}, C turned about B by φ_{A}. With m_{obj} = " +
                       n(m) + " kg, how high is it?",
                   {"C_{s} = Rot(φ_{A}) C with Rot(φ_{A}) = [cos φ_{A}, −sin φ_{A}; sin φ_{A}, cos φ_{A}] and φ_{A} = " +
                        n(radToDeg(e.phi_A)) + "°.",
                    "z_{lift} = x_{c} sin φ_{A} + z_{c} cos φ_{A} = " + n(e.z_lift) + " m."},
                   e.z_lift, "m", n(e.z_lift), {key},
                   command("simulate", base, "--set " + key + " --out out/heavier"),
                   "the outcome and the box's rise in summary.json"});
  }
  return out;
}

}  // namespace dynlift
