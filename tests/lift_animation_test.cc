// The report's lift animation: the very script of `dynlift serve`'s page (one source), and its
// inline data the simulation's own samples, thinned evenly and rounded to 6 digits.
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/scenario.h"
#include "solver/motion/whole_motion.h"
#include "verify/output/simulate_report.h"
#include "verify/report/lift_animation.h"

namespace dynlift {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const WholeMotion& motion() {
  static const WholeMotion* w = new WholeMotion(simulateWholeMotion(loadScenario(""), DesignMode::paper));
  return *w;
}

TEST(LiftAnimation, ScriptIsThePagesAsset) {
  const std::string asset = readFile(std::string(DYNLIFT_SOURCE_DIR) + "/verify/serve/assets/lift_animation.js");
  ASSERT_GT(asset.size(), 1000u);
  EXPECT_EQ(std::string(liftAnimationScript()), asset);
  // It is inlined into report.html's <script>: a tag or comment opener inside would end it, or
  // put the HTML parser into its escaped-script state.
  std::string lower = asset;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* s : {"<script", "</script", "<!--"}) EXPECT_EQ(lower.find(s), std::string::npos) << s;
}

TEST(LiftAnimation, HtmlHoldsTheScriptAndItsDataInline) {
  const Scenario s = loadScenario("");
  const std::string html = formatLiftAnimationHtml(s, motion());
  EXPECT_NE(html.find(std::string(liftAnimationScript())), std::string::npos);
  EXPECT_NE(html.find("data-lift-animation=\"lift-data\""), std::string::npos);
  EXPECT_NE(html.find("<script type=\"application/json\" id=\"lift-data\">"), std::string::npos);
  // Self-contained: nothing is fetched.
  for (const char* s : {"src=", "href=", "url(", "http://", "https://", "file:", "fetch(", "XMLHttpRequest"})
    EXPECT_EQ(html.find(s), std::string::npos) << s;
}

TEST(LiftAnimation, DataAreTheSamplesThinnedEvenly) {
  const Scenario s = loadScenario("");
  const WholeMotion& w = motion();
  ASSERT_GT(w.samples.size(), 1000u);
  const nlohmann::json d = nlohmann::json::parse(liftAnimationData(s, w, 300));
  const auto& cols = d["samples"]["columns"];
  const auto& rows = d["samples"]["rows"];
  ASSERT_EQ(rows.size(), 300u);
  // Every column the animation reads is one of motion.csv's, under the same name.
  for (const auto& c : cols) {
    bool found = false;
    for (const std::string& m : motionCsvColumns()) found |= m == c.get<std::string>();
    EXPECT_TRUE(found) << c;
  }
  EXPECT_EQ(rows.front()[0].get<double>(), w.samples.front().t);
  EXPECT_NEAR(rows.back()[0].get<double>(), w.samples.back().t, 1e-6 * std::abs(w.samples.back().t));
  // Times increase, evenly: no gap wider than twice the mean spacing.
  const double mean = (w.samples.back().t - w.samples.front().t) / 299;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double dt = rows[i][0].get<double>() - rows[i - 1][0].get<double>();
    EXPECT_GT(dt, 0);
    EXPECT_LT(dt, 2 * mean);
  }
  // A row is its sample to 6 significant digits: q1 (column 5) and the grasp point's x (12).
  ASSERT_EQ(cols[5], "q1");
  ASSERT_EQ(cols[12], "object_x");
  for (const auto& r : rows) {
    const double t = r[0].get<double>();
    const MotionSample* m = &w.samples.front();
    for (const MotionSample& x : w.samples)
      if (std::abs(x.t - t) < std::abs(m->t - t)) m = &x;
    EXPECT_NEAR(r[5].get<double>(), m->q[0], 1e-5 * std::abs(m->q[0]) + 1e-12);
    EXPECT_NEAR(r[12].get<double>(), m->object.x(), 1e-5 * std::abs(m->object.x()) + 1e-12);
  }
  // The link lengths the drawing needs are the scenario's.
  EXPECT_EQ(d["values"]["legs.shank_length"].get<double>(), s.legs.shank_length);
  EXPECT_EQ(d["values"]["torso.shoulder"][1].get<double>(), s.torso.shoulder.y());
  // Fewer samples than the cap: all of them.
  EXPECT_EQ(nlohmann::json::parse(liftAnimationData(s, w, 100000))["samples"]["rows"].size(), w.samples.size());
}

}  // namespace
}  // namespace dynlift
