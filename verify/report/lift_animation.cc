#include "verify/report/lift_animation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>

#include <nlohmann/json.hpp>

namespace dynlift {

// Generated from verify/serve/assets/lift_animation.js (verify/report/CMakeLists.txt).
std::string_view compiledLiftAnimationScript();

namespace {

// 6 significant digits: the drawing needs no more, and the report stays small.
nlohmann::json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return std::strtod(b, nullptr);
}

}  // namespace

std::string_view liftAnimationScript() { return compiledLiftAnimationScript(); }

const std::vector<std::string>& liftAnimationColumns() {
  static const std::vector<std::string> c = {"t", "phase", "torso_x", "torso_z", "torso_pitch", "q1", "q2",
                                             "q3", "q4", "q5", "q6", "q7", "object_x", "object_z", "zmp_x",
                                             "foot_cop_x", "f_foot_x", "f_foot_z", "f_hand_x", "f_hand_z"};
  return c;
}

std::string liftAnimationData(const Scenario& scenario, const WholeMotion& motion, std::size_t max_rows) {
  nlohmann::json values = nlohmann::json::object();
  for (const ScenarioValue& v : scenarioValues(scenario))
    values[v.key] = v.count == 2 ? nlohmann::json::array({v.value[0], v.value[1]}) : nlohmann::json(v.value[0]);
  nlohmann::json rows = nlohmann::json::array();
  const std::vector<MotionSample>& s = motion.samples;
  const std::size_t n = s.size(), keep = std::max<std::size_t>(2, max_rows);
  const std::size_t count = std::min(n, keep);
  for (std::size_t k = 0; k < count; ++k) {
    // Evenly spaced indices from the first sample to the last.
    const std::size_t i = count < 2 ? 0 : (k * (n - 1) + (count - 1) / 2) / (count - 1);
    const MotionSample& m = s[i];
    nlohmann::json row = nlohmann::json::array({rounded(m.t), toString(m.phase)});
    for (double x : {m.torso.x(), m.torso.y(), m.torso_pitch, m.q[0], m.q[1], m.q[2], m.q[3], m.q[4], m.q[5], m.q[6],
                     m.object.x(), m.object.y(), m.zmp_x, m.foot_cop_x, m.f_foot.x(), m.f_foot.y(), m.f_hand.x(),
                     m.f_hand.y()})
      row.push_back(rounded(x));
    rows.push_back(std::move(row));
  }
  const nlohmann::json data = {{"values", values}, {"samples", {{"columns", liftAnimationColumns()}, {"rows", rows}}}};
  std::string text = data.dump();
  // Inside <script>, "</" could close the element: JSON allows "<\/" for it.
  for (std::size_t p = text.find("</"); p != std::string::npos; p = text.find("</", p + 3)) text.insert(p + 1, "\\");
  return text;
}

std::string formatLiftAnimationHtml(const Scenario& scenario, const WholeMotion& motion) {
  return "<div class=\"lift-animation\" data-lift-animation=\"lift-data\"></div>\n"
         "<script type=\"application/json\" id=\"lift-data\">" +
         liftAnimationData(scenario, motion, 800) + "</script>\n<script>\n" + std::string(liftAnimationScript()) +
         "</script>\n";
}

}  // namespace dynlift
