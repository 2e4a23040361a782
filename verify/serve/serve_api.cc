#include "verify/serve/serve_api.h"

#include "verify/studies/design_judge.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "model/input_error.h"
#include "solver/forward/forward_simulation.h"
#include "verify/output/design_report.h"
#include "verify/output/forward_report.h"
#include "verify/output/json_output.h"
#include "verify/output/keys_report.h"
#include "verify/output/simulate_report.h"
#include "verify/output/verify_report.h"
#include "verify/report/exercises.h"
#include "verify/report/figures.h"
#include "verify/report/report.h"
#include "verify/verification.h"

namespace dynlift {
namespace {

// The shortest "%.Ng" that reads back to the same double: 0.1 stays "0.1", as typed on the
// command line, so that an error message quotes the value as `--set` would.
std::string shortestNumber(double v) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string tomlString(const std::string& text) {
  // A TOML basic string; control characters are escaped so that the override stays one line
  // and reaches the schema's own type message.
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string scalarText(const std::string& key, const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::number_integer: return std::to_string(v.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return std::to_string(v.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return shortestNumber(v.get<double>());
    case nlohmann::json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::string: return tomlString(v.get<std::string>());
    default:
      throw InputError("--set: override '" + key + "': a JSON " + v.type_name() +
                       " is not a scenario value (a number, or [x, z])");
  }
}

// The first error of a request names the flag that would carry it on the command line.
template <typename Body>
auto asFlags(Body body) -> decltype(body()) {
  try {
    return body();
  } catch (const InputError& e) {
    if (e.quantity() == kOverrideQuantity) throw InputError(std::string("--set: ") + e.what());
    throw;
  }
}

// A sample number as JSON: null where the CSV writes `nan` (a quantity that does not apply).
nlohmann::json sampleNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string tomlValueText(const std::string& key, const nlohmann::json& value) {
  if (!value.is_array()) return scalarText(key, value);
  std::string out = "[";
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (value[i].is_array())
      throw InputError("--set: override '" + key + "': a nested array is not a scenario value (a number, or [x, z])");
    out += (i ? ", " : "") + scalarText(key, value[i]);
  }
  return out + "]";
}

ApiRequest parseApiRequest(const std::string& body, bool exercise, const std::string& base_mode) {
  nlohmann::json j;
  if (body.find_first_not_of(" \t\r\n") == std::string::npos) {
    j = nlohmann::json::object();
  } else {
    // A key twice in one object would be read as its last value without a word: refused, as
    // everything else ambiguous is.
    std::vector<std::set<std::string>> keys_seen;
    const auto refuseDuplicates = [&keys_seen](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
      using E = nlohmann::json::parse_event_t;
      if (event == E::object_start) keys_seen.emplace_back();
      if (event == E::object_end && !keys_seen.empty()) keys_seen.pop_back();
      if (event == E::key && !keys_seen.empty() && !keys_seen.back().insert(parsed.get<std::string>()).second)
        throw InputError("request body: key '" + parsed.get<std::string>().substr(0, 200) + "' appears twice in one object");
      return true;
    };
    try {
      j = nlohmann::json::parse(body, refuseDuplicates);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(std::string("request body: malformed JSON (") + e.what() + ")");
    } catch (const nlohmann::json::out_of_range& e) {
      throw InputError(std::string("request body: a number beyond the range of a double (") + e.what() + ")");
    }
  }
  if (!j.is_object()) throw InputError(std::string("request body: a JSON ") + j.type_name() + ", expected an object");
  ApiRequest r;
  r.mode = base_mode;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& field = it.key();
    const nlohmann::json& v = it.value();
    if (field == "mode") {
      if (!v.is_string()) throw InputError(std::string("request body: mode is a JSON ") + v.type_name() + ", expected a string (paper, printed, exact)");
      r.mode = v.get<std::string>();
    } else if (field == "set") {
      if (!v.is_object()) throw InputError(std::string("request body: set is a JSON ") + v.type_name() + ", expected an object of KEY: VALUE");
      for (auto kv = v.begin(); kv != v.end(); ++kv) r.overrides.push_back(kv.key() + "=" + tomlValueText(kv.key(), kv.value()));
    } else if (exercise && field == "id") {
      if (!v.is_string()) throw InputError(std::string("request body: id is a JSON ") + v.type_name() + ", expected a string");
      r.exercise_id = v.get<std::string>();
    } else if (exercise && field == "answer") {
      if (!v.is_number()) throw InputError(std::string("request body: answer is a JSON ") + v.type_name() + ", expected a number");
      r.answer = v.get<double>();
    } else {
      throw InputError("request body: unknown field '" + field + "' (expected " +
                       (exercise ? "id, answer, mode, set)" : "mode, set)"));
    }
  }
  if (exercise && !j.contains("id")) throw InputError("request body: missing field id (the exercise, e.g. exercise1)");
  if (exercise && !j.contains("answer")) throw InputError("request body: missing field answer (a number)");
  return r;
}

ServeApi::ServeApi(ServeBase base) : base_(std::move(base)) {
  if (base_.toml_text.empty()) base_.toml_text = defaultScenarioToml();
  ApiRequest r;
  r.mode = base_.mode;
  modeFor(r);
  scenarioFor(r);
}

DesignMode ServeApi::modeFor(const ApiRequest& request) const {
  try {
    return parseDesignMode(request.mode);
  } catch (const InputError&) {
    throw InputError("--mode = '" + request.mode + "': must be one of paper, printed, exact");
  }
}

Scenario ServeApi::scenarioFor(const ApiRequest& request) const {
  std::vector<std::string> overrides = base_.overrides;
  overrides.insert(overrides.end(), request.overrides.begin(), request.overrides.end());
  return asFlags([&] { return parseScenario(base_.toml_text, base_.origin, overrides); });
}

std::string ServeApi::design(const std::string& body) const {
  const ApiRequest r = parseApiRequest(body, false, base_.mode);
  const DesignMode mode = modeFor(r);
  const Scenario s = scenarioFor(r);
  return checkedJson(toJson(calcDesign(s, mode)), "design");
}

std::string ServeApi::verify(const std::string& body) const {
  const ApiRequest r = parseApiRequest(body, false, base_.mode);
  const DesignMode mode = modeFor(r);
  const Scenario s = scenarioFor(r);
  return checkedJson(toJson(calcVerification(s, mode)), "verify");
}

std::string ServeApi::simulate(const std::string& body) const {
  const ApiRequest r = parseApiRequest(body, false, base_.mode);
  const DesignMode mode = modeFor(r);
  const Scenario s = scenarioFor(r);
  const WholeMotion w = simulateWholeMotion(s, mode, 1e-3);
  // The headline is the design's verdict: forward dynamics judges, both contact models.
  ForwardOptions fo;
  fo.compute_limit = base_.compute_limit;
  nlohmann::json summary = summarize(w);
  addDesignVerdict(summary, judgeDesign(s, mode, fo, scenarioName(base_.origin)).verdict);
  checkFiniteJson(summary, "summary.json");
  nlohmann::json rows = nlohmann::json::array();
  for (const MotionSample& m : w.samples) {
    const double v[] = {m.torso.x(), m.torso.y(), m.torso_pitch, m.q[0], m.q[1], m.q[2], m.q[3], m.q[4], m.q[5],
                        m.q[6], m.object.x(), m.object.y(), m.zmp_x, m.foot_cop_x, m.f_foot.x(), m.f_foot.y(),
                        m.f_hand.x(), m.f_hand.y(), m.margins.m15, m.margins.m16, m.margins.m17, m.margins.m18,
                        m.margins.m19, m.margins.m20};
    nlohmann::json row = nlohmann::json::array({sampleNumber(m.t), toString(m.phase)});
    for (double x : v) row.push_back(sampleNumber(x));
    row.push_back(m.support_feasible ? 1 : 0);
    rows.push_back(std::move(row));
  }
  const nlohmann::json reply = {{"summary", summary}, {"samples", {{"columns", motionCsvColumns()}, {"rows", rows}}}};
  return reply.dump() + "\n";
}

std::string ServeApi::forward(const std::string& body) const {
  const ApiRequest r = parseApiRequest(body, false, base_.mode);
  const DesignMode mode = modeFor(r);
  const Scenario s = scenarioFor(r);
  ForwardOptions o;
  o.contact = ContactModel::compliant;
  o.t_stop = kServeForwardStop;
  o.compute_limit = base_.compute_limit;
  const ForwardResult f = simulateForward(s, mode, o);
  const nlohmann::json summary = summarize(f);
  checkFiniteJson(summary, "forward_summary.json");
  static const char* kJoint[6] = {"J1", "J2", "J3", "J5", "J6", "grasp"};
  static const char* kContact[4] = {"heel", "toe", "box_near", "box_far"};
  nlohmann::json columns = {"t", "phase"};
  for (const char* j : kJoint) columns.push_back(std::string("q_") + j);
  for (const char* c : {"foot_x", "foot_z", "foot_theta", "box_x", "box_z", "box_theta"}) columns.push_back(c);
  for (const char* c : kContact) {
    columns.push_back(std::string("N_") + c);
    columns.push_back(std::string("F_") + c);
  }
  columns.push_back("zmp_x");
  columns.push_back("foot_zmp_x");
  const std::size_t n = f.samples.size();
  const std::size_t stride = n > kServeForwardSamples ? (n + kServeForwardSamples - 1) / kServeForwardSamples : 1;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < n; i += stride) {
    const ForwardSample& m = f.samples[i];
    nlohmann::json row = nlohmann::json::array({sampleNumber(m.t), toString(m.phase)});
    for (double x : m.q) row.push_back(sampleNumber(x));
    for (double x : m.foot) row.push_back(sampleNumber(x));
    for (double x : m.box) row.push_back(sampleNumber(x));
    for (const ContactForce2& c : m.contact) {
      row.push_back(sampleNumber(c.normal));
      row.push_back(sampleNumber(c.friction));
    }
    row.push_back(sampleNumber(m.zmp_x));
    row.push_back(sampleNumber(m.foot_zmp_x));
    rows.push_back(std::move(row));
  }
  const nlohmann::json reply = {{"summary", summary}, {"samples", {{"columns", columns}, {"rows", rows}}}};
  return reply.dump() + "\n";
}

std::string ServeApi::text(const std::string& body) const {
  const ApiRequest r = parseApiRequest(body, false, base_.mode);
  const DesignMode mode = modeFor(r);
  const Scenario s = scenarioFor(r);
  const Study st = runStudy(s, mode, {}, StudyScope::text);
  const ReportSections sections = formatReportSections(st);
  nlohmann::json exercises = nlohmann::json::array();
  const std::vector<Exercise> xs = calcExercises(s, "");
  for (std::size_t i = 0; i < xs.size(); ++i)
    exercises.push_back({{"id", "exercise" + std::to_string(i + 1)},
                         {"title", xs[i].title},
                         {"question", formatMarkupHtml(xs[i].question)},
                         {"unit", xs[i].unit}});
  const nlohmann::json reply = {{"walkthrough", sections.walkthrough},
                                {"checks", sections.checks},
                                {"verdict", sections.verdict},
                                {"glossary", sections.glossary},
                                {"exercises", exercises}};
  return reply.dump() + "\n";
}

std::string ServeApi::exercise(const std::string& body) const {
  const ApiRequest r = parseApiRequest(body, true, base_.mode);
  modeFor(r);
  const Scenario s = scenarioFor(r);
  const std::vector<Exercise> xs = calcExercises(s, "");
  std::size_t k = 0;
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (r.exercise_id == "exercise" + std::to_string(i + 1)) k = i + 1;
  if (k == 0)
    throw InputError("request body: id '" + r.exercise_id + "': no such exercise (exercise1 to exercise" +
                     std::to_string(xs.size()) + ")");
  const Exercise& x = xs[k - 1];
  const double error = std::abs(r.answer - x.answer);
  const double allowed = kExerciseRelativeTolerance * std::abs(x.answer) + kExerciseAbsoluteTolerance;
  const bool correct = std::isfinite(r.answer) && error <= allowed;
  const std::string tolerance = "within 0.1 % (" + formatExerciseNumber(allowed) + " " + x.unit + ")";
  const std::string message =
      correct ? "Right: " + formatExerciseNumber(r.answer) + " " + x.unit + " is dynlift's " + x.answer_text + " " +
                    x.unit + " " + tolerance + "."
              : "Not yet: " + formatExerciseNumber(r.answer) + " " + x.unit + " is not " + tolerance +
                    " of dynlift's answer" + (r.answer > x.answer ? " (too large)." : " (too small).");
  return nlohmann::json({{"correct", correct}, {"message", message}}).dump() + "\n";
}

std::string ServeApi::keys() const { return checkedJson(keysJson(), "keys"); }

}  // namespace dynlift
