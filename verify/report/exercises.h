#pragma once
/// @file
/// The report's exercises: each a question, a worked solution whose every number is computed by
/// dynlift's closed form at report time (never typed in), its answer, and a command line that
/// runs the "what if" on dynlift itself.

#include <string>
#include <vector>

#include "model/scenario.h"

namespace dynlift {

/// One exercise with its worked solution.
struct Exercise {
  std::string title;     ///< short name
  std::string question;  ///< in the report's markup
  /// The solution, step by step: each a line in the report's markup with the numbers filled in.
  std::vector<std::string> steps;
  double answer;          ///< the answer, in `unit`
  std::string unit;       ///< the answer's unit
  std::string answer_text;  ///< the answer as printed ("%.6g")
  /// The answer's scenario: the report's, with `overrides` (KEY=VALUE, as `--set`) applied.
  std::vector<std::string> overrides;
  std::string command;  ///< a `dynlift ...` command line that shows the answer or the what-if
  std::string comment;  ///< what to look at in the command's output
};

/// The exercises on one scenario.
/// @param scenario the report's scenario (validated).
/// @param base_args arguments that select that scenario on the command line (`--scenario F
///        --set K=V ...`, empty for the built-in default): every command starts with them.
/// @return at least six exercises.
/// @throws InputError when the scenario's paper design is infeasible.
std::vector<Exercise> calcExercises(const Scenario& scenario, const std::string& base_args);

/// @param v a number.
/// @return v as the exercises print it ("%.6g").
std::string formatExerciseNumber(double v);

}  // namespace dynlift
