#include "verify/output/json_output.h"

#include <cmath>
#include <cstdio>

#include "model/input_error.h"

namespace dynlift {
namespace {

// JSON Pointer escaping (RFC 6901) of one object key.
std::string pointerToken(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

void walk(const nlohmann::json& j, const std::string& path, const std::string& what) {
  switch (j.type()) {
    case nlohmann::json::value_t::object:
      for (auto it = j.begin(); it != j.end(); ++it) walk(it.value(), path + "/" + pointerToken(it.key()), what);
      return;
    case nlohmann::json::value_t::array:
      for (std::size_t i = 0; i < j.size(); ++i) walk(j[i], path + "/" + std::to_string(i), what);
      return;
    case nlohmann::json::value_t::null:
      throw NumericalError(what + ": output " + (path.empty() ? "/" : path) + " is null (no number)");
    case nlohmann::json::value_t::number_float: {
      const double v = j.get<double>();
      if (!std::isfinite(v))
        throw NumericalError(what + ": output " + (path.empty() ? "/" : path) + " is " +
                             (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf") + " (not a finite number)");
      return;
    }
    default: return;
  }
}

}  // namespace

void checkFiniteJson(const nlohmann::json& j, const std::string& what) { walk(j, "", what); }

std::string checkedJson(const nlohmann::json& j, const std::string& what) {
  checkFiniteJson(j, what);
  return j.dump(2) + "\n";
}

}  // namespace dynlift
