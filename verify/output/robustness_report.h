#pragma once
/// @file
/// The outputs of a robustness study (verify/studies/robustness.h): `robustness.csv`, one row
/// per sample in index order, and `robustness_summary.json`. Both are written from the samples
/// alone, in index order, so that they are byte-identical for any threads, ranks or resumes.

#include <string>

#include <nlohmann/json.hpp>

#include "verify/studies/robustness.h"

namespace dynlift {

/// @param study the finished study.
/// @return robustness.csv: `index`, one column per uncertain key (its true value), `success`,
///         `outcomes` (classes joined by '|'), one column per measure; numbers in %.17g, an
///         empty field where a measure does not apply.
std::string formatRobustnessCsv(const RobustnessStudy& study);

/// The summary: the fixed keys `samples`, `seed`, `success_probability`, `ci95` (Wilson, [low,
/// high]), `by_outcome` (class → count), `sensitivity` ([{key, effect, ci95}], most influential
/// first, logistic-regression effects), then `by_class` (each class's probability with its Wilson
/// interval), `boundaries`, `uncertainty`, `nominal_outcomes` and `success_rule`.
/// @param study the finished study.
/// @return the JSON document (not yet checked for non-finite numbers).
nlohmann::json robustnessSummary(const RobustnessStudy& study);

/// @param study the finished study.
/// @return the indices of the two most influential keys (a single key twice when there is one).
std::pair<std::size_t, std::size_t> twoMostInfluential(const RobustnessStudy& study);

}  // namespace dynlift
