#pragma once
/// @file
/// `dynlift simulate --forward`: forward.csv (one row per sample) and forward_summary.json
/// (fixed keys: outcomes, contact, foot_lift_max, foot_slip_max, box_slide_max,
/// box_final_height, final_angle, max_tracking_error, and the comparison with the prescribed
/// lift under "prescribed"), SI units, Σ: x forward, z up.

#include <string>

#include <nlohmann/json.hpp>

#include "solver/forward/forward_result.h"

namespace dynlift {

std::string formatForwardCsv(const ForwardResult& r);
nlohmann::json summarize(const ForwardResult& r);
std::string formatForwardSummary(const ForwardResult& r);

}  // namespace dynlift
