#pragma once
/// @file
/// `dynlift simulate`: writes motion.csv and summary.json (or, with --static, static_lift.csv
/// and static_summary.json) for the whole lift on the articulated model.

#include <string>

#include <nlohmann/json.hpp>

#include "solver/motion/whole_motion.h"
#include "verify/output/verdict_json.h"

namespace dynlift {

/// @return the motion.csv columns, in order (docs/cli.md).
const std::vector<std::string>& motionCsvColumns();

/// @param samples the samples of a motion.
/// @return them as CSV text (header + one row per sample; nan where a margin does not apply).
std::string formatMotionCsv(const std::vector<MotionSample>& samples);

/// @param w a whole motion.
/// @return its summary.json.
nlohmann::json summarize(const WholeMotion& w);
/// @param st a static attempt.
/// @param s its scenario.
/// @return its static_summary.json.
nlohmann::json summarize(const StaticLift& st, const Scenario& s);

/// Makes a summary.json the design's: its `verdict` becomes the design's (forward dynamics
/// judges), and `models` holds each model's own verdict (articulated, forward_compliant,
/// forward_rigid).
/// @param summary summarize(w) of the design's plan.
/// @param design the design's verdict.
void addDesignVerdict(nlohmann::json& summary, const DesignVerdict& design);

/// @param w a whole motion.
/// @param s its scenario.
/// @param design the design's verdict, whose sentence opens the summary (null: none).
/// @return the one-glance human summary.
std::string formatSimulateSummary(const WholeMotion& w, const Scenario& s, const DesignVerdict* design = nullptr);

}  // namespace dynlift
