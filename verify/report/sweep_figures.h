#pragma once
/// @file
/// The files `dynlift sweep` writes: sweep.csv, sweep_summary.json and the sweep's figure.

#include <string>

#include "verify/report/figures.h"
#include "verify/studies/sweep.h"

namespace dynlift {

/// The sweep's figure: the heat map for a grid (paper-figures/sweep_heatmap.gp), the line plot
/// when only one axis has more than one value (sweep_line.gp; a one-pixel image has no range to
/// draw).
/// @param r a sweep.
/// @return the figure "sweep_heatmap" when both axes have more than one value, else "sweep_line".
FigureData makeSweepFigure(const SweepResult& r);

/// `dynlift sweep --out DIR`: sweep.csv, sweep_summary.json and the figure's CSV, script, SVG
/// and PNG, moved into DIR all together or not at all (other files in DIR are kept).
/// @param r the sweep to write.
/// @param summary_json the text of sweep_summary.json, already formatted by the caller.
/// @param out_dir DIR, created with its missing parents when absent.
/// @throws InputError when DIR is not a folder, ToolError (gnuplot, the file system).
void writeSweepOutputs(const SweepResult& r, const std::string& summary_json, const std::string& out_dir);

}  // namespace dynlift
