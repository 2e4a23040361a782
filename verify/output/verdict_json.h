#pragma once
/// @file
/// The verdict as JSON: the one object every output writes under the key `verdict` (docs/cli.md,
/// "The verdict"): `class` (a name of LiftVerdictClass), `sentence`, and `shortfalls`, each with
/// its quantity, value, limit and unit (SI).

#include <string>

#include <nlohmann/json.hpp>

#include "model/lift_verdict.h"

namespace dynlift {

/// @param c a check. @return {quantity, class, value, value_max, limit, unit, borderline}.
nlohmann::json toJson(const LiftCheck& c);

/// One model's verdict.
/// @param v the verdict.
/// @param label the sentence's subject, e.g. "Articulated model".
/// @return {class, sentence, shortfalls} and the quantities it rests on.
nlohmann::json toJson(const LiftVerdict& v, const std::string& label);

/// A design's verdict.
/// @param v the verdict.
/// @return {class, sentence, shortfalls, why, judges: [{model, class}]}.
nlohmann::json toJson(const DesignVerdict& v);

}  // namespace dynlift
