#pragma once
/// @file
/// `dynlift simulate`: writes motion.csv and summary.json (or, with --static, static_lift.csv
/// and static_summary.json) for the whole lift on the articulated model.

#include <string>

#include <nlohmann/json.hpp>

#include "solver/whole_motion.h"

namespace dynlift {

/// The CSV columns, in order (spec: issue 4).
const std::vector<std::string>& motionCsvColumns();

/// The samples as CSV text (header + one row per sample; NaN where a margin does not apply).
std::string formatMotionCsv(const std::vector<MotionSample>& samples);

/// summary.json of a whole motion.
nlohmann::json summarize(const WholeMotion& w);
/// static_summary.json of a static attempt.
nlohmann::json summarize(const StaticLift& st, const Scenario& s);

/// One-glance human summary.
std::string formatSimulateSummary(const WholeMotion& w, const Scenario& s);

}  // namespace dynlift
