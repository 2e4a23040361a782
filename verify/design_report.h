#pragma once
/// @file
/// `dynlift design`: the closed-form design as JSON (keys of docs/cli.md) and as a table of
/// equation, quantity, value and unit.

#include <string>

#include <nlohmann/json.hpp>

#include "model/closed_form.h"

namespace dynlift {

/// [x, z] as a JSON array.
nlohmann::json toJson(const Vec2& v);

/// The design as one JSON object; every key of docs/cli.md `design`, plus the inputs used.
nlohmann::json toJson(const Design& d);

/// The human table: one row per equation.
std::string formatDesignTable(const Design& d);

}  // namespace dynlift
