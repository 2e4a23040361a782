#include "verify/output/verdict_json.h"

#include "verify/output/design_report.h"

namespace dynlift {

nlohmann::json toJson(const LiftCheck& c) {
  nlohmann::json j = {{"quantity", c.quantity}, {"class", toString(c.cls)}, {"value", c.value}, {"limit", c.limit},
                      {"unit", c.unit},         {"borderline", c.borderline}};
  if (c.value_max != c.value) j["value_max"] = c.value_max;
  return j;
}

namespace {
nlohmann::json shortfallsJson(const std::vector<LiftCheck>& shortfalls) {
  nlohmann::json a = nlohmann::json::array();
  for (const LiftCheck& c : shortfalls) a.push_back(toJson(c));
  return a;
}
}  // namespace

nlohmann::json toJson(const LiftVerdict& v, const std::string& label) {
  const DesignVerdict one = calcDesignVerdict(label, {label}, {v}, "");
  return {{"class", toString(v.verdict)},
          {"sentence", one.sentence},
          {"shortfalls", shortfallsJson(v.shortfalls)},
          {"success", v.success},
          {"hops", v.hops},
          {"zmp_inside_support", v.zmp_inside_support},
          {"constraints_hold", v.constraints_hold},
          {"reached_upright", v.reached_upright},
          {"held_angle_deg", radToDeg(v.held_angle)},
          {"box_rise", v.box_rise},
          {"design_box_rise", v.design_rise},
          {"foot_impulse", toJson(v.foot_impulse)},
          {"reasons", v.reasons}};
}

nlohmann::json toJson(const DesignVerdict& v) {
  nlohmann::json judges = nlohmann::json::array();
  for (std::size_t i = 0; i < v.judges.size(); ++i)
    judges.push_back({{"model", v.judges[i]}, {"class", toString(v.judge_verdicts[i].verdict)}});
  return {{"class", toString(v.verdict)}, {"sentence", v.sentence}, {"shortfalls", shortfallsJson(v.shortfalls)},
          {"why", v.why},                 {"judges", judges}};
}

}  // namespace dynlift
