#include "verify/output/keys_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/scenario.h"

namespace dynlift {
namespace {

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

nlohmann::json end(double v) { return std::isinf(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

std::string range(const ScenarioKey& k) {
  return std::string(k.min_open ? "(" : "[") + number(k.min) + ", " + number(k.max) + (k.max_open ? ")" : "]");
}

std::string defaultText(const ScenarioKey& k) {
  return k.count == 2 ? "[" + number(k.default_value[0]) + ", " + number(k.default_value[1]) + "]"
                      : number(k.default_value[0]);
}

}  // namespace

nlohmann::json keysJson() {
  nlohmann::json a = nlohmann::json::array();
  for (const ScenarioKey& k : scenarioSchema()) {
    const nlohmann::json def = k.count == 2 ? nlohmann::json::array({k.default_value[0], k.default_value[1]})
                                            : nlohmann::json(k.default_value[0]);
    a.push_back({{"key", k.key},
                 {"count", k.count},
                 {"unit", k.unit},
                 {"min", end(k.min)},
                 {"max", end(k.max)},
                 {"min_open", k.min_open},
                 {"max_open", k.max_open},
                 {"default", def},
                 {"optional", !k.required},
                 {"articulated", k.articulated},
                 {"rule", k.rule}});
  }
  return a;
}

std::string formatKeysTable() {
  std::size_t wk = 3, wu = 4, wr = 5, wd = 7;
  for (const ScenarioKey& k : scenarioSchema()) {
    wk = std::max(wk, k.key.size());
    wu = std::max(wu, k.unit.size());
    wr = std::max(wr, range(k).size());
    wd = std::max(wd, defaultText(k).size() + (k.required ? 0 : 11));
  }
  const auto pad = [](std::string s, std::size_t w) { return s.append(w > s.size() ? w - s.size() : 0, ' '); };
  std::string out = pad("key", wk) + "  " + pad("unit", wu) + "  " + pad("range", wr) + "  " + pad("default", wd) +
                    "  rule\n";
  for (const ScenarioKey& k : scenarioSchema())
    out += pad(k.key, wk) + "  " + pad(k.unit.empty() ? "1" : k.unit, wu) + "  " + pad(range(k), wr) + "  " +
           pad(defaultText(k) + (k.required ? "" : " (optional)"), wd) + "  " + k.rule + "\n";
  out += "Set any of them with --set KEY=VALUE, VALUE a TOML value (6, or [0.1, 0.7] for an [x, z] key).\n";
  return out;
}

}  // namespace dynlift
