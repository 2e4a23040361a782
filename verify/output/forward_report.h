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

/// forward.csv: a header row, then one row per sample (joints, torques, poses, contact forces,
/// centres of pressure, tracking error), every number to 17 significant digits, NaN as `nan`.
/// @param r the run.
/// @return the CSV text.
std::string formatForwardCsv(const ForwardResult& r);
/// forward_summary.json: the outcomes, the measures, the impact and the prescribed comparison.
/// @param r the run.
/// @return the JSON object; non-finite ranges and a box that never lifted off as null.
nlohmann::json summarize(const ForwardResult& r);
/// A short human-readable summary of the run (outcomes and the main measures).
/// @param r the run.
/// @return the text, ending in a newline.
std::string formatForwardSummary(const ForwardResult& r);

}  // namespace dynlift
