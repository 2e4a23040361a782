#include "verify/output/robustness_report.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace dynlift {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::vector<LogisticEffect> effectsOf(const RobustnessStudy& st) {
  std::vector<std::vector<double>> x;
  std::vector<bool> y;
  for (const RobustnessSample& s : st.samples) {
    x.push_back(s.values);
    y.push_back(s.outcome.success);
  }
  return logisticEffects(x, y);
}

nlohmann::json interval(const Interval& i) { return nlohmann::json::array({i.low, i.high}); }

}  // namespace

std::string formatRobustnessCsv(const RobustnessStudy& st) {
  std::string out = "index";
  for (const Uncertainty& u : st.uncertainty) out += "," + u.key;
  out += ",success,outcomes";
  for (const std::string& m : st.measure_names) out += "," + m;
  out += "\n";
  for (const RobustnessSample& s : st.samples) {
    out += std::to_string(s.index);
    for (double v : s.values) out += "," + num(v);
    out += s.outcome.success ? ",1," : ",0,";
    for (std::size_t c = 0; c < s.outcome.classes.size(); ++c) out += (c ? "|" : "") + s.outcome.classes[c];
    for (double v : s.outcome.measures) out += "," + num(v);
    out += "\n";
  }
  return out;
}

std::pair<std::size_t, std::size_t> twoMostInfluential(const RobustnessStudy& st) {
  const std::vector<std::size_t> order = rankByInfluence(effectsOf(st));
  if (order.empty()) return {0, 0};
  return {order[0], order.size() > 1 ? order[1] : order[0]};
}

nlohmann::json robustnessSummary(const RobustnessStudy& st) {
  const std::uint64_t n = st.samples.size();
  std::uint64_t ok = 0;
  std::map<std::string, std::uint64_t> by;
  for (const RobustnessSample& s : st.samples) {
    ok += s.outcome.success;
    for (const std::string& c : s.outcome.classes) ++by[c];
  }
  nlohmann::json j;
  j["samples"] = n;
  j["seed"] = st.seed;
  j["success_probability"] = n ? static_cast<double>(ok) / n : 0.0;
  j["ci95"] = interval(wilsonInterval(ok, n));
  j["by_outcome"] = nlohmann::json::object();
  for (const auto& [c, k] : by) j["by_outcome"][c] = k;
  const std::vector<LogisticEffect> effects = effectsOf(st);
  j["sensitivity"] = nlohmann::json::array();
  for (std::size_t k : rankByInfluence(effects))
    j["sensitivity"].push_back({{"key", st.uncertainty[k].key}, {"effect", effects[k].effect}, {"ci95", interval(effects[k].ci95)}});
  j["sensitivity_method"] =
      "logistic regression of success on the standardized true values (ridge 0.01): effect = change of the log-odds of "
      "success per standard deviation of the key, with its 95 % Wald interval";
  j["by_class"] = nlohmann::json::object();
  for (const auto& [c, k] : by)
    j["by_class"][c] = {{"count", k}, {"probability", static_cast<double>(k) / n}, {"ci95", interval(wilsonInterval(k, n))}};
  j["boundaries"] = nlohmann::json::array();
  for (const KeyBoundary& b : st.boundaries) {
    nlohmann::json one = {{"key", b.key},
                          {"direction", b.direction < 0 ? "below" : "above"},
                          {"search_edge", b.edge},
                          {"nominal_succeeds", b.bracket.nominal_succeeds}};
    if (b.bracket.nominal_succeeds) {
      one["fails_within_search"] = b.bracket.found;
      one["last_success"] = b.bracket.last_success;
      if (b.bracket.found) one["first_failure"] = b.bracket.first_failure;
    }
    j["boundaries"].push_back(one);
  }
  j["uncertainty"] = nlohmann::json::array();
  for (std::size_t k = 0; k < st.uncertainty.size(); ++k) {
    const Uncertainty& u = st.uncertainty[k];
    j["uncertainty"].push_back({{"key", u.key},
                                {"distribution", u.text()},
                                {"nominal", st.nominal[k]},
                                {"spread", u.absoluteSpread(st.nominal[k])}});
  }
  j["nominal_outcomes"] = st.nominal_outcome.classes;
  j["nominal_succeeds"] = st.nominal_outcome.success;
  j["success_rule"] = successRule();
  return j;
}

}  // namespace dynlift
