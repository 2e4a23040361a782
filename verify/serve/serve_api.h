#pragma once
/// @file
/// The API of `dynlift serve`, pure of HTTP (docs/serve.md): a request body becomes a design
/// mode and `--set` overrides on the server's base scenario, and the reply is the command
/// line's own JSON, from the same writers (verify/output/), so the two cannot differ.
///
/// A body is one JSON object `{"mode": "paper", "set": {"object.mass": 6, "impact.torso_com":
/// [0.1, 0.7]}}`; both fields are optional. Each `set` entry becomes the override
/// `KEY=VALUE` that `--set` would pass, VALUE the JSON value written as TOML (a number in its
/// shortest round-trip form, an array as `[a, b]`), and goes through the same parsing and
/// validation as the command line. Bad input throws an InputError whose what() is the message
/// the command line prints for the same `--set` or `--mode` (flag included), so that the
/// HTTP reply can carry exactly the line of exit 2.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/closed_form.h"
#include "model/scenario.h"

namespace dynlift {

/// The largest request body the server reads [bytes]; a longer one gets 413.
constexpr std::size_t kMaxRequestBody = 64 * 1024;

/// The simulated time of a forward run the server performs is capped here [s]: the compliant
/// run costs ~0.3 s of CPU per simulated second, so a request stays below ~3 s. The default
/// scenario's run ends at ~3.2 s, well inside.
constexpr double kServeForwardStop = 8.0;

/// The wall-clock time one forward run of the server may take [s]; past it the request gets 422
/// with the run's one-line message. The default scenario's run takes ~1 s on the 2-core reference
/// machine; the scenario's ranges allow runs of tens of seconds (contact.accuracy = 1e-12: ~7 s).
constexpr double kServeComputeLimit = 10.0;

/// The largest number of forward samples a reply carries: beyond it the samples are thinned
/// evenly (the summary is always the whole run's).
constexpr std::size_t kServeForwardSamples = 4000;

/// An exercise answer is right when |answer − expected| ≤ kExerciseRelativeTolerance |expected|
/// + kExerciseAbsoluteTolerance: 0.1 % accepts an answer worked by hand to four digits.
constexpr double kExerciseRelativeTolerance = 1e-3;
/// The absolute part of the exercise tolerance, for an answer that is (nearly) 0, in its unit.
constexpr double kExerciseAbsoluteTolerance = 1e-6;

/// What every request starts from: the server's own `--scenario`, `--set` and `--mode`.
struct ServeBase {
  std::string toml_text;                ///< the scenario document ("" for the built-in default)
  std::string origin = "built-in default";  ///< its name in messages (the --scenario path)
  std::vector<std::string> overrides;  ///< the server's --set values, KEY=VALUE
  std::string mode = "paper";          ///< the server's --mode
  double compute_limit = kServeComputeLimit;  ///< a forward run's wall-clock limit [s] (ForwardOptions::compute_limit)
};

/// A request body, decoded.
struct ApiRequest {
  std::string mode;                    ///< the design mode's name (the base's when absent)
  std::vector<std::string> overrides;  ///< the `set` entries as KEY=VALUE, in body order
  std::string exercise_id;             ///< `id` (/api/exercise only)
  double answer = 0;                   ///< `answer` (/api/exercise only)
};

/// @param key the entry's key (for the message).
/// @param value a JSON value of a `set` entry.
/// @return it as the TOML text `--set KEY=VALUE` would carry: an integer as written, a
///         floating-point number in its shortest form that reads back to the same double,
///         an array as `[a, b]`, a string quoted, a boolean as true/false.
/// @throws InputError for null, an object, or a nesting deeper than one array.
std::string tomlValueText(const std::string& key, const nlohmann::json& value);

/// Decodes a body.
/// @param body the request body (an empty body is `{}`).
/// @param exercise true for /api/exercise: `id` (a string) and `answer` (a number) are required.
/// @param base_mode the mode when the body names none.
/// @return the decoded request.
/// @throws InputError "request body: ..." for malformed JSON, a body that is not an object, an
///         unknown field or a field of the wrong type.
ApiRequest parseApiRequest(const std::string& body, bool exercise, const std::string& base_mode);

/// The API's computations. Thread-safe: every call works on its own copies.
class ServeApi {
 public:
  /// @param base the server's scenario, validated here once.
  /// @throws InputError as the command line would for the same --scenario, --set and --mode.
  explicit ServeApi(ServeBase base);

  /// POST /api/design.
  /// @param body the request body. @return exactly `dynlift design --json` for it.
  /// @throws InputError (bad body, key or value), NumericalError.
  std::string design(const std::string& body) const;
  /// POST /api/verify.
  /// @param body the request body. @return exactly `dynlift verify --json` for it.
  /// @throws InputError, NumericalError, SimTK::Exception::Base.
  std::string verify(const std::string& body) const;
  /// POST /api/simulate.
  /// @param body the request body.
  /// @return `{"summary": summary.json, "samples": {"columns": motion.csv's header, "rows":
  ///         [...]}}`; a row holds the phase as its motion.csv text, support_feasible as 0 or 1,
  ///         and null where motion.csv has `nan` (a margin that does not apply).
  /// @throws InputError, NumericalError, SimTK::Exception::Base.
  std::string simulate(const std::string& body) const;
  /// POST /api/forward: the compliant forward run, stopped at kServeForwardStop of simulated time
  /// and at ServeBase::compute_limit of wall-clock time (NumericalError).
  /// @param body the request body.
  /// @return `{"summary": forward_summary.json, "samples": {"columns": [...], "rows": [...]}}`
  ///         with at most kServeForwardSamples rows (t, phase, joint angles, foot and box
  ///         poses, contact normal and friction forces, zmp_x, foot_zmp_x; null for NaN).
  /// @throws InputError, NumericalError, std::runtime_error (the integrator stopped).
  std::string forward(const std::string& body) const;
  /// POST /api/text: the report's own sections for this scenario (verify/report/report.h).
  /// @param body the request body.
  /// @return `{"walkthrough", "checks", "verdict", "glossary"}` as HTML and `"exercises"`:
  ///         [{"id", "title", "question" (HTML), "unit"}].
  /// @throws InputError (also when the request's mode has no whole lift), NumericalError.
  std::string text(const std::string& body) const;
  /// POST /api/exercise.
  /// @param body `{"id", "answer", "mode"?, "set"?}`.
  /// @return `{"correct": bool, "message": "..."}`, checked against dynlift's own answer with
  ///         kExerciseRelativeTolerance and kExerciseAbsoluteTolerance.
  /// @throws InputError for an unknown id, and as design().
  std::string exercise(const std::string& body) const;
  /// GET /api/keys. @return exactly `dynlift keys --json`.
  std::string keys() const;

 private:
  Scenario scenarioFor(const ApiRequest& request) const;
  DesignMode modeFor(const ApiRequest& request) const;
  ServeBase base_;
};

}  // namespace dynlift
