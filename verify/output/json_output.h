#pragma once
/// @file
/// Every JSON document dynlift prints or writes passes through checkedJson(): a number that is
/// not finite (NaN, ±inf, which nlohmann::json would print as `null`) or a `null` anywhere makes
/// the run fail with a NumericalError naming the document and the JSON path of the value. A
/// quantity that does not apply is left out of its object, never written as `null`.

#include <string>

#include <nlohmann/json.hpp>

namespace dynlift {

/// Walks `j` and throws on the first non-finite number or `null`.
/// @param j the document.
/// @param what the document's name for the message (e.g. "summary.json").
/// @throws NumericalError "WHAT: output /a/b/0 is nan (not a finite number)".
void checkFiniteJson(const nlohmann::json& j, const std::string& what);

/// checkFiniteJson(), then `j.dump(2) + "\n"`: the text to print or write.
/// @param j the document.
/// @param what the document's name for the message.
/// @return the text.
std::string checkedJson(const nlohmann::json& j, const std::string& what);

}  // namespace dynlift
