#pragma once
/// @file
/// `dynlift verify` output: JSON (keys of docs/cli.md) and the human verdict table with its
/// plain-language summary of what the paper's simplifications cost.

#include <string>

#include <nlohmann/json.hpp>

#include "verify/verification.h"

namespace dynlift {

nlohmann::json toJson(const Verification& v);

/// Table: equation, quantity, closed form, simulated, residual, verdict; then the summary.
std::string formatVerifyTable(const Verification& v);

/// The paragraph on the three simplifications (conventions §5) in this scenario.
std::string describeSimplifications(const Verification& v);

}  // namespace dynlift
