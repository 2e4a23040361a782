#pragma once
// Random valid scenarios for property tests: a fixed-seed generator and rejection sampling on
// the design's own feasibility rules (φ_A > 0, |r_BF| > 0 in the mode asked for).
#include <random>

#include "model/closed_form.h"
#include "model/scenario.h"

namespace dynlift::testing {

inline Scenario defaultScenario() { return loadScenario(""); }

/// A random scenario that is valid and feasible in `mode`.
inline Scenario randomScenario(std::mt19937& rng, DesignMode mode) {
  auto U = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (;;) {
    Scenario s = defaultScenario();
    s.world.gravity = U(1.6, 25.0);
    s.robot.mass = U(20, 100);
    s.robot.inertia = U(0.3, 6);
    s.object.mass = U(0.5, 25);
    s.object.inertia = U(0, 1) < 0.5 ? 0.0 : U(0.001, 0.3);
    s.object.com_from_edge = U(0.05, 0.15);
    s.object.base_length = 2 * s.object.com_from_edge;
    s.object.grasp = Vec2(U(0.3, 0.8), U(0.1, 0.9));
    s.object.handle = Vec2(s.object.com_from_edge, s.object.grasp.y());
    s.impact.torso_com = Vec2(U(-0.15, 0.25), U(0.4, 1.0));
    s.impact.torso_pitch_deg = U(-20, 60);
    s.impact.lift_angle_deg = U(92, 178);
    s.preliminary.path_length = U(0.03, 0.4);
    s.preliminary.finish_time = U(0.3, 3.0);
    try {
      validateScenario(s);
      calcDesign(s, mode);
      return s;
    } catch (const InputError&) {
      // infeasible draw: draw again
    }
  }
}

}  // namespace dynlift::testing
