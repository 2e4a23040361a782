#pragma once
/// @file
/// `dynlift simulate`: writes motion.csv and summary.json (or, with --static, static_lift.csv
/// and static_summary.json) for the whole lift on the articulated model.

#include <string>

#include <nlohmann/json.hpp>

#include "solver/motion/whole_motion.h"

namespace dynlift {

/// @return the motion.csv columns, in order (docs/cli.md).
const std::vector<std::string>& motionCsvColumns();

/// @param samples the samples of a motion.
/// @return them as CSV text (header + one row per sample; nan where a margin does not apply).
std::string formatMotionCsv(const std::vector<MotionSample>& samples);

/// @param v a lift verdict (model/lift_verdict.h).
/// @return it as JSON: summary.json's `verdict`, optimize.json's `verdict` (docs/cli.md).
nlohmann::json toJson(const LiftVerdict& v);

/// @param w a whole motion.
/// @return its summary.json.
nlohmann::json summarize(const WholeMotion& w);
/// @param st a static attempt.
/// @param s its scenario.
/// @return its static_summary.json.
nlohmann::json summarize(const StaticLift& st, const Scenario& s);

/// @param w a whole motion.
/// @param s its scenario.
/// @return the one-glance human summary.
std::string formatSimulateSummary(const WholeMotion& w, const Scenario& s);

}  // namespace dynlift
