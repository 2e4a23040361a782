#pragma once
/// @file
/// `dynlift keys`: every scenario key of scenarioSchema() with its unit, range, default, whether
/// it may be omitted, which sections it belongs to and its rule, as a table or as JSON.

#include <string>

#include <nlohmann/json.hpp>

namespace dynlift {

/// @return one JSON array, one object per schema key in schema order: `key`, `count` (1, or 2
///         for [x, z]), `unit` ("" for a pure number), `min`, `max` (null for an infinite end),
///         `min_open`, `max_open`, `default` (a number, or [x, z]), `optional`, `articulated`
///         (belongs to [legs], [torso], [arms]), `rule`.
nlohmann::json keysJson();

/// @return the human table: one line per key with its unit, range, default and rule.
std::string formatKeysTable();

}  // namespace dynlift
