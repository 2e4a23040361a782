#pragma once
/// @file
/// `dynlift design`: the closed-form design as JSON (keys of docs/cli.md) and as a table of
/// equation, quantity, value and unit.

#include <string>

#include <nlohmann/json.hpp>

#include "model/closed_form.h"

namespace dynlift {

/// @param v a vector. @return [x, z] as a JSON array.
nlohmann::json toJson(const Vec2& v);

/// @param d a design.
/// @return the design as one JSON object: every key of docs/cli.md `design`, plus the inputs used.
nlohmann::json toJson(const Design& d);

/// @param d a design.
/// @return the human table: one row per equation.
std::string formatDesignTable(const Design& d);

}  // namespace dynlift
