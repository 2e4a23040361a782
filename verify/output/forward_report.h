#pragma once
/// @file
/// `dynlift simulate --forward`: forward.csv (one row per sample) and forward_summary.json
/// (fixed keys: verdict, events, contact, foot_lift_max, foot_slip_max, box_slide_max,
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
/// forward_summary.json of one run: its verdict (the one criterion), its events, the measures,
/// the impact and the prescribed comparison.
/// @param r the run.
/// @return the JSON object; non-finite ranges and a box that never lifted off as null.
nlohmann::json summarize(const ForwardResult& r);
/// forward_summary.json of a judged design: as summarize(r), with `verdict` the design's (both
/// contact models) and `run_verdict` this run's.
/// @param r the run.
/// @param design the design's verdict (null: as summarize(r)).
/// @return the JSON object.
nlohmann::json summarize(const ForwardResult& r, const DesignVerdict* design);
/// @param c a contact model. @return the label of its verdict, "Forward dynamics (rigid)".
std::string forwardLabel(ContactModel c);
/// A short human-readable summary of the run: the design's sentence first (when given), then
/// this run's verdict, its events and the main measures.
/// @param r the run.
/// @param design the design's verdict (null: none).
/// @return the text, ending in a newline.
std::string formatForwardSummary(const ForwardResult& r, const DesignVerdict* design = nullptr);

}  // namespace dynlift
