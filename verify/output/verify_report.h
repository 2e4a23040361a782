#pragma once
/// @file
/// `dynlift verify` output: JSON (keys of docs/cli.md) and the human verdict table with its
/// plain-language summary of what the paper's simplifications cost.

#include <string>

#include <nlohmann/json.hpp>

#include "verify/verification.h"

namespace dynlift {

/// @param v a verification.
/// @return `dynlift verify --json` (docs/cli.md).
nlohmann::json toJson(const Verification& v);

/// @param v a verification.
/// @return the table (equation, quantity, closed form, simulated, residual, verdict), then the
///         summary.
std::string formatVerifyTable(const Verification& v);

/// @param v a verification.
/// @return the paragraph on the three simplifications (conventions §5) in this scenario.
std::string describeSimplifications(const Verification& v);

}  // namespace dynlift
