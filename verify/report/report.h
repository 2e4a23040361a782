#pragma once
/// @file
/// `dynlift report` and `dynlift figures`: the worked example of the paper for one scenario.
///
/// `report` runs design and verify in every mode, simulate in every mode and the static
/// attempt, draws the figures, and writes one folder:
/// - `report.html`: one self-contained page (inline CSS, figures as data: URIs, nothing
///   fetched from anywhere) that reads like a textbook example: the model and conventions,
///   each equation (1)–(14) with its symbols, formula, this scenario's numbers and verdict, the
///   paper's three simplifications with their measured cost, the exact design, constraints
///   (15)–(20) and the whole lift, and every figure with its caption;
/// - `report.md`, the same text in Markdown (figures linked from `figures/`);
/// - `design/`, `verify/` (JSON, as `dynlift design|verify --json`), `simulate/` (CSV and
///   JSON, as `dynlift simulate`) and `figures/` (CSV, gnuplot script, SVG, PNG).
/// The folder is written off to the side and moved into place at the end (StagingFolder,
/// Commit::replace), so an interrupted run leaves no half-written report, a previous report
/// is replaced only then, and a folder that someone else created meanwhile is never removed.

#include <ostream>
#include <string>
#include <vector>

#include "verify/report/figures.h"

namespace dynlift {

/// What the run was asked, for the report's own record.
struct RunDescription {
  /// The --scenario path, or the built-in default.
  std::string scenario_origin = "built-in default (data/hrp2_box.toml)";
  std::vector<std::string> overrides;  ///< the --set values
};

/// The file that marks a folder as one `dynlift report` wrote (so it may replace it).
constexpr const char* kReportMarker = ".dynlift-report";

/// The two documents of a report.
struct ReportDocuments {
  std::string html;  ///< report.html, self-contained
  std::string md;    ///< report.md
  /// Every subscripted symbol the text uses (collectSymbols() of each text the report writes,
  /// figure captions included), sorted.
  std::vector<std::string> symbols;
};
/// The two documents, from a study and its drawn figures.
/// @param study the study.
/// @param figures every figure's data, in report order.
/// @param svgs each figure's SVG text, in the order of `figures` (inlined as data: URIs).
/// @param run what the run was asked.
/// @return report.html and report.md.
ReportDocuments formatReport(const Study& study, const std::vector<FigureData>& figures,
                             const std::vector<std::string>& svgs, const RunDescription& run);

/// The report's sections that `dynlift serve`'s page shows beside its live views: HTML
/// fragments written by the very formatters of report.html (one source), so the page and the
/// report cannot disagree.
struct ReportSections {
  std::string walkthrough;  ///< §3: eqs. (1)–(14), each with this scenario's numbers in the three modes
  std::string checks;       ///< every check of `verify`, one row per check, one column per mode
  std::string verdict;      ///< the "Does it lift?" box (the forward model only when the study ran it)
  std::string glossary;     ///< §11: every symbol of the report
};
/// @param study a study (runStudy(), StudyScope::text is enough).
/// @return its sections, as report.html writes them.
ReportSections formatReportSections(const Study& study);

/// @param markup text in the report's markup (`_{..}`, `^{..}`, `**..**`, backticks).
/// @return it as report.html writes inline text: escaped HTML with sub, sup, b and code.
std::string formatMarkupHtml(const std::string& markup);

/// `dynlift report --out DIR`.
/// @param scenario a validated scenario with the articulated sections.
/// @param mode the design the paper's own figures show.
/// @param run what the run was asked.
/// @param out_dir the report folder, replaced as a whole at the end.
/// @param progress one line per stage with the elapsed time.
/// @param jobs gnuplot processes at a time.
/// @throws InputError (bad input: nothing is written), ToolError (gnuplot, the file system;
///         nothing is left behind, or the finished report beside a target that appeared).
void writeReport(const Scenario& scenario, DesignMode mode, const RunDescription& run,
                 const std::string& out_dir, int jobs, std::ostream& progress);

/// `dynlift figures --out DIR`: the study, every figure's CSV, script, SVG and PNG, moved into
/// DIR at the end, all of them or none (other files in DIR are kept).
/// @param scenario a validated scenario with the articulated sections.
/// @param mode the design the paper's own figures show.
/// @param out_dir the folder.
/// @param jobs gnuplot processes at a time.
/// @param progress one line per stage with the elapsed time.
/// @return the figure names written.
std::vector<std::string> writeFigures(const Scenario& scenario, DesignMode mode, const std::string& out_dir,
                                      int jobs, std::ostream& progress);

/// @return the default number of gnuplot processes at a time: the machine's cores (at least 2).
int defaultJobs();

}  // namespace dynlift
